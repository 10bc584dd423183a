<!-- Written by report/make-figures.sh. -->
<world>
    <window width="256" height="256" />
    <camera>
        <position x="3" y="2.4" z="3.6" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="45" near="0.1" far="100" />
    </camera>
    <lights>
        <light type="directional" dirx="0.5" diry="1" dirz="0.8" />
    </lights>
    <group>
        <transform></transform>
        <models>
            <model file="box.3d">
                <color>
                    <diffuse R="110" G="160" B="230" />
                    <ambient R="25" G="30" B="45" />
                    <specular R="140" G="140" B="140" />
                    <shininess value="40" />
                </color>
            </model>
        </models>
    </group>
</world>
