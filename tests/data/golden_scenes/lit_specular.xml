<world>
    <window width="256" height="256" />
    <camera>
        <position x="0" y="3" z="6" />
        <lookAt x="0" y="0.3" z="0" />
        <projection fov="45" near="0.5" far="50" />
    </camera>
    <lights>
        <light type="point" posx="3" posy="4" posz="4" />
    </lights>
    <group>
        <group>
            <transform>
                <translate x="-1.4" y="0.5" z="0" />
                <scale x="0.6" y="0.6" z="0.6" />
            </transform>
            <models>
                <model file="sphere.3d">
                    <color>
                        <diffuse R="180" G="40" B="40" />
                        <ambient R="30" G="5" B="5" />
                        <specular R="255" G="255" B="255" />
                        <shininess value="100" />
                    </color>
                </model>
            </models>
        </group>
        <group> <!-- a non-uniform scale: normals must be transformed by the normal matrix -->
            <transform>
                <translate x="0.2" y="0.3" z="0" />
                <scale x="0.9" y="0.3" z="0.6" />
            </transform>
            <models>
                <model file="sphere.3d">
                    <color>
                        <diffuse R="40" G="160" B="60" />
                        <ambient R="5" G="25" B="10" />
                        <specular R="200" G="200" B="200" />
                        <shininess value="30" />
                    </color>
                </model>
            </models>
        </group>
        <group>
            <transform>
                <translate x="1.6" y="0" z="0" />
                <scale x="0.5" y="0.5" z="0.5" />
            </transform>
            <models>
                <model file="torus.3d">
                    <color>
                        <diffuse R="60" G="90" B="200" />
                        <emissive R="20" G="20" B="60" />
                        <specular R="255" G="255" B="255" />
                        <shininess value="128" />
                    </color>
                </model>
            </models>
        </group>
    </group>
</world>
