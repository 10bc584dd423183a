<world>
    <window width="256" height="256" />
    <camera>
        <position x="3.0" y="2.4" z="4.0" />
        <lookAt x="0" y="0.8" z="0" />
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
            <model file="cone.3d">
                <color>
                    <diffuse R="70" G="140" B="230" />
                    <ambient R="15" G="25" B="45" />
                </color>
            </model>
        </models>
    </group>
</world>
