<world>
    <window width="512" height="512" />
    <camera>
        <position x="0" y="50" z="0" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
    </camera>
    <group>
        <transform>
            <rotate angle="30" x="0" y="0" z="0" />
        </transform>
        <models>
            <model file="cone.3d" />
        </models>
    </group>
</world>
