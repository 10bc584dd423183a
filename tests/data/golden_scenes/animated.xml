<world>
    <window width="256" height="256" />
    <camera>
        <position x="7" y="9" z="10" />
        <lookAt x="0" y="0" z="0" />
        <projection fov="50" near="0.5" far="100" />
    </camera>
    <lights>
        <light type="directional" dirx="0.3" diry="1" dirz="0.5" />
    </lights>
    <group>
        <group>
            <transform>
                <rotate time="4" x="0" y="1" z="0" />
            </transform>
            <models>
                <model file="box.3d"><color><diffuse R="200" G="90" B="60" /></color></model>
            </models>
        </group>
        <group>
            <transform>
                <translate time="5" align="true">
                    <point x="4" y="0" z="0" />
                    <point x="0" y="1.5" z="4" />
                    <point x="-4" y="0" z="0" />
                    <point x="0" y="-1.5" z="-4" />
                </translate>
                <scale x="0.6" y="0.6" z="0.6" />
            </transform>
            <models>
                <model file="cone.3d"><color><diffuse R="80" G="160" B="230" /></color></model>
            </models>
        </group>
    </group>
</world>
