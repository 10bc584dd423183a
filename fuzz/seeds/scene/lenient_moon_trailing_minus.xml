<world>
    <camera>
        <position x="5000" y="3000" z="5000" />
        <lookAt x="0" y="0" z="0" />
    </camera>
    <group>
        <transform>
            <translate x="-4245.82-" y="0" z="0.29\" />
            <scale x="100" y="100" z="100" />
        </transform>
        <models>
            <model file="sphere.3d" />
        </models>
    </group>
</world>
