<world>
    <window width="256" height="256" />
    <camera>
        <position x="4.0" y="3.5" z="5.5" />
        <lookAt x="0" y="1.0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="45" near="0.5" far="50" />
    </camera>
    <lights>
        <light type="directional" dirx="0.5" diry="1" dirz="0.8" />
    </lights>
    <group>
        <transform>
            <rotate angle="-90" x="1" y="0" z="0" />
            <scale x="0.6" y="0.6" z="0.6" />
        </transform>
        <models>
            <model file="teapot.3d">
                <color>
                    <diffuse R="70" G="140" B="230" />
                    <ambient R="15" G="25" B="45" />
                </color>
            </model>
        </models>
    </group>
</world>
