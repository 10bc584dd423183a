<world>
    <window width="256" height="256" />
    <camera>
        <position x="0" y="5" z="3" />
        <lookAt x="0" y="0" z="0" />
        <projection fov="50" near="0.5" far="50" />
    </camera>
    <lights> <!-- eight lights, the fixed-function pipeline's whole set -->
        <light type="point" posx="1.600" posy="0.25" posz="0.000" />
        <light type="point" posx="1.131" posy="0.25" posz="1.131" />
        <light type="point" posx="0.000" posy="0.25" posz="1.600" />
        <light type="point" posx="-1.131" posy="0.25" posz="1.131" />
        <light type="point" posx="-1.600" posy="0.25" posz="0.000" />
        <light type="point" posx="-1.131" posy="0.25" posz="-1.131" />
        <light type="point" posx="-0.000" posy="0.25" posz="-1.600" />
        <light type="point" posx="1.131" posy="0.25" posz="-1.131" />
    </lights>
    <group>
        <transform>
            <scale x="2" y="1" z="2" />
        </transform>
        <models>
            <model file="plane_fine.3d">
                <color>
                    <diffuse R="45" G="45" B="45" />
                    <ambient R="5" G="5" B="5" />
                </color>
            </model>
        </models>
    </group>
</world>
