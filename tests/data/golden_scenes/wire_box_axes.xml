<world>
    <window width="256" height="256" />
    <camera>
        <position x="2.5" y="2" z="3" />
        <lookAt x="0" y="0" z="0" />
    </camera>
    <group>
        <models>
            <model file="box.3d" />
        </models>
    </group>
</world>
