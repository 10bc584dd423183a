<world>
    <camera>
        <position x="10" y="10" z="10" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
    </camera>
    <group>
        <transform>
            <translate x="1,5" y="0" z="-42,2" />
            <scale x="1/1.39" y="1" z="1" />
        </transform>
        <models>
            <model file="box.3d" />
        </models>
    </group>
</world>
