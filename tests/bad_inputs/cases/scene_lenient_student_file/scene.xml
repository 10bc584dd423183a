<world>
    <window width="512" height="512" />
    <camera>
        <position x="0" y="10" z="0" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
    </camera>
    <lights>
        <light type="DIR" dirX="1" dirY="1" dirZ="1" />
        <light type="spot" posX="0" posY="5" posZ="0" dirX="0" dirY="-1" dirZ="0" />
    </lights>
    <group>
        <transform>
            <rotate time="-40" x="0" y="1" z="0" />
            <translate x="1" z="2" />
            <rotate angle="150'" x="0" y="1" z="0" />
            <scale x="1,5" y="1,5" z="1,5" />
        </transform>
        <models>
            <model file="tri.3d">
                <color>
                    <emissive R="762" G="0" B="0" />
                    <shininess value="255" />
                </color>
            </model>
            <model texture="tiny.png" />
    </group>
</world>
