<world>
    <window width="256" height="256" />
    <camera>
        <position x="0" y="2.5" z="5" />
        <lookAt x="0" y="0.3" z="0" />
        <projection fov="45" near="0.5" far="50" />
    </camera>
    <lights>
        <light type="directional" dirx="0.3" diry="1" dirz="0.6" />
    </lights>
    <group>
        <group>
            <transform>
                <scale x="2" y="1" z="2" />
            </transform>
            <models>
                <model file="plane.3d"><texture file="checker.png" /></model>
            </models>
        </group>
        <group>
            <transform>
                <translate x="-1" y="0.6" z="0" />
                <scale x="0.6" y="0.6" z="0.6" />
            </transform>
            <models>
                <model file="sphere.3d"><texture file="checker.png" /></model>
            </models>
        </group>
        <group>
            <transform>
                <translate x="1" y="0.5" z="0" />
                <rotate angle="30" x="0" y="1" z="0" />
            </transform>
            <models>
                <model file="box.3d"><texture file="checker.png" /></model>
            </models>
        </group>
    </group>
</world>
