<world>
    <window width="256" height="256" />
    <camera>
        <position x="2.4" y="1.8" z="3.2" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="45" near="0.5" far="50" />
    </camera>
    <lights>
        <light type="directional" dirx="0.5" diry="1" dirz="0.8" />
    </lights>
    <group>
        <transform>
        </transform>
        <models>
            <model file="sphere.3d">
                <color>
                    <diffuse R="70" G="140" B="230" />
                    <ambient R="15" G="25" B="45" />
                </color>
            </model>
        </models>
    </group>
</world>
