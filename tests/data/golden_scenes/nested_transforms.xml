<world>
    <window width="256" height="256" />
    <camera>
        <position x="6" y="7" z="9" />
        <lookAt x="0" y="0" z="0" />
        <projection fov="50" near="0.5" far="100" />
    </camera>
    <lights>
        <light type="point" posx="4" posy="6" posz="5" />
    </lights>
    <group>
        <models>
            <model file="plane.3d"><color><diffuse R="120" G="120" B="120" /></color></model>
        </models>
        <group>
            <transform>
                <translate x="0" y="1" z="0" />
                <rotate angle="30" x="0" y="1" z="0" />
            </transform>
            <models>
                <model file="box.3d"><color><diffuse R="220" G="80" B="60" /></color></model>
            </models>
            <group>
                <transform>
                    <translate x="2" y="0" z="0" />
                    <scale x="0.5" y="1.5" z="0.5" />
                </transform>
                <models>
                    <model file="sphere.3d"><color><diffuse R="60" G="200" B="90" /></color></model>
                </models>
                <group>
                    <transform>
                        <scale x="2" y="0.6667" z="2" />
                        <translate x="0" y="1.5" z="0" />
                        <rotate angle="90" x="0" y="0" z="1" />
                    </transform>
                    <models>
                        <model file="cone.3d"><color><diffuse R="230" G="210" B="60" /></color></model>
                    </models>
                </group>
            </group>
        </group>
    </group>
</world>
