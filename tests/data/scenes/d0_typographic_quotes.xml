<world>
    <camera>
        <position x=”5” y=”5” z=”5” />
        <lookAt x="0" y="0" z="0" />
    </camera>
    <group>
        <models>
            <model file=”sphere.3d” /> <!-- as the 2021/22 syntax sheet writes it -->
        </models>
    </group>
</world>
