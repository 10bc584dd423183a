<world>
    <window width="800" height="800" />
    <camera>
        <position x="0" y="40" z="60" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" />
    </camera>
    <group>
        <models>
            <model file="sphere.3d" />
        </models>
        <group>
            <transform>
                <rotate angle="150'" x="0" y="1" z="0" />
                <translate x="20" y="0" z="0" />
                <scale x="0.5" y="0.5" z="0.5" />
            </transform>
            <models>
                <model file="sphere.3d" />
            </models>
        </group>
    </group>
</world>
