<!-- Written by report/make-figures.sh. uv.png: red grows with u, green with v; the top row is v = 1.
     The first sphere is turned 180 degrees so that its u = 0.5 meridian faces the camera. -->
<world>
    <window width="512" height="256" />
    <camera>
        <position x="0" y="2.6" z="8.4" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="40" near="0.1" far="100" />
    </camera>
    <lights>
        <light type="directional" dirx="0.3" diry="0.6" dirz="1" />
    </lights>
    <group>
        <group>
            <transform><translate x="-4.2" y="0" z="0" /><rotate angle="20" x="0" y="1" z="0" /></transform>
            <models><model file="box.3d"><texture file="uv.png" /><color><diffuse R="255" G="255" B="255" /><ambient R="70" G="70" B="70" /></color></model></models>
        </group>
        <group>
            <transform><translate x="-1.4" y="0" z="0" /><rotate angle="180" x="0" y="1" z="0" /></transform>
            <models><model file="tex_sphere.3d"><texture file="uv.png" /><color><diffuse R="255" G="255" B="255" /><ambient R="70" G="70" B="70" /></color></model></models>
        </group>
        <group>
            <transform><translate x="1.4" y="0" z="0" /></transform>
            <models><model file="tex_sphere.3d"><texture file="earth.png" /><color><diffuse R="255" G="255" B="255" /><ambient R="70" G="70" B="70" /></color></model></models>
        </group>
        <group>
            <transform><translate x="4.2" y="0" z="0" /><rotate angle="50" x="1" y="0" z="0" /></transform>
            <models><model file="torus.3d"><texture file="uv.png" /><color><diffuse R="255" G="255" B="255" /><ambient R="70" G="70" B="70" /></color></model></models>
        </group>
    </group>
</world>
