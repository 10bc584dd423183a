#!/usr/bin/env python3
"""Writes examples/solar.xml, the solar-system demo scene (run from the project root).

Scale (not to scale, but in proportion where it matters; see examples/README.md):
  orbit radius  = 6 + 8 * sqrt(a / AU)           scene units
  planet radius = 0.65 * sqrt(R / R_earth)       (the Sun: 3)
  periods       = real periods, one Earth year = 20 s; one Earth day = 2 s of self-rotation
Planets move on Catmull-Rom loops of 16 points on their (slightly inclined) orbits.
Textures are made by examples/tools/make_textures.cpp at build time.
"""
import math
import random

YEAR = 20.0  # seconds per Earth year
DAY = 2.0    # seconds per Earth day (self-rotation)

def orbit_radius(au):
    return 6 + 8 * math.sqrt(au)

def body_radius(r_earth):
    return 0.65 * math.sqrt(r_earth)

# name, a (AU), radius (Earth radii), period (years), day (Earth days, negative = retrograde),
# inclination (degrees), colour, tilt (degrees)
PLANETS = [
    ("Mercury", 0.387, 0.383, 0.241, 58.6, 7.0, (170, 160, 150), 0.0),
    ("Venus", 0.723, 0.949, 0.615, -243.0, 3.4, (230, 200, 140), 177.0),
    ("Earth", 1.000, 1.000, 1.000, 1.0, 0.0, (70, 120, 220), 23.4),
    ("Mars", 1.524, 0.532, 1.881, 1.03, 1.85, (210, 100, 60), 25.2),
    ("Jupiter", 5.203, 11.21, 11.86, 0.41, 1.3, (215, 180, 140), 3.1),
    ("Saturn", 9.537, 9.45, 29.45, 0.44, 2.5, (230, 210, 150), 26.7),
    ("Uranus", 19.19, 4.01, 84.02, -0.72, 0.8, (150, 210, 230), 97.8),
    ("Neptune", 30.07, 3.88, 164.8, 0.67, 1.8, (80, 110, 220), 28.3),
]

# planet, name, distance from the planet (scene units), radius, period (days, negative = retrograde)
MOONS = [
    ("Earth", "Moon", 0.8, 0.12, 27.3),
    ("Mars", "Phobos", 0.45, 0.05, 0.32),
    ("Mars", "Deimos", 0.6, 0.04, 1.26),
    ("Jupiter", "Io", 1.7, 0.12, 1.77),
    ("Jupiter", "Europa", 2.0, 0.1, 3.55),
    ("Jupiter", "Ganymede", 2.4, 0.16, 7.15),
    ("Jupiter", "Callisto", 2.9, 0.15, 16.7),
    ("Saturn", "Titan", 3.0, 0.16, 15.9),
    ("Saturn", "Rhea", 2.7, 0.07, 4.5),
    ("Uranus", "Titania", 1.1, 0.07, 8.7),
    ("Neptune", "Triton", 1.1, 0.09, -5.9),
]

def f(x):
    return ("%.4f" % x).rstrip("0").rstrip(".") if abs(x) > 1e-9 else "0"

def colour(rgb, ambient=0.25, emissive=None, specular=None, shininess=None, ind=""):
    r, g, b = rgb
    lines = [f'{ind}<color>',
             f'{ind}    <diffuse R="{r}" G="{g}" B="{b}" />',
             f'{ind}    <ambient R="{int(r*ambient)}" G="{int(g*ambient)}" B="{int(b*ambient)}" />']
    if specular:
        lines.append(f'{ind}    <specular R="{specular}" G="{specular}" B="{specular}" />')
    if emissive:
        e = emissive
        lines.append(f'{ind}    <emissive R="{e[0]}" G="{e[1]}" B="{e[2]}" />')
    if shininess:
        lines.append(f'{ind}    <shininess value="{shininess}" />')
    lines.append(f'{ind}</color>')
    return "\n".join(lines)

def circle_points(radius, n=16, phase=0.0):
    return [(radius * math.sin(phase + 2 * math.pi * k / n), 0.0, radius * math.cos(phase + 2 * math.pi * k / n))
            for k in range(n)]

def points_xml(points, ind):
    return "\n".join(f'{ind}<point x="{f(x)}" y="{f(y)}" z="{f(z)}" />' for x, y, z in points)

def planet(p, rng):
    name, au, rad, years, day, incl, rgb, tilt = p
    R = orbit_radius(au)
    r = body_radius(rad)
    phase = rng.uniform(0, 2 * math.pi)
    out = []
    out.append(f'        <!-- {name}: orbit {f(R)} units, {f(years * YEAR)} s a lap -->')
    out.append('        <group>')
    out.append('            <transform>')
    out.append(f'                <rotate angle="{f(incl)}" x="1" y="0" z="0" />')
    out.append(f'                <translate time="{f(years * YEAR)}">')
    out.append(points_xml(circle_points(R, 16, phase), "                    "))
    out.append('                </translate>')
    out.append('            </transform>')
    # the body itself, tilted and spinning
    out.append('            <group>')
    out.append('                <transform>')
    out.append(f'                    <rotate angle="{f(tilt)}" x="0" y="0" z="1" />')
    spin = abs(day) * DAY
    out.append(f'                    <rotate time="{f(spin)}" x="0" y="{-1 if day < 0 else 1}" z="0" />')
    out.append(f'                    <scale x="{f(r)}" y="{f(r)}" z="{f(r)}" />')
    out.append('                </transform>')
    out.append('                <models>')
    out.append('                    <model file="planet.3d">')
    out.append(f'                        <texture file="{name.lower()}.png" />')
    out.append(colour((235, 235, 235), ambient=0.15, ind="                        "))
    out.append('                    </model>')
    out.append('                </models>')
    out.append('            </group>')
    if name == "Saturn":
        out.append('            <group>')
        out.append('                <transform>')
        out.append(f'                    <rotate angle="{f(tilt)}" x="0" y="0" z="1" />')
        out.append(f'                    <scale x="{f(r)}" y="{f(r)}" z="{f(r)}" />')
        out.append('                </transform>')
        out.append('                <models>')
        out.append('                    <model file="saturn_ring.3d">')
        out.append('                        <texture file="saturn_ring.png" />')
        out.append(colour((240, 240, 240), ambient=0.4, ind="                        "))
        out.append('                    </model>')
        out.append('                </models>')
        out.append('            </group>')
    for planet_name, moon, dist, mr, days in MOONS:
        if planet_name != name:
            continue
        period = abs(days) / 365.25 * YEAR
        out.append(f'            <group> <!-- {moon} -->')
        out.append('                <transform>')
        out.append(f'                    <rotate angle="{f(rng.uniform(0, 360))}" x="0" y="1" z="0" />')
        out.append(f'                    <rotate time="{f(period)}" x="0" y="{-1 if days < 0 else 1}" z="0" />')
        out.append(f'                    <translate x="{f(r + dist)}" y="0" z="0" />')
        out.append(f'                    <scale x="{f(mr)}" y="{f(mr)}" z="{f(mr)}" />')
        out.append('                </transform>')
        out.append('                <models>')
        out.append('                    <model file="moon.3d">')
        out.append('                        <texture file="moon.png" />')
        out.append(colour((220, 220, 215), ambient=0.15, ind="                        "))
        out.append('                    </model>')
        out.append('                </models>')
        out.append('            </group>')
    out.append('        </group>')
    return "\n".join(out)

def asteroids(rng, count=300):
    out = [f'        <!-- the asteroid belt: {count} bodies between 2.1 and 3.3 AU, each at its own Kepler speed -->',
           '        <group>']
    for i in range(count):
        au = rng.uniform(2.1, 3.3)
        R = orbit_radius(au)
        period = au ** 1.5 * YEAR
        s = rng.uniform(0.03, 0.09)
        out.append('            <group>')
        out.append('                <transform>')
        out.append(f'                    <rotate angle="{f(rng.uniform(0, 360))}" x="0" y="1" z="0" />')
        out.append(f'                    <rotate time="{f(period)}" x="0" y="1" z="0" />')
        out.append(f'                    <translate x="{f(R)}" y="{f(rng.uniform(-0.4, 0.4))}" z="0" />')
        out.append(f'                    <scale x="{f(s)}" y="{f(s * rng.uniform(0.6, 1))}" z="{f(s)}" />')
        out.append('                </transform>')
        out.append('                <models>')
        out.append('                    <model file="asteroid.3d" />')
        out.append('                </models>')
        out.append('            </group>')
    out.append('        </group>')
    return "\n".join(out)

def comet():
    # An eccentric (e = 0.8), inclined (35 degrees) orbit; the Sun at a focus. Points are spaced
    # evenly in eccentric anomaly, so the comet is quicker near the Sun, as a real one is.
    a, e = 24.0, 0.8
    b = a * math.sqrt(1 - e * e)
    pts = []
    n = 14
    for k in range(n):
        E = 2 * math.pi * k / n
        pts.append((a * (math.cos(E) - e), 0.0, b * math.sin(E)))
    out = ['        <!-- the teapot comet: eccentric, inclined, aligned to its path -->',
           '        <group>',
           '            <transform>',
           '                <rotate angle="35" x="1" y="0" z="0" />',
           '                <rotate angle="60" x="0" y="1" z="0" />',
           '                <translate time="90" align="true">',
           points_xml(pts, "                    "),
           '                </translate>',
           '                <rotate angle="-90" x="1" y="0" z="0" />',
           '                <scale x="0.35" y="0.35" z="0.35" />',
           '            </transform>',
           '            <models>',
           '                <model file="teapot.3d">',
           colour((200, 220, 255), ambient=0.3, specular=255, shininess=64, ind="                    "),
           '                </model>',
           '            </models>',
           '        </group>']
    return "\n".join(out)

def main():
    rng = random.Random(2026)
    parts = ['<!-- The solar system demo. Written by examples/tools/make_solar.py: edit that, not this. -->',
             '<world>',
             '    <window width="1024" height="768" />',
             '    <camera>',
             '        <position x="0" y="18" z="44" />',
             '        <lookAt x="0" y="-1" z="0" />',
             '        <up x="0" y="1" z="0" />',
             '        <projection fov="60" near="0.5" far="1000" />',
             '    </camera>',
             '    <lights>',
             '        <light type="point" posx="0" posy="0" posz="0" />',
             '    </lights>',
             '    <group>',
             '        <!-- the Sun: emissive, so the light inside it does not leave it dark -->',
             '        <group>',
             '            <transform>',
             f'                <rotate time="{f(25 * DAY)}" x="0" y="1" z="0" />',
             '                <scale x="3" y="3" z="3" />',
             '            </transform>',
             '            <models>',
             '                <model file="sun.3d">',
             '                    <texture file="sun.png" />',
             colour((0, 0, 0), ambient=0.0, emissive=(255, 240, 220), ind="                    "),
             '                </model>',
             '            </models>',
             '        </group>']
    for p in PLANETS:
        parts.append(planet(p, rng))
    parts.append(asteroids(rng))
    parts.append(comet())
    parts.append('    </group>')
    parts.append('</world>')
    with open("examples/solar.xml", "w") as out:
        out.write("\n".join(parts) + "\n")

if __name__ == "__main__":
    main()
