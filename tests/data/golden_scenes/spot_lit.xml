<world>
    <window width="256" height="256" />
    <camera>
        <position x="0" y="4" z="4" />
        <lookAt x="0" y="0" z="0" />
        <projection fov="50" near="0.5" far="50" />
    </camera>
    <lights>
        <light type="spotlight" posX="0" posY="3" posZ="0" dirX="0.3" dirY="-1" dirZ="0" cutoff="25" />
    </lights>
    <group>
        <group>
            <transform>
                <scale x="2" y="1" z="2" />
            </transform>
            <models>
                <model file="plane_fine.3d">
                    <color>
                        <diffuse R="230" G="230" B="200" />
                        <ambient R="10" G="10" B="10" />
                    </color>
                </model>
            </models>
        </group>
        <group>
            <transform>
                <translate x="0.6" y="0" z="0" />
                <scale x="0.3" y="0.3" z="0.3" />
            </transform>
            <models>
                <model file="cone.3d">
                    <color>
                        <diffuse R="220" G="120" B="30" />
                        <ambient R="10" G="5" B="0" />
                    </color>
                </model>
            </models>
        </group>
    </group>
</world>
