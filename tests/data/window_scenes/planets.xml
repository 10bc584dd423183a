<world>
    <!-- The window tests' scene: a red sun at the origin and a blue planet circling it, in a
         900x500 window: the panel is the left 300 pixels, the view the 600x500 beside it. -->
    <window width="900" height="500" />
    <camera>
        <position x="0" y="9" z="12" />
        <lookAt x="0" y="0" z="0" />
        <projection fov="50" near="0.5" far="100" />
    </camera>
    <lights>
        <light type="directional" dirx="0.3" diry="1" dirz="0.5" />
    </lights>
    <group>
        <group>
            <models>
                <model file="sphere.3d"><color><diffuse R="220" G="60" B="40" /></color></model>
            </models>
        </group>
        <group>
            <transform>
                <translate time="8">
                    <point x="4" y="0" z="0" />
                    <point x="0" y="0" z="-4" />
                    <point x="-4" y="0" z="0" />
                    <point x="0" y="0" z="4" />
                </translate>
                <scale x="0.5" y="0.5" z="0.5" />
            </transform>
            <models>
                <model file="sphere.3d"><color><diffuse R="60" G="120" B="230" /></color></model>
            </models>
        </group>
    </group>
</world>
