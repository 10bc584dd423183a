<!-- A scene in the 2021/22 staff dialect (D0): no <window>, the syntax sheet's upper-case
     attribute names inside <transform>, align="True", camelCase light attributes and
     type="spotlight", colours with leading zeros. Models are tests/data/scenes/*.3d. -->
<world>
    <camera>
        <position x="10" y="10" z="10" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="45" near="0.5" far="200" />
    </camera>
    <lights>
        <light type="point" posX="0" posY="10" posZ="0" />
        <light type="DIRECTIONAL" dirX="1" dirY="1" dirZ="1" />
        <light type="spotlight" posX="0" posY="10" posZ="0" dirX="0" dirY="-1" dirZ="0" cutoff="45" />
    </lights>
    <group>
        <transform>
            <translate X="5" Y="0" Z="2" />
            <rotate angle="45" axisX="0" axisY="1" axisZ="0" />
            <scale X="2" Y="2" Z="2" />
        </transform>
        <models>
            <model file="box.3d">
                <texture file="textures/checker.png" />
                <color>
                    <diffuse R="00" G="87" B="184" />
                    <shininess value="64" />
                </color>
            </model>
        </models>
        <group>
            <transform>
                <translate time="10" align="True">
                    <point x="0" y="0" z="4" />
                    <point x="4" y="0" z="0" />
                    <point x="0" y="0" z="-4" />
                    <point x="-4" y="0" z="0" />
                </translate>
                <rotate time="5" x="0" y="1" z="0" />
            </transform>
            <models>
                <model file="sphere.3d" />
                <model file="box.3d" />
            </models>
        </group>
    </group>
</world>
