<world>
    <camera>
        <position x="10" y="10" z="10" />
        <lookAt x="0" y="0" z="0" />
    </camera>
    <group>
        <transform>
            <translate x="3" z="2" />
            <rotate angle="45" y="1" />
            <scale x="2" y="2" />
        </transform>
        <models>
            <model file="box.3d" />
        </models>
    </group>
</world>
