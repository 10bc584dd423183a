<world>
    <camera>
        <position x="10" y="10" z="10" />
        <lookAt x="0" y="0" z="0" />
    </camera>
    <group>
        <models>
            <model file="sphere.3d" />
        </model>
    </group>
</world>
