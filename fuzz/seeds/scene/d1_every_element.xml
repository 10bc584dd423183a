<world>
    <window width="512" height="512" />
    <camera>
        <position x="3" y="2" z="1" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" />
    </camera>
    <lights>
        <light type="point" posx="2" posy="2" posz="-2" />
        <light type="directional" dirX="1" dirY="0.7" dirZ="0.5" />
        <light type="spotlight" posX="0" posY="2" posZ="4" dirX="0" dirY="-2" dirZ="-4" cutoff="10" />
    </lights>
    <group>
        <transform>
            <rotate time="3" x="0" y="1" z="0" />
        </transform>
        <group>
            <transform>
                <translate time = "10" align="True">
                    <point x = "0" y = "0" z = "4" />
                    <point x = "4" y = "0" z = "0" />
                    <point x = "0" y = "0" z = "-4" />
                    <point x = "-4" y = "10" z = "0" />
                </translate>
                <rotate angle="-90" x="1" y="0" z="0" />
                <scale x="0.5" y="0.5" z="0.5" />
            </transform>
            <models>
                <model file="box.3d">
                    <texture file="checker.png" />
                    <color>
                        <diffuse R="00" G="87" B="184" />
                        <ambient R="0" G="8" B="18" />
                        <specular R="255" G="255" B="255" />
                        <emissive R="0" G="0" B="0" />
                        <shininess value="128" />
                    </color>
                </model>
            </models>
        </group>
    </group>
</world>
