<world>
    <camera>
        <position x="10" y="10" z="10" />
        <lookAt x="0" y="0" z="0" />
    </camera>
    <lights>
        <light type="DIR" dirX="1" dirY="1" dirZ="1" />
        <light type="Spotlight" posX="0" posY="10" posZ="0" dirX="0" dirY="-1" dirZ="0" />
        <light type="directional" dirX="0" dirY="0" dirZ="0" />
    </lights>
    <group>
        <models>
            <model file="plane.3d">
                <colour R="0" G="128" B="255" />
            </model>
        </models>
    </group>
</world>
