<!-- Models from outside the engine's own formats, all made by this project at build time
     (examples/CMakeLists.txt), nothing downloaded:
       ringed_planet.glb    the engine's glTF export of examples/ringed_planet.xml: a whole scene
                            (planet, ring, moon, their textures and colours) drawn as one model
       imported_torus.glb   generator torus 1 0.35 48 24 imported_torus.glb
       imported_teapot.gltf generator patch teapot.patch 8 imported_teapot.gltf (+ .bin)
       tetra.ply, tetra.stl a tetrahedron as binary PLY and as text STL (tests/data/import)
     Run: scripts/run-demo.sh is the solar system; this one is
       cd build/examples && ../engine/engine ../../examples/imported.xml -->
<world>
    <window width="800" height="600" />
    <camera>
        <position x="0" y="7" z="16" />
        <lookAt x="0" y="0" z="0" />
        <projection fov="55" near="0.5" far="200" />
    </camera>
    <lights>
        <light type="directional" dirx="1" diry="0.8" dirz="0.6" />
        <light type="point" posx="-6" posy="5" posz="6" />
    </lights>
    <group>
        <group>
            <transform>
                <rotate time="30" x="0" y="1" z="0" />
                <scale x="0.8" y="0.8" z="0.8" />
            </transform>
            <models>
                <model file="ringed_planet.glb" />
            </models>
        </group>
        <group>
            <transform>
                <translate time="12" align="true">
                    <point x="8" y="0" z="0" />
                    <point x="0" y="1.5" z="8" />
                    <point x="-8" y="0" z="0" />
                    <point x="0" y="-1.5" z="-8" />
                </translate>
                <rotate angle="90" x="0" y="0" z="1" />
                <scale x="0.8" y="0.8" z="0.8" />
            </transform>
            <models>
                <model file="imported_torus.glb">
                    <color>
                        <diffuse R="220" G="120" B="60" />
                        <specular R="255" G="255" B="255" />
                        <shininess value="64" />
                    </color>
                </model>
            </models>
        </group>
        <group>
            <transform>
                <translate x="-5" y="-2" z="4" />
                <rotate time="6" x="0" y="1" z="0" />
                <rotate angle="-90" x="1" y="0" z="0" />
                <scale x="0.35" y="0.35" z="0.35" />
            </transform>
            <models>
                <model file="imported_teapot.gltf">
                    <color>
                        <diffuse R="90" G="160" B="230" />
                        <specular R="200" G="200" B="200" />
                        <shininess value="90" />
                    </color>
                </model>
            </models>
        </group>
        <group>
            <transform>
                <translate x="6.5" y="-3.5" z="3" />
                <rotate time="4" x="1" y="1" z="0" />
                <scale x="2" y="2" z="2" />
            </transform>
            <models>
                <model file="tetra.ply">
                    <color><diffuse R="120" G="210" B="120" /></color>
                </model>
            </models>
        </group>
        <group>
            <transform>
                <translate x="-1" y="-4" z="6" />
                <rotate time="5" x="0" y="1" z="1" />
                <scale x="2" y="2" z="2" />
            </transform>
            <models>
                <model file="tetra.stl">
                    <color><diffuse R="230" G="200" B="90" /></color>
                </model>
            </models>
        </group>
    </group>
</world>
