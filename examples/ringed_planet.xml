<!-- A ringed planet with a moon, made of the demo's models and textures. The build exports it
     (engine ringed_planet.xml --export ringed_planet.glb) for examples/imported.xml, which draws
     the whole file as one model. -->
<world>
    <window width="800" height="600" />
    <camera>
        <position x="0" y="3" z="9" />
        <lookAt x="0" y="0" z="0" />
    </camera>
    <lights>
        <light type="directional" dirx="1" diry="0.4" dirz="0.6" />
    </lights>
    <group>
        <transform>
            <rotate angle="26.7" x="0" y="0" z="1" />
        </transform>
        <group>
            <transform>
                <scale x="2" y="2" z="2" />
            </transform>
            <models>
                <model file="planet.3d">
                    <texture file="saturn.png" />
                    <color>
                        <diffuse R="235" G="235" B="235" />
                        <ambient R="35" G="35" B="35" />
                    </color>
                </model>
                <model file="saturn_ring.3d">
                    <texture file="saturn_ring.png" />
                    <color>
                        <diffuse R="240" G="240" B="240" />
                        <ambient R="96" G="96" B="96" />
                    </color>
                </model>
            </models>
        </group>
        <group>
            <transform>
                <rotate angle="40" x="0" y="1" z="0" />
                <translate x="5.5" y="0" z="0" />
                <scale x="0.3" y="0.3" z="0.3" />
            </transform>
            <models>
                <model file="moon.3d">
                    <texture file="moon.png" />
                    <color>
                        <diffuse R="220" G="220" B="215" />
                        <ambient R="33" G="33" B="32" />
                    </color>
                </model>
            </models>
        </group>
    </group>
</world>
