<!-- The solar system demo. Written by examples/tools/make_solar.py: edit that, not this. -->
<world>
    <window width="1024" height="768" />
    <camera>
        <position x="0" y="18" z="44" />
        <lookAt x="0" y="-1" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="0.5" far="1000" />
    </camera>
    <lights>
        <light type="point" posx="0" posy="0" posz="0" />
    </lights>
    <group>
        <!-- the Sun: emissive, so the light inside it does not leave it dark -->
        <group>
            <transform>
                <rotate time="50" x="0" y="1" z="0" />
                <scale x="3" y="3" z="3" />
            </transform>
            <models>
                <model file="sun.3d">
                    <texture file="sun.png" />
                    <color>
                        <diffuse R="0" G="0" B="0" />
                        <ambient R="0" G="0" B="0" />
                        <emissive R="255" G="240" B="220" />
                    </color>
                </model>
            </models>
        </group>
        <!-- Mercury: orbit 10.9767 units, 4.82 s a lap -->
        <group>
            <transform>
                <rotate angle="7" x="1" y="0" z="0" />
                <translate time="4.82">
                    <point x="7.4697" y="0" z="8.0431" />
                    <point x="9.9791" y="0" z="4.5723" />
                    <point x="10.9693" y="0" z="0.4055" />
                    <point x="10.2894" y="0" z="-3.8232" />
                    <point x="8.0431" y="0" z="-7.4697" />
                    <point x="4.5723" y="0" z="-9.9791" />
                    <point x="0.4055" y="0" z="-10.9693" />
                    <point x="-3.8232" y="0" z="-10.2894" />
                    <point x="-7.4697" y="0" z="-8.0431" />
                    <point x="-9.9791" y="0" z="-4.5723" />
                    <point x="-10.9693" y="0" z="-0.4055" />
                    <point x="-10.2894" y="0" z="3.8232" />
                    <point x="-8.0431" y="0" z="7.4697" />
                    <point x="-4.5723" y="0" z="9.9791" />
                    <point x="-0.4055" y="0" z="10.9693" />
                    <point x="3.8232" y="0" z="10.2894" />
                </translate>
            </transform>
            <group>
                <transform>
                    <rotate angle="0" x="0" y="0" z="1" />
                    <rotate time="117.2" x="0" y="1" z="0" />
                    <scale x="0.4023" y="0.4023" z="0.4023" />
                </transform>
                <models>
                    <model file="planet.3d">
                        <texture file="mercury.png" />
                        <color>
                            <diffuse R="235" G="235" B="235" />
                            <ambient R="35" G="35" B="35" />
                        </color>
                    </model>
                </models>
            </group>
        </group>
        <!-- Venus: orbit 12.8024 units, 12.3 s a lap -->
        <group>
            <transform>
                <rotate angle="3.4" x="1" y="0" z="0" />
                <translate time="12.3">
                    <point x="-0.2024" y="0" z="-12.8008" />
                    <point x="-5.0856" y="0" z="-11.7489" />
                    <point x="-9.1946" y="0" z="-8.9084" />
                    <point x="-11.9038" y="0" z="-4.7117" />
                    <point x="-12.8008" y="0" z="0.2024" />
                    <point x="-11.7489" y="0" z="5.0856" />
                    <point x="-8.9084" y="0" z="9.1946" />
                    <point x="-4.7117" y="0" z="11.9038" />
                    <point x="0.2024" y="0" z="12.8008" />
                    <point x="5.0856" y="0" z="11.7489" />
                    <point x="9.1946" y="0" z="8.9084" />
                    <point x="11.9038" y="0" z="4.7117" />
                    <point x="12.8008" y="0" z="-0.2024" />
                    <point x="11.7489" y="0" z="-5.0856" />
                    <point x="8.9084" y="0" z="-9.1946" />
                    <point x="4.7117" y="0" z="-11.9038" />
                </translate>
            </transform>
            <group>
                <transform>
                    <rotate angle="177" x="0" y="0" z="1" />
                    <rotate time="486" x="0" y="-1" z="0" />
                    <scale x="0.6332" y="0.6332" z="0.6332" />
                </transform>
                <models>
                    <model file="planet.3d">
                        <texture file="venus.png" />
                        <color>
                            <diffuse R="235" G="235" B="235" />
                            <ambient R="35" G="35" B="35" />
                        </color>
                    </model>
                </models>
            </group>
        </group>
        <!-- Earth: orbit 14 units, 20 s a lap -->
        <group>
            <transform>
                <rotate angle="0" x="1" y="0" z="0" />
                <translate time="20">
                    <point x="-1.039" y="0" z="-13.9614" />
                    <point x="-6.3027" y="0" z="-12.501" />
                    <point x="-10.6069" y="0" z="-9.1375" />
                    <point x="-13.2963" y="0" z="-4.3829" />
                    <point x="-13.9614" y="0" z="1.039" />
                    <point x="-12.501" y="0" z="6.3027" />
                    <point x="-9.1375" y="0" z="10.6069" />
                    <point x="-4.3829" y="0" z="13.2963" />
                    <point x="1.039" y="0" z="13.9614" />
                    <point x="6.3027" y="0" z="12.501" />
                    <point x="10.6069" y="0" z="9.1375" />
                    <point x="13.2963" y="0" z="4.3829" />
                    <point x="13.9614" y="0" z="-1.039" />
                    <point x="12.501" y="0" z="-6.3027" />
                    <point x="9.1375" y="0" z="-10.6069" />
                    <point x="4.3829" y="0" z="-13.2963" />
                </translate>
            </transform>
            <group>
                <transform>
                    <rotate angle="23.4" x="0" y="0" z="1" />
                    <rotate time="2" x="0" y="1" z="0" />
                    <scale x="0.65" y="0.65" z="0.65" />
                </transform>
                <models>
                    <model file="planet.3d">
                        <texture file="earth.png" />
                        <color>
                            <diffuse R="235" G="235" B="235" />
                            <ambient R="35" G="35" B="35" />
                        </color>
                    </model>
                </models>
            </group>
            <group> <!-- Moon -->
                <transform>
                    <rotate angle="309.6002" x="0" y="1" z="0" />
                    <rotate time="1.4949" x="0" y="1" z="0" />
                    <translate x="1.45" y="0" z="0" />
                    <scale x="0.12" y="0.12" z="0.12" />
                </transform>
                <models>
                    <model file="moon.3d">
                        <texture file="moon.png" />
                        <color>
                            <diffuse R="220" G="220" B="215" />
                            <ambient R="33" G="33" B="32" />
                        </color>
                    </model>
                </models>
            </group>
        </group>
        <!-- Mars: orbit 15.876 units, 37.62 s a lap -->
        <group>
            <transform>
                <rotate angle="1.85" x="1" y="0" z="0" />
                <translate time="37.62">
                    <point x="9.5432" y="0" z="12.6876" />
                    <point x="13.6721" y="0" z="8.0698" />
                    <point x="15.7196" y="0" z="2.2234" />
                    <point x="15.3739" y="0" z="-3.9614" />
                    <point x="12.6876" y="0" z="-9.5432" />
                    <point x="8.0698" y="0" z="-13.6721" />
                    <point x="2.2234" y="0" z="-15.7196" />
                    <point x="-3.9614" y="0" z="-15.3739" />
                    <point x="-9.5432" y="0" z="-12.6876" />
                    <point x="-13.6721" y="0" z="-8.0698" />
                    <point x="-15.7196" y="0" z="-2.2234" />
                    <point x="-15.3739" y="0" z="3.9614" />
                    <point x="-12.6876" y="0" z="9.5432" />
                    <point x="-8.0698" y="0" z="13.6721" />
                    <point x="-2.2234" y="0" z="15.7196" />
                    <point x="3.9614" y="0" z="15.3739" />
                </translate>
            </transform>
            <group>
                <transform>
                    <rotate angle="25.2" x="0" y="0" z="1" />
                    <rotate time="2.06" x="0" y="1" z="0" />
                    <scale x="0.4741" y="0.4741" z="0.4741" />
                </transform>
                <models>
                    <model file="planet.3d">
                        <texture file="mars.png" />
                        <color>
                            <diffuse R="235" G="235" B="235" />
                            <ambient R="35" G="35" B="35" />
                        </color>
                    </model>
                </models>
            </group>
            <group> <!-- Phobos -->
                <transform>
                    <rotate angle="80.3824" x="0" y="1" z="0" />
                    <rotate time="0.0175" x="0" y="1" z="0" />
                    <translate x="0.9241" y="0" z="0" />
                    <scale x="0.05" y="0.05" z="0.05" />
                </transform>
                <models>
                    <model file="moon.3d">
                        <texture file="moon.png" />
                        <color>
                            <diffuse R="220" G="220" B="215" />
                            <ambient R="33" G="33" B="32" />
                        </color>
                    </model>
                </models>
            </group>
            <group> <!-- Deimos -->
                <transform>
                    <rotate angle="216.371" x="0" y="1" z="0" />
                    <rotate time="0.069" x="0" y="1" z="0" />
                    <translate x="1.0741" y="0" z="0" />
                    <scale x="0.04" y="0.04" z="0.04" />
                </transform>
                <models>
                    <model file="moon.3d">
                        <texture file="moon.png" />
                        <color>
                            <diffuse R="220" G="220" B="215" />
                            <ambient R="33" G="33" B="32" />
                        </color>
                    </model>
                </models>
            </group>
        </group>
        <!-- Jupiter: orbit 24.2481 units, 237.2 s a lap -->
        <group>
            <transform>
                <rotate angle="1.3" x="1" y="0" z="0" />
                <translate time="237.2">
                    <point x="-8.4368" y="0" z="-22.733" />
                    <point x="-16.4941" y="0" z="-17.7739" />
                    <point x="-22.0404" y="0" z="-10.1089" />
                    <point x="-24.2312" y="0" z="-0.9049" />
                    <point x="-22.733" y="0" z="8.4368" />
                    <point x="-17.7739" y="0" z="16.4941" />
                    <point x="-10.1089" y="0" z="22.0404" />
                    <point x="-0.9049" y="0" z="24.2312" />
                    <point x="8.4368" y="0" z="22.733" />
                    <point x="16.4941" y="0" z="17.7739" />
                    <point x="22.0404" y="0" z="10.1089" />
                    <point x="24.2312" y="0" z="0.9049" />
                    <point x="22.733" y="0" z="-8.4368" />
                    <point x="17.7739" y="0" z="-16.4941" />
                    <point x="10.1089" y="0" z="-22.0404" />
                    <point x="0.9049" y="0" z="-24.2312" />
                </translate>
            </transform>
            <group>
                <transform>
                    <rotate angle="3.1" x="0" y="0" z="1" />
                    <rotate time="0.82" x="0" y="1" z="0" />
                    <scale x="2.1763" y="2.1763" z="2.1763" />
                </transform>
                <models>
                    <model file="planet.3d">
                        <texture file="jupiter.png" />
                        <color>
                            <diffuse R="235" G="235" B="235" />
                            <ambient R="35" G="35" B="35" />
                        </color>
                    </model>
                </models>
            </group>
            <group> <!-- Io -->
                <transform>
                    <rotate angle="282.0144" x="0" y="1" z="0" />
                    <rotate time="0.0969" x="0" y="1" z="0" />
                    <translate x="3.8763" y="0" z="0" />
                    <scale x="0.12" y="0.12" z="0.12" />
                </transform>
                <models>
                    <model file="moon.3d">
                        <texture file="moon.png" />
                        <color>
                            <diffuse R="220" G="220" B="215" />
                            <ambient R="33" G="33" B="32" />
                        </color>
                    </model>
                </models>
            </group>
            <group> <!-- Europa -->
                <transform>
                    <rotate angle="197.2121" x="0" y="1" z="0" />
                    <rotate time="0.1944" x="0" y="1" z="0" />
                    <translate x="4.1763" y="0" z="0" />
                    <scale x="0.1" y="0.1" z="0.1" />
                </transform>
                <models>
                    <model file="moon.3d">
                        <texture file="moon.png" />
                        <color>
                            <diffuse R="220" G="220" B="215" />
                            <ambient R="33" G="33" B="32" />
                        </color>
                    </model>
                </models>
            </group>
            <group> <!-- Ganymede -->
                <transform>
                    <rotate angle="262.994" x="0" y="1" z="0" />
                    <rotate time="0.3915" x="0" y="1" z="0" />
                    <translate x="4.5763" y="0" z="0" />
                    <scale x="0.16" y="0.16" z="0.16" />
                </transform>
                <models>
                    <model file="moon.3d">
                        <texture file="moon.png" />
                        <color>
                            <diffuse R="220" G="220" B="215" />
                            <ambient R="33" G="33" B="32" />
                        </color>
                    </model>
                </models>
            </group>
            <group> <!-- Callisto -->
                <transform>
                    <rotate angle="276.5215" x="0" y="1" z="0" />
                    <rotate time="0.9144" x="0" y="1" z="0" />
                    <translate x="5.0763" y="0" z="0" />
                    <scale x="0.15" y="0.15" z="0.15" />
                </transform>
                <models>
                    <model file="moon.3d">
                        <texture file="moon.png" />
                        <color>
                            <diffuse R="220" G="220" B="215" />
                            <ambient R="33" G="33" B="32" />
                        </color>
                    </model>
                </models>
            </group>
        </group>
        <!-- Saturn: orbit 30.7056 units, 589 s a lap -->
        <group>
            <transform>
                <rotate angle="2.5" x="1" y="0" z="0" />
                <translate time="589">
                    <point x="-30.705" y="0" z="0.1979" />
                    <point x="-28.292" y="0" z="11.9332" />
                    <point x="-21.5717" y="0" z="21.8517" />
                    <point x="-11.5674" y="0" z="28.4435" />
                    <point x="0.1979" y="0" z="30.705" />
                    <point x="11.9332" y="0" z="28.292" />
                    <point x="21.8517" y="0" z="21.5717" />
                    <point x="28.4435" y="0" z="11.5674" />
                    <point x="30.705" y="0" z="-0.1979" />
                    <point x="28.292" y="0" z="-11.9332" />
                    <point x="21.5717" y="0" z="-21.8517" />
                    <point x="11.5674" y="0" z="-28.4435" />
                    <point x="-0.1979" y="0" z="-30.705" />
                    <point x="-11.9332" y="0" z="-28.292" />
                    <point x="-21.8517" y="0" z="-21.5717" />
                    <point x="-28.4435" y="0" z="-11.5674" />
                </translate>
            </transform>
            <group>
                <transform>
                    <rotate angle="26.7" x="0" y="0" z="1" />
                    <rotate time="0.88" x="0" y="1" z="0" />
                    <scale x="1.9982" y="1.9982" z="1.9982" />
                </transform>
                <models>
                    <model file="planet.3d">
                        <texture file="saturn.png" />
                        <color>
                            <diffuse R="235" G="235" B="235" />
                            <ambient R="35" G="35" B="35" />
                        </color>
                    </model>
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="26.7" x="0" y="0" z="1" />
                    <scale x="1.9982" y="1.9982" z="1.9982" />
                </transform>
                <models>
                    <model file="saturn_ring.3d">
                        <texture file="saturn_ring.png" />
                        <color>
                            <diffuse R="240" G="240" B="240" />
                            <ambient R="96" G="96" B="96" />
                        </color>
                    </model>
                </models>
            </group>
            <group> <!-- Titan -->
                <transform>
                    <rotate angle="211.1475" x="0" y="1" z="0" />
                    <rotate time="0.8706" x="0" y="1" z="0" />
                    <translate x="4.9982" y="0" z="0" />
                    <scale x="0.16" y="0.16" z="0.16" />
                </transform>
                <models>
                    <model file="moon.3d">
                        <texture file="moon.png" />
                        <color>
                            <diffuse R="220" G="220" B="215" />
                            <ambient R="33" G="33" B="32" />
                        </color>
                    </model>
                </models>
            </group>
            <group> <!-- Rhea -->
                <transform>
                    <rotate angle="86.3763" x="0" y="1" z="0" />
                    <rotate time="0.2464" x="0" y="1" z="0" />
                    <translate x="4.6982" y="0" z="0" />
                    <scale x="0.07" y="0.07" z="0.07" />
                </transform>
                <models>
                    <model file="moon.3d">
                        <texture file="moon.png" />
                        <color>
                            <diffuse R="220" G="220" B="215" />
                            <ambient R="33" G="33" B="32" />
                        </color>
                    </model>
                </models>
            </group>
        </group>
        <!-- Uranus: orbit 41.0451 units, 1680.4 s a lap -->
        <group>
            <transform>
                <rotate angle="0.8" x="1" y="0" z="0" />
                <translate time="1680.4">
                    <point x="-26.9894" y="0" z="-30.9237" />
                    <point x="-36.7689" y="0" z="-18.2414" />
                    <point x="-40.9507" y="0" z="-2.782" />
                    <point x="-38.8982" y="0" z="13.1009" />
                    <point x="-30.9237" y="0" z="26.9894" />
                    <point x="-18.2414" y="0" z="36.7689" />
                    <point x="-2.782" y="0" z="40.9507" />
                    <point x="13.1009" y="0" z="38.8982" />
                    <point x="26.9894" y="0" z="30.9237" />
                    <point x="36.7689" y="0" z="18.2414" />
                    <point x="40.9507" y="0" z="2.782" />
                    <point x="38.8982" y="0" z="-13.1009" />
                    <point x="30.9237" y="0" z="-26.9894" />
                    <point x="18.2414" y="0" z="-36.7689" />
                    <point x="2.782" y="0" z="-40.9507" />
                    <point x="-13.1009" y="0" z="-38.8982" />
                </translate>
            </transform>
            <group>
                <transform>
                    <rotate angle="97.8" x="0" y="0" z="1" />
                    <rotate time="1.44" x="0" y="-1" z="0" />
                    <scale x="1.3016" y="1.3016" z="1.3016" />
                </transform>
                <models>
                    <model file="planet.3d">
                        <texture file="uranus.png" />
                        <color>
                            <diffuse R="235" G="235" B="235" />
                            <ambient R="35" G="35" B="35" />
                        </color>
                    </model>
                </models>
            </group>
            <group> <!-- Titania -->
                <transform>
                    <rotate angle="39.8652" x="0" y="1" z="0" />
                    <rotate time="0.4764" x="0" y="1" z="0" />
                    <translate x="2.4016" y="0" z="0" />
                    <scale x="0.07" y="0.07" z="0.07" />
                </transform>
                <models>
                    <model file="moon.3d">
                        <texture file="moon.png" />
                        <color>
                            <diffuse R="220" G="220" B="215" />
                            <ambient R="33" G="33" B="32" />
                        </color>
                    </model>
                </models>
            </group>
        </group>
        <!-- Neptune: orbit 49.8689 units, 3296 s a lap -->
        <group>
            <transform>
                <rotate angle="1.8" x="1" y="0" z="0" />
                <translate time="3296">
                    <point x="-45.5454" y="0" z="20.3106" />
                    <point x="-34.306" y="0" z="36.194" />
                    <point x="-17.8437" y="0" z="46.5672" />
                    <point x="1.3351" y="0" z="49.851" />
                    <point x="20.3106" y="0" z="45.5454" />
                    <point x="36.194" y="0" z="34.306" />
                    <point x="46.5672" y="0" z="17.8437" />
                    <point x="49.851" y="0" z="-1.3351" />
                    <point x="45.5454" y="0" z="-20.3106" />
                    <point x="34.306" y="0" z="-36.194" />
                    <point x="17.8437" y="0" z="-46.5672" />
                    <point x="-1.3351" y="0" z="-49.851" />
                    <point x="-20.3106" y="0" z="-45.5454" />
                    <point x="-36.194" y="0" z="-34.306" />
                    <point x="-46.5672" y="0" z="-17.8437" />
                    <point x="-49.851" y="0" z="1.3351" />
                </translate>
            </transform>
            <group>
                <transform>
                    <rotate angle="28.3" x="0" y="0" z="1" />
                    <rotate time="1.34" x="0" y="1" z="0" />
                    <scale x="1.2804" y="1.2804" z="1.2804" />
                </transform>
                <models>
                    <model file="planet.3d">
                        <texture file="neptune.png" />
                        <color>
                            <diffuse R="235" G="235" B="235" />
                            <ambient R="35" G="35" B="35" />
                        </color>
                    </model>
                </models>
            </group>
            <group> <!-- Triton -->
                <transform>
                    <rotate angle="161.8757" x="0" y="1" z="0" />
                    <rotate time="0.3231" x="0" y="-1" z="0" />
                    <translate x="2.3804" y="0" z="0" />
                    <scale x="0.09" y="0.09" z="0.09" />
                </transform>
                <models>
                    <model file="moon.3d">
                        <texture file="moon.png" />
                        <color>
                            <diffuse R="220" G="220" B="215" />
                            <ambient R="33" G="33" B="32" />
                        </color>
                    </model>
                </models>
            </group>
        </group>
        <!-- the asteroid belt: 300 bodies between 2.1 and 3.3 AU, each at its own Kepler speed -->
        <group>
            <group>
                <transform>
                    <rotate angle="244.58" x="0" y="1" z="0" />
                    <rotate time="107.9873" x="0" y="1" z="0" />
                    <translate x="20.0347" y="-0.2318" z="0" />
                    <scale x="0.0711" y="0.0498" z="0.0711" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="289.8489" x="0" y="1" z="0" />
                    <rotate time="118.5837" x="0" y="1" z="0" />
                    <translate x="20.4795" y="0.3997" z="0" />
                    <scale x="0.0858" y="0.0691" z="0.0858" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="200.6822" x="0" y="1" z="0" />
                    <rotate time="64.8884" x="0" y="1" z="0" />
                    <translate x="17.8432" y="-0.1663" z="0" />
                    <scale x="0.0504" y="0.0395" z="0.0504" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="207.8724" x="0" y="1" z="0" />
                    <rotate time="111.9082" x="0" y="1" z="0" />
                    <translate x="20.2026" y="-0.3802" z="0" />
                    <scale x="0.0722" y="0.0639" z="0.0722" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="143.5584" x="0" y="1" z="0" />
                    <rotate time="80.7827" x="0" y="1" z="0" />
                    <translate x="18.7405" y="0.0686" z="0" />
                    <scale x="0.0553" y="0.0442" z="0.0553" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="270.0528" x="0" y="1" z="0" />
                    <rotate time="67.0387" x="0" y="1" z="0" />
                    <translate x="17.9726" y="0.0801" z="0" />
                    <scale x="0.0604" y="0.0481" z="0.0604" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="151.1878" x="0" y="1" z="0" />
                    <rotate time="114.4923" x="0" y="1" z="0" />
                    <translate x="20.3111" y="0.341" z="0" />
                    <scale x="0.0455" y="0.036" z="0.0455" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="80.829" x="0" y="1" z="0" />
                    <rotate time="89.7972" x="0" y="1" z="0" />
                    <translate x="19.1978" y="-0.2968" z="0" />
                    <scale x="0.0315" y="0.0195" z="0.0315" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="36.9275" x="0" y="1" z="0" />
                    <rotate time="101.1089" x="0" y="1" z="0" />
                    <translate x="19.7302" y="0.0978" z="0" />
                    <scale x="0.0832" y="0.0656" z="0.0832" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="318.9316" x="0" y="1" z="0" />
                    <rotate time="87.6751" x="0" y="1" z="0" />
                    <translate x="19.093" y="0.1013" z="0" />
                    <scale x="0.0437" y="0.0342" z="0.0437" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="355.4012" x="0" y="1" z="0" />
                    <rotate time="86.9275" x="0" y="1" z="0" />
                    <translate x="19.0557" y="0.0365" z="0" />
                    <scale x="0.0858" y="0.0707" z="0.0858" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="287.9287" x="0" y="1" z="0" />
                    <rotate time="98.9598" x="0" y="1" z="0" />
                    <translate x="19.6322" y="0.0015" z="0" />
                    <scale x="0.0485" y="0.0384" z="0.0485" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="105.9747" x="0" y="1" z="0" />
                    <rotate time="112.4183" x="0" y="1" z="0" />
                    <translate x="20.2241" y="-0.1848" z="0" />
                    <scale x="0.056" y="0.0343" z="0.056" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="164.9619" x="0" y="1" z="0" />
                    <rotate time="98.0954" x="0" y="1" z="0" />
                    <translate x="19.5924" y="0.0183" z="0" />
                    <scale x="0.0658" y="0.0524" z="0.0658" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="174.8049" x="0" y="1" z="0" />
                    <rotate time="114.7987" x="0" y="1" z="0" />
                    <translate x="20.3238" y="0.009" z="0" />
                    <scale x="0.0456" y="0.0424" z="0.0456" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="326.6158" x="0" y="1" z="0" />
                    <rotate time="107.5579" x="0" y="1" z="0" />
                    <translate x="20.0161" y="0.2651" z="0" />
                    <scale x="0.0635" y="0.0461" z="0.0635" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="248.1599" x="0" y="1" z="0" />
                    <rotate time="114.496" x="0" y="1" z="0" />
                    <translate x="20.3112" y="0.2281" z="0" />
                    <scale x="0.0359" y="0.0289" z="0.0359" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="348.2164" x="0" y="1" z="0" />
                    <rotate time="85.9607" x="0" y="1" z="0" />
                    <translate x="19.0071" y="0.274" z="0" />
                    <scale x="0.0879" y="0.0696" z="0.0879" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="179.4315" x="0" y="1" z="0" />
                    <rotate time="64.2486" x="0" y="1" z="0" />
                    <translate x="17.8041" y="-0.3227" z="0" />
                    <scale x="0.046" y="0.0413" z="0.046" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="5.0517" x="0" y="1" z="0" />
                    <rotate time="83.5368" x="0" y="1" z="0" />
                    <translate x="18.8837" y="-0.3998" z="0" />
                    <scale x="0.057" y="0.0474" z="0.057" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="285.7574" x="0" y="1" z="0" />
                    <rotate time="115.4871" x="0" y="1" z="0" />
                    <translate x="20.3524" y="-0.2017" z="0" />
                    <scale x="0.035" y="0.0297" z="0.035" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="240.6518" x="0" y="1" z="0" />
                    <rotate time="104.0387" x="0" y="1" z="0" />
                    <translate x="19.8615" y="0.1083" z="0" />
                    <scale x="0.0874" y="0.0578" z="0.0874" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="277.03" x="0" y="1" z="0" />
                    <rotate time="77.9275" x="0" y="1" z="0" />
                    <translate x="18.5886" y="0.3599" z="0" />
                    <scale x="0.065" y="0.0518" z="0.065" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="80.254" x="0" y="1" z="0" />
                    <rotate time="102.0874" x="0" y="1" z="0" />
                    <translate x="19.7743" y="0.0703" z="0" />
                    <scale x="0.0381" y="0.0375" z="0.0381" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="30.396" x="0" y="1" z="0" />
                    <rotate time="111.8774" x="0" y="1" z="0" />
                    <translate x="20.2013" y="0.1348" z="0" />
                    <scale x="0.0603" y="0.0587" z="0.0603" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="110.1616" x="0" y="1" z="0" />
                    <rotate time="106.015" x="0" y="1" z="0" />
                    <translate x="19.9488" y="-0.0704" z="0" />
                    <scale x="0.0849" y="0.0784" z="0.0849" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="5.0875" x="0" y="1" z="0" />
                    <rotate time="89.9186" x="0" y="1" z="0" />
                    <translate x="19.2037" y="-0.3151" z="0" />
                    <scale x="0.0418" y="0.0399" z="0.0418" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="127.225" x="0" y="1" z="0" />
                    <rotate time="63.5636" x="0" y="1" z="0" />
                    <translate x="17.762" y="0.2156" z="0" />
                    <scale x="0.0508" y="0.031" z="0.0508" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="109.3218" x="0" y="1" z="0" />
                    <rotate time="89.3462" x="0" y="1" z="0" />
                    <translate x="19.1757" y="-0.1392" z="0" />
                    <scale x="0.0497" y="0.0322" z="0.0497" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="289.7779" x="0" y="1" z="0" />
                    <rotate time="116.5611" x="0" y="1" z="0" />
                    <translate x="20.3968" y="-0.2769" z="0" />
                    <scale x="0.0643" y="0.0519" z="0.0643" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="215.3591" x="0" y="1" z="0" />
                    <rotate time="84.8328" x="0" y="1" z="0" />
                    <translate x="18.9499" y="0.1428" z="0" />
                    <scale x="0.0502" y="0.0315" z="0.0502" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="331.724" x="0" y="1" z="0" />
                    <rotate time="82.8331" x="0" y="1" z="0" />
                    <translate x="18.8474" y="-0.3638" z="0" />
                    <scale x="0.0417" y="0.0341" z="0.0417" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="271.6955" x="0" y="1" z="0" />
                    <rotate time="109.5204" x="0" y="1" z="0" />
                    <translate x="20.1008" y="-0.2492" z="0" />
                    <scale x="0.0571" y="0.0505" z="0.0571" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="190.7772" x="0" y="1" z="0" />
                    <rotate time="111.9939" x="0" y="1" z="0" />
                    <translate x="20.2062" y="0.2283" z="0" />
                    <scale x="0.0377" y="0.0305" z="0.0377" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="303.9749" x="0" y="1" z="0" />
                    <rotate time="117.0671" x="0" y="1" z="0" />
                    <translate x="20.4176" y="-0.088" z="0" />
                    <scale x="0.0396" y="0.0305" z="0.0396" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="109.7673" x="0" y="1" z="0" />
                    <rotate time="83.6978" x="0" y="1" z="0" />
                    <translate x="18.8919" y="-0.1247" z="0" />
                    <scale x="0.0347" y="0.0245" z="0.0347" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="149.6655" x="0" y="1" z="0" />
                    <rotate time="88.5893" x="0" y="1" z="0" />
                    <translate x="19.1383" y="-0.0258" z="0" />
                    <scale x="0.0768" y="0.0561" z="0.0768" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="286.7769" x="0" y="1" z="0" />
                    <rotate time="87.6715" x="0" y="1" z="0" />
                    <translate x="19.0928" y="0.2374" z="0" />
                    <scale x="0.0372" y="0.0345" z="0.0372" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="343.3226" x="0" y="1" z="0" />
                    <rotate time="110.085" x="0" y="1" z="0" />
                    <translate x="20.125" y="0.3029" z="0" />
                    <scale x="0.0439" y="0.0377" z="0.0439" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="305.8176" x="0" y="1" z="0" />
                    <rotate time="83.345" x="0" y="1" z="0" />
                    <translate x="18.8738" y="0.1363" z="0" />
                    <scale x="0.077" y="0.0758" z="0.077" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="202.3209" x="0" y="1" z="0" />
                    <rotate time="80.119" x="0" y="1" z="0" />
                    <translate x="18.7055" y="0.0579" z="0" />
                    <scale x="0.0394" y="0.0321" z="0.0394" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="200.0879" x="0" y="1" z="0" />
                    <rotate time="66.6751" x="0" y="1" z="0" />
                    <translate x="17.9509" y="0.0544" z="0" />
                    <scale x="0.073" y="0.05" z="0.073" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="200.0643" x="0" y="1" z="0" />
                    <rotate time="76.8681" x="0" y="1" z="0" />
                    <translate x="18.5313" y="-0.3188" z="0" />
                    <scale x="0.0461" y="0.0325" z="0.0461" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="246.437" x="0" y="1" z="0" />
                    <rotate time="116.9561" x="0" y="1" z="0" />
                    <translate x="20.413" y="0.2073" z="0" />
                    <scale x="0.0403" y="0.0358" z="0.0403" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="182.3856" x="0" y="1" z="0" />
                    <rotate time="70.7929" x="0" y="1" z="0" />
                    <translate x="18.192" y="-0.1786" z="0" />
                    <scale x="0.0678" y="0.0634" z="0.0678" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="93.909" x="0" y="1" z="0" />
                    <rotate time="76.6616" x="0" y="1" z="0" />
                    <translate x="18.52" y="-0.3497" z="0" />
                    <scale x="0.0489" y="0.0374" z="0.0489" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="149.2302" x="0" y="1" z="0" />
                    <rotate time="113.2901" x="0" y="1" z="0" />
                    <translate x="20.2608" y="-0.3877" z="0" />
                    <scale x="0.0766" y="0.0489" z="0.0766" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="246.8975" x="0" y="1" z="0" />
                    <rotate time="62.0664" x="0" y="1" z="0" />
                    <translate x="17.669" y="0.0612" z="0" />
                    <scale x="0.0374" y="0.0364" z="0.0374" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="218.6118" x="0" y="1" z="0" />
                    <rotate time="80.0251" x="0" y="1" z="0" />
                    <translate x="18.7005" y="0.1238" z="0" />
                    <scale x="0.0768" y="0.065" z="0.0768" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="77.629" x="0" y="1" z="0" />
                    <rotate time="115.0072" x="0" y="1" z="0" />
                    <translate x="20.3325" y="-0.0299" z="0" />
                    <scale x="0.049" y="0.0486" z="0.049" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="310.0683" x="0" y="1" z="0" />
                    <rotate time="112.0314" x="0" y="1" z="0" />
                    <translate x="20.2078" y="0.1451" z="0" />
                    <scale x="0.0712" y="0.069" z="0.0712" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="128.2744" x="0" y="1" z="0" />
                    <rotate time="82.2493" x="0" y="1" z="0" />
                    <translate x="18.8171" y="0.1883" z="0" />
                    <scale x="0.0868" y="0.0673" z="0.0868" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="104.2401" x="0" y="1" z="0" />
                    <rotate time="62.1024" x="0" y="1" z="0" />
                    <translate x="17.6712" y="0.3666" z="0" />
                    <scale x="0.0717" y="0.066" z="0.0717" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="114.7977" x="0" y="1" z="0" />
                    <rotate time="67.3551" x="0" y="1" z="0" />
                    <translate x="17.9914" y="0.3224" z="0" />
                    <scale x="0.0761" y="0.0621" z="0.0761" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="259.8042" x="0" y="1" z="0" />
                    <rotate time="79.5784" x="0" y="1" z="0" />
                    <translate x="18.6769" y="-0.3099" z="0" />
                    <scale x="0.0637" y="0.054" z="0.0637" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="127.4546" x="0" y="1" z="0" />
                    <rotate time="67.1376" x="0" y="1" z="0" />
                    <translate x="17.9785" y="0.1183" z="0" />
                    <scale x="0.0375" y="0.0324" z="0.0375" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="128.1497" x="0" y="1" z="0" />
                    <rotate time="62.3721" x="0" y="1" z="0" />
                    <translate x="17.6881" y="-0.0927" z="0" />
                    <scale x="0.0647" y="0.045" z="0.0647" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="45.0749" x="0" y="1" z="0" />
                    <rotate time="84.0983" x="0" y="1" z="0" />
                    <translate x="18.9125" y="0.0343" z="0" />
                    <scale x="0.0432" y="0.0373" z="0.0432" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="142.869" x="0" y="1" z="0" />
                    <rotate time="115.6477" x="0" y="1" z="0" />
                    <translate x="20.359" y="-0.196" z="0" />
                    <scale x="0.071" y="0.0468" z="0.071" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="172.3836" x="0" y="1" z="0" />
                    <rotate time="62.0866" x="0" y="1" z="0" />
                    <translate x="17.6702" y="-0.1889" z="0" />
                    <scale x="0.0466" y="0.0338" z="0.0466" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="302.2392" x="0" y="1" z="0" />
                    <rotate time="116.2662" x="0" y="1" z="0" />
                    <translate x="20.3846" y="0.0424" z="0" />
                    <scale x="0.0656" y="0.0564" z="0.0656" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="95.4802" x="0" y="1" z="0" />
                    <rotate time="117.3734" x="0" y="1" z="0" />
                    <translate x="20.4301" y="0.1064" z="0" />
                    <scale x="0.0608" y="0.0549" z="0.0608" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="4.1074" x="0" y="1" z="0" />
                    <rotate time="78.1573" x="0" y="1" z="0" />
                    <translate x="18.6009" y="0.3825" z="0" />
                    <scale x="0.0695" y="0.0548" z="0.0695" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="310.3586" x="0" y="1" z="0" />
                    <rotate time="117.951" x="0" y="1" z="0" />
                    <translate x="20.4537" y="0.3418" z="0" />
                    <scale x="0.0707" y="0.0681" z="0.0707" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="342.36" x="0" y="1" z="0" />
                    <rotate time="82.8284" x="0" y="1" z="0" />
                    <translate x="18.8471" y="-0.214" z="0" />
                    <scale x="0.0886" y="0.0825" z="0.0886" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="129.2792" x="0" y="1" z="0" />
                    <rotate time="79.6471" x="0" y="1" z="0" />
                    <translate x="18.6805" y="0.1096" z="0" />
                    <scale x="0.0421" y="0.0345" z="0.0421" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="209.0087" x="0" y="1" z="0" />
                    <rotate time="87.2012" x="0" y="1" z="0" />
                    <translate x="19.0694" y="-0.2497" z="0" />
                    <scale x="0.0773" y="0.0658" z="0.0773" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="342.1593" x="0" y="1" z="0" />
                    <rotate time="69.06" x="0" y="1" z="0" />
                    <translate x="18.0917" y="0.251" z="0" />
                    <scale x="0.0836" y="0.0781" z="0.0836" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="230.0819" x="0" y="1" z="0" />
                    <rotate time="100.966" x="0" y="1" z="0" />
                    <translate x="19.7237" y="-0.3326" z="0" />
                    <scale x="0.0777" y="0.0582" z="0.0777" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="266.2272" x="0" y="1" z="0" />
                    <rotate time="102.7411" x="0" y="1" z="0" />
                    <translate x="19.8037" y="0.399" z="0" />
                    <scale x="0.0383" y="0.0232" z="0.0383" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="209.6598" x="0" y="1" z="0" />
                    <rotate time="72.5352" x="0" y="1" z="0" />
                    <translate x="18.2913" y="0.0581" z="0" />
                    <scale x="0.0809" y="0.0795" z="0.0809" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="185.9745" x="0" y="1" z="0" />
                    <rotate time="81.7616" x="0" y="1" z="0" />
                    <translate x="18.7917" y="0.1152" z="0" />
                    <scale x="0.0878" y="0.0582" z="0.0878" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="263.7273" x="0" y="1" z="0" />
                    <rotate time="89.2498" x="0" y="1" z="0" />
                    <translate x="19.1709" y="-0.1331" z="0" />
                    <scale x="0.0351" y="0.0248" z="0.0351" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="283.4078" x="0" y="1" z="0" />
                    <rotate time="63.0463" x="0" y="1" z="0" />
                    <translate x="17.73" y="-0.2702" z="0" />
                    <scale x="0.0656" y="0.047" z="0.0656" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="350.1915" x="0" y="1" z="0" />
                    <rotate time="91.1773" x="0" y="1" z="0" />
                    <translate x="19.265" y="-0.249" z="0" />
                    <scale x="0.0514" y="0.0462" z="0.0514" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="172.8044" x="0" y="1" z="0" />
                    <rotate time="61.3574" x="0" y="1" z="0" />
                    <translate x="17.6244" y="-0.0619" z="0" />
                    <scale x="0.0664" y="0.0614" z="0.0664" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="358.8517" x="0" y="1" z="0" />
                    <rotate time="113.5516" x="0" y="1" z="0" />
                    <translate x="20.2718" y="-0.2633" z="0" />
                    <scale x="0.0887" y="0.0716" z="0.0887" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="59.0177" x="0" y="1" z="0" />
                    <rotate time="70.471" x="0" y="1" z="0" />
                    <translate x="18.1735" y="0.3098" z="0" />
                    <scale x="0.0623" y="0.0503" z="0.0623" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="0.7174" x="0" y="1" z="0" />
                    <rotate time="112.2822" x="0" y="1" z="0" />
                    <translate x="20.2184" y="-0.1004" z="0" />
                    <scale x="0.0686" y="0.0513" z="0.0686" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="219.6067" x="0" y="1" z="0" />
                    <rotate time="72.4837" x="0" y="1" z="0" />
                    <translate x="18.2883" y="-0.2988" z="0" />
                    <scale x="0.0393" y="0.039" z="0.0393" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="261.5847" x="0" y="1" z="0" />
                    <rotate time="87.8196" x="0" y="1" z="0" />
                    <translate x="19.1002" y="-0.095" z="0" />
                    <scale x="0.0824" y="0.0698" z="0.0824" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="327.4198" x="0" y="1" z="0" />
                    <rotate time="97.6005" x="0" y="1" z="0" />
                    <translate x="19.5695" y="-0.3032" z="0" />
                    <scale x="0.0509" y="0.0411" z="0.0509" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="164.1362" x="0" y="1" z="0" />
                    <rotate time="108.8651" x="0" y="1" z="0" />
                    <translate x="20.0727" y="0.0683" z="0" />
                    <scale x="0.071" y="0.045" z="0.071" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="178.1326" x="0" y="1" z="0" />
                    <rotate time="105.7394" x="0" y="1" z="0" />
                    <translate x="19.9367" y="-0.1504" z="0" />
                    <scale x="0.0353" y="0.0318" z="0.0353" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="182.258" x="0" y="1" z="0" />
                    <rotate time="73.0295" x="0" y="1" z="0" />
                    <translate x="18.3191" y="-0.1346" z="0" />
                    <scale x="0.0495" y="0.0477" z="0.0495" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="145.105" x="0" y="1" z="0" />
                    <rotate time="102.2967" x="0" y="1" z="0" />
                    <translate x="19.7837" y="-0.2586" z="0" />
                    <scale x="0.0814" y="0.0751" z="0.0814" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="125.4768" x="0" y="1" z="0" />
                    <rotate time="72.7039" x="0" y="1" z="0" />
                    <translate x="18.3008" y="0.2297" z="0" />
                    <scale x="0.0713" y="0.0545" z="0.0713" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="55.5763" x="0" y="1" z="0" />
                    <rotate time="107.2604" x="0" y="1" z="0" />
                    <translate x="20.0032" y="0.1944" z="0" />
                    <scale x="0.0529" y="0.0456" z="0.0529" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="300.8326" x="0" y="1" z="0" />
                    <rotate time="67.6396" x="0" y="1" z="0" />
                    <translate x="18.0083" y="-0.144" z="0" />
                    <scale x="0.0461" y="0.0431" z="0.0461" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="225.6757" x="0" y="1" z="0" />
                    <rotate time="85.4654" x="0" y="1" z="0" />
                    <translate x="18.9821" y="-0.2126" z="0" />
                    <scale x="0.0387" y="0.0383" z="0.0387" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="105.649" x="0" y="1" z="0" />
                    <rotate time="92.3818" x="0" y="1" z="0" />
                    <translate x="19.3232" y="-0.0335" z="0" />
                    <scale x="0.0374" y="0.0284" z="0.0374" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="242.6821" x="0" y="1" z="0" />
                    <rotate time="62.0004" x="0" y="1" z="0" />
                    <translate x="17.6648" y="-0.1305" z="0" />
                    <scale x="0.073" y="0.0636" z="0.073" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="305.0483" x="0" y="1" z="0" />
                    <rotate time="114.888" x="0" y="1" z="0" />
                    <translate x="20.3275" y="0.3622" z="0" />
                    <scale x="0.0845" y="0.0733" z="0.0845" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="126.7778" x="0" y="1" z="0" />
                    <rotate time="91.4906" x="0" y="1" z="0" />
                    <translate x="19.2802" y="-0.1356" z="0" />
                    <scale x="0.0426" y="0.0413" z="0.0426" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="201.2117" x="0" y="1" z="0" />
                    <rotate time="102.3331" x="0" y="1" z="0" />
                    <translate x="19.7854" y="-0.1983" z="0" />
                    <scale x="0.0306" y="0.0225" z="0.0306" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="280.1525" x="0" y="1" z="0" />
                    <rotate time="97.4065" x="0" y="1" z="0" />
                    <translate x="19.5605" y="-0.0192" z="0" />
                    <scale x="0.0549" y="0.0524" z="0.0549" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="79.1536" x="0" y="1" z="0" />
                    <rotate time="79.3653" x="0" y="1" z="0" />
                    <translate x="18.6655" y="-0.3033" z="0" />
                    <scale x="0.0322" y="0.0303" z="0.0322" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="75.3207" x="0" y="1" z="0" />
                    <rotate time="75.4035" x="0" y="1" z="0" />
                    <translate x="18.4512" y="-0.0343" z="0" />
                    <scale x="0.0311" y="0.0221" z="0.0311" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="249.2762" x="0" y="1" z="0" />
                    <rotate time="96.5414" x="0" y="1" z="0" />
                    <translate x="19.5202" y="0.0312" z="0" />
                    <scale x="0.0347" y="0.021" z="0.0347" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="78.9856" x="0" y="1" z="0" />
                    <rotate time="65.9182" x="0" y="1" z="0" />
                    <translate x="17.9055" y="-0.0292" z="0" />
                    <scale x="0.0498" y="0.042" z="0.0498" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="204.3452" x="0" y="1" z="0" />
                    <rotate time="69.987" x="0" y="1" z="0" />
                    <translate x="18.1456" y="0.1695" z="0" />
                    <scale x="0.0486" y="0.0424" z="0.0486" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="97.5149" x="0" y="1" z="0" />
                    <rotate time="92.2534" x="0" y="1" z="0" />
                    <translate x="19.317" y="-0.0644" z="0" />
                    <scale x="0.0365" y="0.0246" z="0.0365" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="355.8236" x="0" y="1" z="0" />
                    <rotate time="102.9426" x="0" y="1" z="0" />
                    <translate x="19.8127" y="0.3284" z="0" />
                    <scale x="0.0893" y="0.0771" z="0.0893" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="218.3783" x="0" y="1" z="0" />
                    <rotate time="79.5089" x="0" y="1" z="0" />
                    <translate x="18.6732" y="-0.1957" z="0" />
                    <scale x="0.0508" y="0.0485" z="0.0508" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="176.4017" x="0" y="1" z="0" />
                    <rotate time="109.5191" x="0" y="1" z="0" />
                    <translate x="20.1008" y="-0.3826" z="0" />
                    <scale x="0.0322" y="0.0297" z="0.0322" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="71.5443" x="0" y="1" z="0" />
                    <rotate time="74.5763" x="0" y="1" z="0" />
                    <translate x="18.4055" y="-0.1811" z="0" />
                    <scale x="0.0753" y="0.0705" z="0.0753" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="19.5076" x="0" y="1" z="0" />
                    <rotate time="82.8776" x="0" y="1" z="0" />
                    <translate x="18.8497" y="-0.0713" z="0" />
                    <scale x="0.0431" y="0.027" z="0.0431" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="245.5404" x="0" y="1" z="0" />
                    <rotate time="102.186" x="0" y="1" z="0" />
                    <translate x="19.7788" y="0.2127" z="0" />
                    <scale x="0.0697" y="0.0501" z="0.0697" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="183.4683" x="0" y="1" z="0" />
                    <rotate time="87.7036" x="0" y="1" z="0" />
                    <translate x="19.0944" y="0.018" z="0" />
                    <scale x="0.0354" y="0.0259" z="0.0354" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="65.2179" x="0" y="1" z="0" />
                    <rotate time="78.1821" x="0" y="1" z="0" />
                    <translate x="18.6023" y="0.3911" z="0" />
                    <scale x="0.0504" y="0.0476" z="0.0504" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="341.0902" x="0" y="1" z="0" />
                    <rotate time="70.1822" x="0" y="1" z="0" />
                    <translate x="18.1569" y="0.2972" z="0" />
                    <scale x="0.0454" y="0.0367" z="0.0454" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="219.3678" x="0" y="1" z="0" />
                    <rotate time="81.8909" x="0" y="1" z="0" />
                    <translate x="18.7985" y="-0.2281" z="0" />
                    <scale x="0.0364" y="0.0286" z="0.0364" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="189.5676" x="0" y="1" z="0" />
                    <rotate time="72.1234" x="0" y="1" z="0" />
                    <translate x="18.268" y="0.0109" z="0" />
                    <scale x="0.0605" y="0.0554" z="0.0605" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="175.8901" x="0" y="1" z="0" />
                    <rotate time="75.5178" x="0" y="1" z="0" />
                    <translate x="18.4575" y="0.0471" z="0" />
                    <scale x="0.0824" y="0.0772" z="0.0824" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="141.1207" x="0" y="1" z="0" />
                    <rotate time="78.6263" x="0" y="1" z="0" />
                    <translate x="18.6261" y="0.0922" z="0" />
                    <scale x="0.0898" y="0.0733" z="0.0898" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="352.7101" x="0" y="1" z="0" />
                    <rotate time="68.9628" x="0" y="1" z="0" />
                    <translate x="18.0861" y="0.183" z="0" />
                    <scale x="0.0631" y="0.0412" z="0.0631" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="21.988" x="0" y="1" z="0" />
                    <rotate time="108.0584" x="0" y="1" z="0" />
                    <translate x="20.0378" y="0.1333" z="0" />
                    <scale x="0.0694" y="0.0426" z="0.0694" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="64.4351" x="0" y="1" z="0" />
                    <rotate time="106.3964" x="0" y="1" z="0" />
                    <translate x="19.9655" y="-0.186" z="0" />
                    <scale x="0.0865" y="0.0706" z="0.0865" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="67.1659" x="0" y="1" z="0" />
                    <rotate time="80.3879" x="0" y="1" z="0" />
                    <translate x="18.7197" y="-0.3571" z="0" />
                    <scale x="0.0574" y="0.0387" z="0.0574" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="176.3072" x="0" y="1" z="0" />
                    <rotate time="69.0665" x="0" y="1" z="0" />
                    <translate x="18.0921" y="0.0369" z="0" />
                    <scale x="0.0685" y="0.0419" z="0.0685" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="195.3885" x="0" y="1" z="0" />
                    <rotate time="72.7463" x="0" y="1" z="0" />
                    <translate x="18.3032" y="-0.0275" z="0" />
                    <scale x="0.0518" y="0.0466" z="0.0518" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="257.3341" x="0" y="1" z="0" />
                    <rotate time="69.1274" x="0" y="1" z="0" />
                    <translate x="18.0957" y="-0.3678" z="0" />
                    <scale x="0.0495" y="0.0298" z="0.0495" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="253.6712" x="0" y="1" z="0" />
                    <rotate time="65.8681" x="0" y="1" z="0" />
                    <translate x="17.9025" y="0.2508" z="0" />
                    <scale x="0.0652" y="0.0458" z="0.0652" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="68.8777" x="0" y="1" z="0" />
                    <rotate time="104.3447" x="0" y="1" z="0" />
                    <translate x="19.8751" y="0.2532" z="0" />
                    <scale x="0.0398" y="0.0306" z="0.0398" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="61.4409" x="0" y="1" z="0" />
                    <rotate time="84.8051" x="0" y="1" z="0" />
                    <translate x="18.9485" y="-0.2203" z="0" />
                    <scale x="0.08" y="0.079" z="0.08" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="357.0709" x="0" y="1" z="0" />
                    <rotate time="72.2915" x="0" y="1" z="0" />
                    <translate x="18.2775" y="-0.0624" z="0" />
                    <scale x="0.0395" y="0.0304" z="0.0395" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="348.635" x="0" y="1" z="0" />
                    <rotate time="110.6128" x="0" y="1" z="0" />
                    <translate x="20.1476" y="0.1035" z="0" />
                    <scale x="0.0723" y="0.0561" z="0.0723" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="33.0349" x="0" y="1" z="0" />
                    <rotate time="116.5058" x="0" y="1" z="0" />
                    <translate x="20.3945" y="0.3175" z="0" />
                    <scale x="0.0664" y="0.0595" z="0.0664" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="257.3303" x="0" y="1" z="0" />
                    <rotate time="67.0067" x="0" y="1" z="0" />
                    <translate x="17.9707" y="0.0977" z="0" />
                    <scale x="0.0347" y="0.023" z="0.0347" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="68.1477" x="0" y="1" z="0" />
                    <rotate time="70.0605" x="0" y="1" z="0" />
                    <translate x="18.1499" y="0.3584" z="0" />
                    <scale x="0.0685" y="0.068" z="0.0685" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="233.3494" x="0" y="1" z="0" />
                    <rotate time="62.4619" x="0" y="1" z="0" />
                    <translate x="17.6937" y="0.3309" z="0" />
                    <scale x="0.0883" y="0.0808" z="0.0883" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="3.4278" x="0" y="1" z="0" />
                    <rotate time="76.4409" x="0" y="1" z="0" />
                    <translate x="18.508" y="0.0168" z="0" />
                    <scale x="0.0519" y="0.0496" z="0.0519" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="49.6611" x="0" y="1" z="0" />
                    <rotate time="109.6149" x="0" y="1" z="0" />
                    <translate x="20.1049" y="0.2347" z="0" />
                    <scale x="0.0593" y="0.0488" z="0.0593" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="219.0748" x="0" y="1" z="0" />
                    <rotate time="117.917" x="0" y="1" z="0" />
                    <translate x="20.4524" y="0.0744" z="0" />
                    <scale x="0.0574" y="0.0558" z="0.0574" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="91.7484" x="0" y="1" z="0" />
                    <rotate time="98.9762" x="0" y="1" z="0" />
                    <translate x="19.633" y="0.1456" z="0" />
                    <scale x="0.0496" y="0.0389" z="0.0496" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="189.143" x="0" y="1" z="0" />
                    <rotate time="79.7757" x="0" y="1" z="0" />
                    <translate x="18.6873" y="0.0242" z="0" />
                    <scale x="0.0796" y="0.0509" z="0.0796" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="212.4751" x="0" y="1" z="0" />
                    <rotate time="75.8225" x="0" y="1" z="0" />
                    <translate x="18.4742" y="-0.3438" z="0" />
                    <scale x="0.0322" y="0.0312" z="0.0322" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="232.3689" x="0" y="1" z="0" />
                    <rotate time="92.5664" x="0" y="1" z="0" />
                    <translate x="19.3321" y="0.06" z="0" />
                    <scale x="0.0532" y="0.0416" z="0.0532" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="323.3429" x="0" y="1" z="0" />
                    <rotate time="87.47" x="0" y="1" z="0" />
                    <translate x="19.0828" y="-0.2925" z="0" />
                    <scale x="0.0313" y="0.0201" z="0.0313" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="91.7814" x="0" y="1" z="0" />
                    <rotate time="65.7183" x="0" y="1" z="0" />
                    <translate x="17.8935" y="0.3775" z="0" />
                    <scale x="0.0621" y="0.0559" z="0.0621" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="43.0829" x="0" y="1" z="0" />
                    <rotate time="64.6118" x="0" y="1" z="0" />
                    <translate x="17.8263" y="0.3711" z="0" />
                    <scale x="0.0661" y="0.0636" z="0.0661" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="169.4811" x="0" y="1" z="0" />
                    <rotate time="101.8868" x="0" y="1" z="0" />
                    <translate x="19.7653" y="-0.1422" z="0" />
                    <scale x="0.0484" y="0.0464" z="0.0484" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="185.0715" x="0" y="1" z="0" />
                    <rotate time="100.2324" x="0" y="1" z="0" />
                    <translate x="19.6904" y="0.2787" z="0" />
                    <scale x="0.054" y="0.0414" z="0.054" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="157.8683" x="0" y="1" z="0" />
                    <rotate time="88.0784" x="0" y="1" z="0" />
                    <translate x="19.113" y="0.215" z="0" />
                    <scale x="0.0657" y="0.0549" z="0.0657" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="5.8858" x="0" y="1" z="0" />
                    <rotate time="94.1411" x="0" y="1" z="0" />
                    <translate x="19.4073" y="0.3564" z="0" />
                    <scale x="0.059" y="0.0445" z="0.059" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="50.5037" x="0" y="1" z="0" />
                    <rotate time="62.6483" x="0" y="1" z="0" />
                    <translate x="17.7053" y="-0.2072" z="0" />
                    <scale x="0.0579" y="0.0468" z="0.0579" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="264.6949" x="0" y="1" z="0" />
                    <rotate time="75.3286" x="0" y="1" z="0" />
                    <translate x="18.4471" y="-0.379" z="0" />
                    <scale x="0.0559" y="0.047" z="0.0559" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="43.98" x="0" y="1" z="0" />
                    <rotate time="89.9172" x="0" y="1" z="0" />
                    <translate x="19.2037" y="-0.1052" z="0" />
                    <scale x="0.0872" y="0.0599" z="0.0872" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="145.9441" x="0" y="1" z="0" />
                    <rotate time="64.8703" x="0" y="1" z="0" />
                    <translate x="17.8421" y="-0.3112" z="0" />
                    <scale x="0.0402" y="0.0258" z="0.0402" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="2.0777" x="0" y="1" z="0" />
                    <rotate time="119.2377" x="0" y="1" z="0" />
                    <translate x="20.5061" y="-0.2427" z="0" />
                    <scale x="0.0541" y="0.0381" z="0.0541" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="328.381" x="0" y="1" z="0" />
                    <rotate time="107.0816" x="0" y="1" z="0" />
                    <translate x="19.9954" y="-0.3324" z="0" />
                    <scale x="0.0615" y="0.041" z="0.0615" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="303.1763" x="0" y="1" z="0" />
                    <rotate time="114.1546" x="0" y="1" z="0" />
                    <translate x="20.297" y="0.2425" z="0" />
                    <scale x="0.0431" y="0.0356" z="0.0431" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="12.8065" x="0" y="1" z="0" />
                    <rotate time="113.376" x="0" y="1" z="0" />
                    <translate x="20.2644" y="0.3679" z="0" />
                    <scale x="0.063" y="0.0624" z="0.063" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="185.576" x="0" y="1" z="0" />
                    <rotate time="100.4425" x="0" y="1" z="0" />
                    <translate x="19.7" y="0.3472" z="0" />
                    <scale x="0.0805" y="0.0791" z="0.0805" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="234.1558" x="0" y="1" z="0" />
                    <rotate time="113.5514" x="0" y="1" z="0" />
                    <translate x="20.2718" y="0.3768" z="0" />
                    <scale x="0.088" y="0.0545" z="0.088" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="100.4841" x="0" y="1" z="0" />
                    <rotate time="65.6771" x="0" y="1" z="0" />
                    <translate x="17.891" y="-0.3942" z="0" />
                    <scale x="0.0691" y="0.0585" z="0.0691" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="25.6721" x="0" y="1" z="0" />
                    <rotate time="63.1527" x="0" y="1" z="0" />
                    <translate x="17.7366" y="0.1606" z="0" />
                    <scale x="0.0855" y="0.07" z="0.0855" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="194.4779" x="0" y="1" z="0" />
                    <rotate time="91.5529" x="0" y="1" z="0" />
                    <translate x="19.2832" y="-0.0038" z="0" />
                    <scale x="0.061" y="0.0379" z="0.061" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="167.0484" x="0" y="1" z="0" />
                    <rotate time="80.1226" x="0" y="1" z="0" />
                    <translate x="18.7057" y="-0.2062" z="0" />
                    <scale x="0.0622" y="0.0377" z="0.0622" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="242.9526" x="0" y="1" z="0" />
                    <rotate time="82.0643" x="0" y="1" z="0" />
                    <translate x="18.8075" y="-0.2572" z="0" />
                    <scale x="0.0354" y="0.0246" z="0.0354" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="121.3531" x="0" y="1" z="0" />
                    <rotate time="92.2543" x="0" y="1" z="0" />
                    <translate x="19.3171" y="-0.1769" z="0" />
                    <scale x="0.0603" y="0.0518" z="0.0603" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="123.959" x="0" y="1" z="0" />
                    <rotate time="69.8853" x="0" y="1" z="0" />
                    <translate x="18.1397" y="0.1983" z="0" />
                    <scale x="0.0355" y="0.0232" z="0.0355" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="280.4256" x="0" y="1" z="0" />
                    <rotate time="116.0102" x="0" y="1" z="0" />
                    <translate x="20.374" y="0.2582" z="0" />
                    <scale x="0.0818" y="0.0646" z="0.0818" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="116.0618" x="0" y="1" z="0" />
                    <rotate time="100.4162" x="0" y="1" z="0" />
                    <translate x="19.6988" y="-0.004" z="0" />
                    <scale x="0.0712" y="0.046" z="0.0712" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="347.6873" x="0" y="1" z="0" />
                    <rotate time="60.9424" x="0" y="1" z="0" />
                    <translate x="17.5981" y="-0.0016" z="0" />
                    <scale x="0.0528" y="0.0405" z="0.0528" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="128.1466" x="0" y="1" z="0" />
                    <rotate time="92.709" x="0" y="1" z="0" />
                    <translate x="19.3389" y="0.1941" z="0" />
                    <scale x="0.0607" y="0.0508" z="0.0607" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="135.8065" x="0" y="1" z="0" />
                    <rotate time="97.7679" x="0" y="1" z="0" />
                    <translate x="19.5773" y="-0.2042" z="0" />
                    <scale x="0.0443" y="0.0319" z="0.0443" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="203.9157" x="0" y="1" z="0" />
                    <rotate time="99.3101" x="0" y="1" z="0" />
                    <translate x="19.6483" y="-0.1545" z="0" />
                    <scale x="0.0708" y="0.0575" z="0.0708" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="265.0481" x="0" y="1" z="0" />
                    <rotate time="118.097" x="0" y="1" z="0" />
                    <translate x="20.4597" y="0.1716" z="0" />
                    <scale x="0.0506" y="0.0423" z="0.0506" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="339.0726" x="0" y="1" z="0" />
                    <rotate time="73.9519" x="0" y="1" z="0" />
                    <translate x="18.3708" y="0.0858" z="0" />
                    <scale x="0.0583" y="0.0467" z="0.0583" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="45.7827" x="0" y="1" z="0" />
                    <rotate time="98.4929" x="0" y="1" z="0" />
                    <translate x="19.6107" y="0.0904" z="0" />
                    <scale x="0.0368" y="0.0267" z="0.0368" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="159.9516" x="0" y="1" z="0" />
                    <rotate time="83.3282" x="0" y="1" z="0" />
                    <translate x="18.8729" y="-0.1636" z="0" />
                    <scale x="0.0451" y="0.0298" z="0.0451" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="211.4142" x="0" y="1" z="0" />
                    <rotate time="96.7456" x="0" y="1" z="0" />
                    <translate x="19.5298" y="-0.323" z="0" />
                    <scale x="0.0303" y="0.0283" z="0.0303" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="138.6741" x="0" y="1" z="0" />
                    <rotate time="85.4299" x="0" y="1" z="0" />
                    <translate x="18.9803" y="-0.181" z="0" />
                    <scale x="0.0341" y="0.0309" z="0.0341" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="90.3291" x="0" y="1" z="0" />
                    <rotate time="102.5491" x="0" y="1" z="0" />
                    <translate x="19.7951" y="0.1917" z="0" />
                    <scale x="0.0799" y="0.061" z="0.0799" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="60.5348" x="0" y="1" z="0" />
                    <rotate time="76.9665" x="0" y="1" z="0" />
                    <translate x="18.5366" y="0.0899" z="0" />
                    <scale x="0.0488" y="0.0299" z="0.0488" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="256.5255" x="0" y="1" z="0" />
                    <rotate time="72.3253" x="0" y="1" z="0" />
                    <translate x="18.2794" y="0.208" z="0" />
                    <scale x="0.0719" y="0.0548" z="0.0719" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="59.7158" x="0" y="1" z="0" />
                    <rotate time="111.3433" x="0" y="1" z="0" />
                    <translate x="20.1786" y="-0.3188" z="0" />
                    <scale x="0.0699" y="0.0527" z="0.0699" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="142.0583" x="0" y="1" z="0" />
                    <rotate time="94.8056" x="0" y="1" z="0" />
                    <translate x="19.4387" y="0.0931" z="0" />
                    <scale x="0.0687" y="0.0495" z="0.0687" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="249.6985" x="0" y="1" z="0" />
                    <rotate time="91.2825" x="0" y="1" z="0" />
                    <translate x="19.2702" y="-0.1219" z="0" />
                    <scale x="0.0882" y="0.0855" z="0.0882" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="13.4813" x="0" y="1" z="0" />
                    <rotate time="73.947" x="0" y="1" z="0" />
                    <translate x="18.3705" y="0.097" z="0" />
                    <scale x="0.0605" y="0.041" z="0.0605" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="208.9677" x="0" y="1" z="0" />
                    <rotate time="69.9354" x="0" y="1" z="0" />
                    <translate x="18.1426" y="-0.0441" z="0" />
                    <scale x="0.0558" y="0.0419" z="0.0558" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="110.5659" x="0" y="1" z="0" />
                    <rotate time="88.5475" x="0" y="1" z="0" />
                    <translate x="19.1363" y="-0.3711" z="0" />
                    <scale x="0.0336" y="0.0281" z="0.0336" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="149.0488" x="0" y="1" z="0" />
                    <rotate time="79.2908" x="0" y="1" z="0" />
                    <translate x="18.6616" y="0.3872" z="0" />
                    <scale x="0.0479" y="0.0408" z="0.0479" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="340.7092" x="0" y="1" z="0" />
                    <rotate time="90.8019" x="0" y="1" z="0" />
                    <translate x="19.2468" y="-0.1715" z="0" />
                    <scale x="0.0798" y="0.0691" z="0.0798" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="299.4045" x="0" y="1" z="0" />
                    <rotate time="117.0805" x="0" y="1" z="0" />
                    <translate x="20.4181" y="-0.1194" z="0" />
                    <scale x="0.0604" y="0.0456" z="0.0604" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="154.5345" x="0" y="1" z="0" />
                    <rotate time="72.725" x="0" y="1" z="0" />
                    <translate x="18.302" y="0.0983" z="0" />
                    <scale x="0.0553" y="0.0533" z="0.0553" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="201.3169" x="0" y="1" z="0" />
                    <rotate time="110.4838" x="0" y="1" z="0" />
                    <translate x="20.1421" y="-0.0977" z="0" />
                    <scale x="0.078" y="0.0738" z="0.078" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="85.005" x="0" y="1" z="0" />
                    <rotate time="111.1775" x="0" y="1" z="0" />
                    <translate x="20.1716" y="-0.2601" z="0" />
                    <scale x="0.0317" y="0.0269" z="0.0317" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="156.7611" x="0" y="1" z="0" />
                    <rotate time="87.1318" x="0" y="1" z="0" />
                    <translate x="19.0659" y="-0.2484" z="0" />
                    <scale x="0.0788" y="0.0483" z="0.0788" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="78.245" x="0" y="1" z="0" />
                    <rotate time="65.3291" x="0" y="1" z="0" />
                    <translate x="17.8699" y="-0.3015" z="0" />
                    <scale x="0.0361" y="0.0303" z="0.0361" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="225.4508" x="0" y="1" z="0" />
                    <rotate time="96.8916" x="0" y="1" z="0" />
                    <translate x="19.5366" y="-0.0669" z="0" />
                    <scale x="0.0896" y="0.0653" z="0.0896" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="23.8753" x="0" y="1" z="0" />
                    <rotate time="113.2533" x="0" y="1" z="0" />
                    <translate x="20.2593" y="-0.1266" z="0" />
                    <scale x="0.0358" y="0.0236" z="0.0358" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="37.9725" x="0" y="1" z="0" />
                    <rotate time="96.3693" x="0" y="1" z="0" />
                    <translate x="19.5122" y="0.2547" z="0" />
                    <scale x="0.036" y="0.0342" z="0.036" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="214.0004" x="0" y="1" z="0" />
                    <rotate time="91.9717" x="0" y="1" z="0" />
                    <translate x="19.3035" y="-0.3003" z="0" />
                    <scale x="0.0591" y="0.0437" z="0.0591" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="307.7344" x="0" y="1" z="0" />
                    <rotate time="68.8218" x="0" y="1" z="0" />
                    <translate x="18.0778" y="-0.3204" z="0" />
                    <scale x="0.058" y="0.0579" z="0.058" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="341.0053" x="0" y="1" z="0" />
                    <rotate time="106.7832" x="0" y="1" z="0" />
                    <translate x="19.9824" y="-0.3271" z="0" />
                    <scale x="0.0554" y="0.0484" z="0.0554" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="159.0453" x="0" y="1" z="0" />
                    <rotate time="84.2179" x="0" y="1" z="0" />
                    <translate x="18.9186" y="-0.3509" z="0" />
                    <scale x="0.0895" y="0.0707" z="0.0895" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="146.7549" x="0" y="1" z="0" />
                    <rotate time="103.7473" x="0" y="1" z="0" />
                    <translate x="19.8486" y="-0.0575" z="0" />
                    <scale x="0.0899" y="0.0564" z="0.0899" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="152.86" x="0" y="1" z="0" />
                    <rotate time="101.6167" x="0" y="1" z="0" />
                    <translate x="19.7531" y="-0.1199" z="0" />
                    <scale x="0.0614" y="0.041" z="0.0614" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="284.8342" x="0" y="1" z="0" />
                    <rotate time="110.6375" x="0" y="1" z="0" />
                    <translate x="20.1486" y="-0.1935" z="0" />
                    <scale x="0.0662" y="0.0609" z="0.0662" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="131.3621" x="0" y="1" z="0" />
                    <rotate time="106.1692" x="0" y="1" z="0" />
                    <translate x="19.9555" y="0.2019" z="0" />
                    <scale x="0.0717" y="0.0548" z="0.0717" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="222.4127" x="0" y="1" z="0" />
                    <rotate time="96.7591" x="0" y="1" z="0" />
                    <translate x="19.5304" y="-0.1447" z="0" />
                    <scale x="0.0647" y="0.061" z="0.0647" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="266.99" x="0" y="1" z="0" />
                    <rotate time="111.2872" x="0" y="1" z="0" />
                    <translate x="20.1763" y="0.0839" z="0" />
                    <scale x="0.0486" y="0.0327" z="0.0486" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="219.4552" x="0" y="1" z="0" />
                    <rotate time="83.9865" x="0" y="1" z="0" />
                    <translate x="18.9067" y="0.0219" z="0" />
                    <scale x="0.032" y="0.0229" z="0.032" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="74.8554" x="0" y="1" z="0" />
                    <rotate time="103.2042" x="0" y="1" z="0" />
                    <translate x="19.8244" y="0.3459" z="0" />
                    <scale x="0.0821" y="0.0732" z="0.0821" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="186.1955" x="0" y="1" z="0" />
                    <rotate time="85.3089" x="0" y="1" z="0" />
                    <translate x="18.9741" y="0.3621" z="0" />
                    <scale x="0.0515" y="0.0373" z="0.0515" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="330.3333" x="0" y="1" z="0" />
                    <rotate time="111.6369" x="0" y="1" z="0" />
                    <translate x="20.1911" y="0.0807" z="0" />
                    <scale x="0.0448" y="0.0329" z="0.0448" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="229.6231" x="0" y="1" z="0" />
                    <rotate time="78.1985" x="0" y="1" z="0" />
                    <translate x="18.6032" y="0.1288" z="0" />
                    <scale x="0.0853" y="0.065" z="0.0853" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="135.4812" x="0" y="1" z="0" />
                    <rotate time="84.2913" x="0" y="1" z="0" />
                    <translate x="18.9223" y="-0.3148" z="0" />
                    <scale x="0.0577" y="0.0432" z="0.0577" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="244.7354" x="0" y="1" z="0" />
                    <rotate time="108.5521" x="0" y="1" z="0" />
                    <translate x="20.0592" y="0.0675" z="0" />
                    <scale x="0.0558" y="0.0462" z="0.0558" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="139.0842" x="0" y="1" z="0" />
                    <rotate time="80.4801" x="0" y="1" z="0" />
                    <translate x="18.7246" y="-0.1194" z="0" />
                    <scale x="0.0756" y="0.053" z="0.0756" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="167.7518" x="0" y="1" z="0" />
                    <rotate time="87.5391" x="0" y="1" z="0" />
                    <translate x="19.0862" y="0.0826" z="0" />
                    <scale x="0.0516" y="0.0488" z="0.0516" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="285.5609" x="0" y="1" z="0" />
                    <rotate time="76.8265" x="0" y="1" z="0" />
                    <translate x="18.529" y="-0.3071" z="0" />
                    <scale x="0.0885" y="0.0648" z="0.0885" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="311.3151" x="0" y="1" z="0" />
                    <rotate time="75.0106" x="0" y="1" z="0" />
                    <translate x="18.4295" y="0.1677" z="0" />
                    <scale x="0.048" y="0.0288" z="0.048" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="63.5562" x="0" y="1" z="0" />
                    <rotate time="72.5994" x="0" y="1" z="0" />
                    <translate x="18.2949" y="0.167" z="0" />
                    <scale x="0.0347" y="0.0338" z="0.0347" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="37.1257" x="0" y="1" z="0" />
                    <rotate time="117.3536" x="0" y="1" z="0" />
                    <translate x="20.4293" y="0.09" z="0" />
                    <scale x="0.0624" y="0.0503" z="0.0624" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="38.9137" x="0" y="1" z="0" />
                    <rotate time="95.7661" x="0" y="1" z="0" />
                    <translate x="19.484" y="-0.0653" z="0" />
                    <scale x="0.0473" y="0.0306" z="0.0473" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="285.9261" x="0" y="1" z="0" />
                    <rotate time="119.7751" x="0" y="1" z="0" />
                    <translate x="20.5279" y="-0.3425" z="0" />
                    <scale x="0.0845" y="0.0706" z="0.0845" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="49.2939" x="0" y="1" z="0" />
                    <rotate time="102.9928" x="0" y="1" z="0" />
                    <translate x="19.8149" y="0.3761" z="0" />
                    <scale x="0.0533" y="0.0439" z="0.0533" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="103.347" x="0" y="1" z="0" />
                    <rotate time="62.1189" x="0" y="1" z="0" />
                    <translate x="17.6722" y="0.3378" z="0" />
                    <scale x="0.0762" y="0.0627" z="0.0762" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="335.0849" x="0" y="1" z="0" />
                    <rotate time="109.2449" x="0" y="1" z="0" />
                    <translate x="20.089" y="-0.0683" z="0" />
                    <scale x="0.0565" y="0.0373" z="0.0565" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="59.3961" x="0" y="1" z="0" />
                    <rotate time="97.1142" x="0" y="1" z="0" />
                    <translate x="19.5469" y="-0.0822" z="0" />
                    <scale x="0.0891" y="0.0552" z="0.0891" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="295.6786" x="0" y="1" z="0" />
                    <rotate time="85.9882" x="0" y="1" z="0" />
                    <translate x="19.0085" y="-0.0471" z="0" />
                    <scale x="0.0644" y="0.0551" z="0.0644" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="281.1318" x="0" y="1" z="0" />
                    <rotate time="106.0769" x="0" y="1" z="0" />
                    <translate x="19.9515" y="0.237" z="0" />
                    <scale x="0.0472" y="0.0365" z="0.0472" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="188.5909" x="0" y="1" z="0" />
                    <rotate time="75.4649" x="0" y="1" z="0" />
                    <translate x="18.4546" y="-0.2794" z="0" />
                    <scale x="0.0744" y="0.0542" z="0.0744" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="11.1739" x="0" y="1" z="0" />
                    <rotate time="104.7325" x="0" y="1" z="0" />
                    <translate x="19.8923" y="-0.3176" z="0" />
                    <scale x="0.0714" y="0.0561" z="0.0714" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="26.8891" x="0" y="1" z="0" />
                    <rotate time="64.9278" x="0" y="1" z="0" />
                    <translate x="17.8456" y="0.3955" z="0" />
                    <scale x="0.0535" y="0.0399" z="0.0535" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="78.7866" x="0" y="1" z="0" />
                    <rotate time="98.9764" x="0" y="1" z="0" />
                    <translate x="19.633" y="-0.1279" z="0" />
                    <scale x="0.0466" y="0.0297" z="0.0466" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="195.6662" x="0" y="1" z="0" />
                    <rotate time="91.0515" x="0" y="1" z="0" />
                    <translate x="19.2589" y="0.1518" z="0" />
                    <scale x="0.0367" y="0.0288" z="0.0367" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="49.5658" x="0" y="1" z="0" />
                    <rotate time="79.8773" x="0" y="1" z="0" />
                    <translate x="18.6927" y="-0.2803" z="0" />
                    <scale x="0.077" y="0.0632" z="0.077" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="211.674" x="0" y="1" z="0" />
                    <rotate time="99.781" x="0" y="1" z="0" />
                    <translate x="19.6698" y="-0.0233" z="0" />
                    <scale x="0.0534" y="0.0361" z="0.0534" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="170.533" x="0" y="1" z="0" />
                    <rotate time="104.5511" x="0" y="1" z="0" />
                    <translate x="19.8843" y="0.3276" z="0" />
                    <scale x="0.0863" y="0.0723" z="0.0863" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="353.309" x="0" y="1" z="0" />
                    <rotate time="96.1184" x="0" y="1" z="0" />
                    <translate x="19.5005" y="0.0275" z="0" />
                    <scale x="0.0472" y="0.047" z="0.0472" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="258.7658" x="0" y="1" z="0" />
                    <rotate time="79.7304" x="0" y="1" z="0" />
                    <translate x="18.6849" y="-0.021" z="0" />
                    <scale x="0.0861" y="0.0834" z="0.0861" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="163.5419" x="0" y="1" z="0" />
                    <rotate time="114.518" x="0" y="1" z="0" />
                    <translate x="20.3121" y="0.3115" z="0" />
                    <scale x="0.0391" y="0.0383" z="0.0391" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="44.4766" x="0" y="1" z="0" />
                    <rotate time="101.6685" x="0" y="1" z="0" />
                    <translate x="19.7555" y="0.3741" z="0" />
                    <scale x="0.0425" y="0.0394" z="0.0425" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="107.5111" x="0" y="1" z="0" />
                    <rotate time="64.6499" x="0" y="1" z="0" />
                    <translate x="17.8287" y="0.3771" z="0" />
                    <scale x="0.049" y="0.0431" z="0.049" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="104.7917" x="0" y="1" z="0" />
                    <rotate time="109.1495" x="0" y="1" z="0" />
                    <translate x="20.0849" y="-0.052" z="0" />
                    <scale x="0.0856" y="0.0813" z="0.0856" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="4.0792" x="0" y="1" z="0" />
                    <rotate time="98.005" x="0" y="1" z="0" />
                    <translate x="19.5882" y="0.3876" z="0" />
                    <scale x="0.0862" y="0.0587" z="0.0862" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="91.0874" x="0" y="1" z="0" />
                    <rotate time="96.294" x="0" y="1" z="0" />
                    <translate x="19.5087" y="0.383" z="0" />
                    <scale x="0.0491" y="0.0459" z="0.0491" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="221.5989" x="0" y="1" z="0" />
                    <rotate time="99.7742" x="0" y="1" z="0" />
                    <translate x="19.6695" y="-0.3658" z="0" />
                    <scale x="0.0624" y="0.0585" z="0.0624" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="246.666" x="0" y="1" z="0" />
                    <rotate time="93.253" x="0" y="1" z="0" />
                    <translate x="19.365" y="0.152" z="0" />
                    <scale x="0.0595" y="0.0372" z="0.0595" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="72.6668" x="0" y="1" z="0" />
                    <rotate time="97.8202" x="0" y="1" z="0" />
                    <translate x="19.5797" y="0.3502" z="0" />
                    <scale x="0.0824" y="0.0678" z="0.0824" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="193.428" x="0" y="1" z="0" />
                    <rotate time="90.2015" x="0" y="1" z="0" />
                    <translate x="19.2176" y="0.2105" z="0" />
                    <scale x="0.0779" y="0.0665" z="0.0779" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="156.0186" x="0" y="1" z="0" />
                    <rotate time="112.5773" x="0" y="1" z="0" />
                    <translate x="20.2308" y="0.3467" z="0" />
                    <scale x="0.0772" y="0.048" z="0.0772" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="312.3383" x="0" y="1" z="0" />
                    <rotate time="94.6149" x="0" y="1" z="0" />
                    <translate x="19.4297" y="-0.0215" z="0" />
                    <scale x="0.0583" y="0.0378" z="0.0583" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="344.6787" x="0" y="1" z="0" />
                    <rotate time="114.4041" x="0" y="1" z="0" />
                    <translate x="20.3074" y="-0.1886" z="0" />
                    <scale x="0.0817" y="0.057" z="0.0817" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="355.0347" x="0" y="1" z="0" />
                    <rotate time="73.0023" x="0" y="1" z="0" />
                    <translate x="18.3176" y="-0.0319" z="0" />
                    <scale x="0.0425" y="0.0371" z="0.0425" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="189.9076" x="0" y="1" z="0" />
                    <rotate time="67.298" x="0" y="1" z="0" />
                    <translate x="17.988" y="-0.1191" z="0" />
                    <scale x="0.0744" y="0.0564" z="0.0744" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="293.2338" x="0" y="1" z="0" />
                    <rotate time="107.22" x="0" y="1" z="0" />
                    <translate x="20.0014" y="0.1609" z="0" />
                    <scale x="0.0686" y="0.0494" z="0.0686" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="152.1422" x="0" y="1" z="0" />
                    <rotate time="77.6052" x="0" y="1" z="0" />
                    <translate x="18.5712" y="-0.0511" z="0" />
                    <scale x="0.0558" y="0.0432" z="0.0558" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="132.4846" x="0" y="1" z="0" />
                    <rotate time="65.5879" x="0" y="1" z="0" />
                    <translate x="17.8856" y="-0.2279" z="0" />
                    <scale x="0.0526" y="0.043" z="0.0526" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="344.7222" x="0" y="1" z="0" />
                    <rotate time="94.5168" x="0" y="1" z="0" />
                    <translate x="19.4251" y="-0.1906" z="0" />
                    <scale x="0.0761" y="0.0553" z="0.0761" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="290.6321" x="0" y="1" z="0" />
                    <rotate time="101.6982" x="0" y="1" z="0" />
                    <translate x="19.7568" y="0.2825" z="0" />
                    <scale x="0.0739" y="0.0541" z="0.0739" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="96.4752" x="0" y="1" z="0" />
                    <rotate time="65.5583" x="0" y="1" z="0" />
                    <translate x="17.8838" y="-0.3366" z="0" />
                    <scale x="0.0417" y="0.0279" z="0.0417" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="111.1585" x="0" y="1" z="0" />
                    <rotate time="102.169" x="0" y="1" z="0" />
                    <translate x="19.778" y="-0.075" z="0" />
                    <scale x="0.0435" y="0.0408" z="0.0435" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="346.0241" x="0" y="1" z="0" />
                    <rotate time="63.1163" x="0" y="1" z="0" />
                    <translate x="17.7344" y="0.3085" z="0" />
                    <scale x="0.0464" y="0.0333" z="0.0464" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="300.0938" x="0" y="1" z="0" />
                    <rotate time="65.714" x="0" y="1" z="0" />
                    <translate x="17.8932" y="0.2223" z="0" />
                    <scale x="0.0328" y="0.0241" z="0.0328" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="319.9607" x="0" y="1" z="0" />
                    <rotate time="107.6516" x="0" y="1" z="0" />
                    <translate x="20.0202" y="0.0089" z="0" />
                    <scale x="0.0756" y="0.0679" z="0.0756" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="246.9115" x="0" y="1" z="0" />
                    <rotate time="83.9785" x="0" y="1" z="0" />
                    <translate x="18.9063" y="-0.3047" z="0" />
                    <scale x="0.0372" y="0.0231" z="0.0372" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="117.2308" x="0" y="1" z="0" />
                    <rotate time="111.2159" x="0" y="1" z="0" />
                    <translate x="20.1732" y="0.0617" z="0" />
                    <scale x="0.0448" y="0.0326" z="0.0448" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="97.2702" x="0" y="1" z="0" />
                    <rotate time="73.0197" x="0" y="1" z="0" />
                    <translate x="18.3186" y="0.1436" z="0" />
                    <scale x="0.0668" y="0.0645" z="0.0668" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="173.1839" x="0" y="1" z="0" />
                    <rotate time="92.6484" x="0" y="1" z="0" />
                    <translate x="19.336" y="-0.0322" z="0" />
                    <scale x="0.0464" y="0.0375" z="0.0464" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="276.042" x="0" y="1" z="0" />
                    <rotate time="101.9303" x="0" y="1" z="0" />
                    <translate x="19.7673" y="-0.2969" z="0" />
                    <scale x="0.0745" y="0.0687" z="0.0745" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="346.7462" x="0" y="1" z="0" />
                    <rotate time="82.7456" x="0" y="1" z="0" />
                    <translate x="18.8429" y="0.0945" z="0" />
                    <scale x="0.0408" y="0.031" z="0.0408" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="201.2905" x="0" y="1" z="0" />
                    <rotate time="92.2198" x="0" y="1" z="0" />
                    <translate x="19.3154" y="-0.3444" z="0" />
                    <scale x="0.0305" y="0.029" z="0.0305" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="112.8551" x="0" y="1" z="0" />
                    <rotate time="118.5991" x="0" y="1" z="0" />
                    <translate x="20.4802" y="-0.2951" z="0" />
                    <scale x="0.0326" y="0.0198" z="0.0326" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="339.7666" x="0" y="1" z="0" />
                    <rotate time="63.5626" x="0" y="1" z="0" />
                    <translate x="17.762" y="-0.0451" z="0" />
                    <scale x="0.0311" y="0.0193" z="0.0311" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="177.3903" x="0" y="1" z="0" />
                    <rotate time="104.0563" x="0" y="1" z="0" />
                    <translate x="19.8623" y="0.3764" z="0" />
                    <scale x="0.0657" y="0.0404" z="0.0657" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="112.2418" x="0" y="1" z="0" />
                    <rotate time="85.964" x="0" y="1" z="0" />
                    <translate x="19.0073" y="0.3883" z="0" />
                    <scale x="0.042" y="0.0332" z="0.042" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="34.696" x="0" y="1" z="0" />
                    <rotate time="100.4429" x="0" y="1" z="0" />
                    <translate x="19.7" y="-0.0636" z="0" />
                    <scale x="0.0717" y="0.0634" z="0.0717" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="110.0265" x="0" y="1" z="0" />
                    <rotate time="110.4463" x="0" y="1" z="0" />
                    <translate x="20.1405" y="-0.2094" z="0" />
                    <scale x="0.0839" y="0.0531" z="0.0839" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="184.2159" x="0" y="1" z="0" />
                    <rotate time="61.1257" x="0" y="1" z="0" />
                    <translate x="17.6097" y="0.3581" z="0" />
                    <scale x="0.0317" y="0.0197" z="0.0317" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="1.2404" x="0" y="1" z="0" />
                    <rotate time="77.4729" x="0" y="1" z="0" />
                    <translate x="18.5641" y="-0.3944" z="0" />
                    <scale x="0.0678" y="0.0452" z="0.0678" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="31.1215" x="0" y="1" z="0" />
                    <rotate time="71.4165" x="0" y="1" z="0" />
                    <translate x="18.2277" y="-0.0553" z="0" />
                    <scale x="0.0566" y="0.0362" z="0.0566" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="212.9679" x="0" y="1" z="0" />
                    <rotate time="113.9518" x="0" y="1" z="0" />
                    <translate x="20.2885" y="0.3313" z="0" />
                    <scale x="0.0407" y="0.0257" z="0.0407" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="15.2103" x="0" y="1" z="0" />
                    <rotate time="119.783" x="0" y="1" z="0" />
                    <translate x="20.5282" y="0.1635" z="0" />
                    <scale x="0.0551" y="0.0503" z="0.0551" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="161.7317" x="0" y="1" z="0" />
                    <rotate time="105.5547" x="0" y="1" z="0" />
                    <translate x="19.9285" y="-0.3837" z="0" />
                    <scale x="0.0817" y="0.0601" z="0.0817" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="210.4462" x="0" y="1" z="0" />
                    <rotate time="88.6649" x="0" y="1" z="0" />
                    <translate x="19.1421" y="0.0952" z="0" />
                    <scale x="0.0733" y="0.05" z="0.0733" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="315.8523" x="0" y="1" z="0" />
                    <rotate time="110.106" x="0" y="1" z="0" />
                    <translate x="20.1259" y="-0.2478" z="0" />
                    <scale x="0.0341" y="0.0271" z="0.0341" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="246.3386" x="0" y="1" z="0" />
                    <rotate time="109.5686" x="0" y="1" z="0" />
                    <translate x="20.1029" y="-0.3194" z="0" />
                    <scale x="0.0894" y="0.0686" z="0.0894" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="48.724" x="0" y="1" z="0" />
                    <rotate time="81.0273" x="0" y="1" z="0" />
                    <translate x="18.7533" y="0.0672" z="0" />
                    <scale x="0.0825" y="0.0784" z="0.0825" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="354.6473" x="0" y="1" z="0" />
                    <rotate time="94.6547" x="0" y="1" z="0" />
                    <translate x="19.4316" y="0.3401" z="0" />
                    <scale x="0.0849" y="0.0735" z="0.0849" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="93.5225" x="0" y="1" z="0" />
                    <rotate time="87.0095" x="0" y="1" z="0" />
                    <translate x="19.0598" y="0.3233" z="0" />
                    <scale x="0.0504" y="0.0314" z="0.0504" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="293.6846" x="0" y="1" z="0" />
                    <rotate time="82.6083" x="0" y="1" z="0" />
                    <translate x="18.8358" y="-0.3229" z="0" />
                    <scale x="0.088" y="0.0703" z="0.088" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="355.4738" x="0" y="1" z="0" />
                    <rotate time="106.1961" x="0" y="1" z="0" />
                    <translate x="19.9567" y="0.2508" z="0" />
                    <scale x="0.0611" y="0.0509" z="0.0611" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="32.7966" x="0" y="1" z="0" />
                    <rotate time="71.3673" x="0" y="1" z="0" />
                    <translate x="18.2249" y="-0.187" z="0" />
                    <scale x="0.0629" y="0.0492" z="0.0629" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="245.2849" x="0" y="1" z="0" />
                    <rotate time="118.9035" x="0" y="1" z="0" />
                    <translate x="20.4926" y="-0.2712" z="0" />
                    <scale x="0.071" y="0.0502" z="0.071" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="146.4137" x="0" y="1" z="0" />
                    <rotate time="107.9621" x="0" y="1" z="0" />
                    <translate x="20.0336" y="0.2463" z="0" />
                    <scale x="0.075" y="0.0605" z="0.075" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="237.3021" x="0" y="1" z="0" />
                    <rotate time="69.9417" x="0" y="1" z="0" />
                    <translate x="18.143" y="0.0894" z="0" />
                    <scale x="0.0315" y="0.0313" z="0.0315" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="257.4156" x="0" y="1" z="0" />
                    <rotate time="61.6393" x="0" y="1" z="0" />
                    <translate x="17.6421" y="-0.2927" z="0" />
                    <scale x="0.0738" y="0.0656" z="0.0738" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="268.9441" x="0" y="1" z="0" />
                    <rotate time="69.0906" x="0" y="1" z="0" />
                    <translate x="18.0935" y="-0.2912" z="0" />
                    <scale x="0.0393" y="0.0261" z="0.0393" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="352.0874" x="0" y="1" z="0" />
                    <rotate time="72.8979" x="0" y="1" z="0" />
                    <translate x="18.3117" y="0.2274" z="0" />
                    <scale x="0.058" y="0.0507" z="0.058" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="15.9041" x="0" y="1" z="0" />
                    <rotate time="94.3441" x="0" y="1" z="0" />
                    <translate x="19.4169" y="-0.3518" z="0" />
                    <scale x="0.072" y="0.0719" z="0.072" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="211.6637" x="0" y="1" z="0" />
                    <rotate time="67.2348" x="0" y="1" z="0" />
                    <translate x="17.9843" y="0.0439" z="0" />
                    <scale x="0.0891" y="0.0539" z="0.0891" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="327.6085" x="0" y="1" z="0" />
                    <rotate time="67.3457" x="0" y="1" z="0" />
                    <translate x="17.9908" y="-0.3564" z="0" />
                    <scale x="0.0372" y="0.0239" z="0.0372" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="123.451" x="0" y="1" z="0" />
                    <rotate time="73.3056" x="0" y="1" z="0" />
                    <translate x="18.3346" y="-0.2576" z="0" />
                    <scale x="0.0675" y="0.0565" z="0.0675" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="340.4714" x="0" y="1" z="0" />
                    <rotate time="112.6899" x="0" y="1" z="0" />
                    <translate x="20.2356" y="0.3899" z="0" />
                    <scale x="0.0562" y="0.0443" z="0.0562" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
            <group>
                <transform>
                    <rotate angle="329.523" x="0" y="1" z="0" />
                    <rotate time="116.0582" x="0" y="1" z="0" />
                    <translate x="20.376" y="-0.0833" z="0" />
                    <scale x="0.0782" y="0.048" z="0.0782" />
                </transform>
                <models>
                    <model file="asteroid.3d" />
                </models>
            </group>
        </group>
        <!-- the teapot comet: eccentric, inclined, aligned to its path -->
        <group>
            <transform>
                <rotate angle="35" x="1" y="0" z="0" />
                <rotate angle="60" x="0" y="1" z="0" />
                <translate time="90" align="true">
                    <point x="4.8" y="0" z="0" />
                    <point x="2.4233" y="0" z="6.2479" />
                    <point x="-4.2362" y="0" z="11.2584" />
                    <point x="-13.8595" y="0" z="14.039" />
                    <point x="-24.5405" y="0" z="14.039" />
                    <point x="-34.1638" y="0" z="11.2584" />
                    <point x="-40.8233" y="0" z="6.2479" />
                    <point x="-43.2" y="0" z="0" />
                    <point x="-40.8233" y="0" z="-6.2479" />
                    <point x="-34.1638" y="0" z="-11.2584" />
                    <point x="-24.5405" y="0" z="-14.039" />
                    <point x="-13.8595" y="0" z="-14.039" />
                    <point x="-4.2362" y="0" z="-11.2584" />
                    <point x="2.4233" y="0" z="-6.2479" />
                </translate>
                <rotate angle="-90" x="1" y="0" z="0" />
                <scale x="0.35" y="0.35" z="0.35" />
            </transform>
            <models>
                <model file="teapot.3d">
                    <color>
                        <diffuse R="200" G="220" B="255" />
                        <ambient R="60" G="66" B="76" />
                        <specular R="255" G="255" B="255" />
                        <shininess value="64" />
                    </color>
                </model>
            </models>
        </group>
    </group>
</world>
