<world>
    <camera>
        <position x="0" y="30" z="30" />
        <lookAt x="0" y="0" z="0" />
    </camera>
    <group>
        <transform>
            <rotate time="-40" x="0" y="1" z="0" />
            <translate time="-20" align="True">
                <point x="10" y="0" z="0" />
                <point x="0" y="0" z="10" />
                <point x="-10" y="0" z="0" />
                <point x="0" y="0" z="-10" />
            </translate>
        </transform>
        <models>
            <model file="sphere.3d" />
        </models>
    </group>
</world>
