<world>
    <camera>
        <position x="10" y="10" z="10" />
        <lookAt x="0" y="0" z="0" />
    </camera>
    <lights>
        <light type="POINT" posX="0" posY="10" posZ="0" />
    </lights>
    <group>
        <models>
            <model file="sphere.3d">
                <color>
                    <diffuse R="200" G="200" B="200" />
                    <emissive R="762" G="300" B="0" />
                    <shininess value="255" />
                </color>
            </model>
        </models>
    </group>
</world>
