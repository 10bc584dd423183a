<!-- Written by report/make-figures.sh. Render at t = 1 with curves drawn. -->
<world>
    <window width="512" height="384" />
    <camera>
        <position x="1.5" y="5.5" z="6.5" />
        <lookAt x="0" y="-0.2" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="50" near="0.1" far="100" />
    </camera>
    <group>
        <group>
            <transform>
                <translate time="8" align="true">
                    <point x="4" y="0" z="0" />
                    <point x="1.5" y="1.5" z="3" />
                    <point x="-2" y="0" z="3" />
                    <point x="-4" y="-1" z="0" />
                    <point x="-1.5" y="0.5" z="-3" />
                    <point x="2" y="-1.5" z="-3" />
                </translate>
                <scale x="1" y="1" z="1" />
            </transform>
            <group>
                <transform><rotate angle="-90" x="0" y="0" z="1" /></transform>
                <models><model file="marker_cone.3d"><color><diffuse R="255" G="70" B="60" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0.4" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="80" G="230" B="80" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0" z="0.4" /><rotate angle="90" x="1" y="0" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="90" G="140" B="255" /></color></model></models>
            </group>
        </group>
        <group>
            <transform>
                <translate time="4" align="true">
                    <point x="4" y="0" z="0" />
                    <point x="1.5" y="1.5" z="3" />
                    <point x="-2" y="0" z="3" />
                    <point x="-4" y="-1" z="0" />
                    <point x="-1.5" y="0.5" z="-3" />
                    <point x="2" y="-1.5" z="-3" />
                </translate>
                <scale x="1" y="1" z="1" />
            </transform>
            <group>
                <transform><rotate angle="-90" x="0" y="0" z="1" /></transform>
                <models><model file="marker_cone.3d"><color><diffuse R="255" G="70" B="60" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0.4" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="80" G="230" B="80" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0" z="0.4" /><rotate angle="90" x="1" y="0" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="90" G="140" B="255" /></color></model></models>
            </group>
        </group>
        <group>
            <transform>
                <translate time="2.66667" align="true">
                    <point x="4" y="0" z="0" />
                    <point x="1.5" y="1.5" z="3" />
                    <point x="-2" y="0" z="3" />
                    <point x="-4" y="-1" z="0" />
                    <point x="-1.5" y="0.5" z="-3" />
                    <point x="2" y="-1.5" z="-3" />
                </translate>
                <scale x="1" y="1" z="1" />
            </transform>
            <group>
                <transform><rotate angle="-90" x="0" y="0" z="1" /></transform>
                <models><model file="marker_cone.3d"><color><diffuse R="255" G="70" B="60" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0.4" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="80" G="230" B="80" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0" z="0.4" /><rotate angle="90" x="1" y="0" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="90" G="140" B="255" /></color></model></models>
            </group>
        </group>
        <group>
            <transform>
                <translate time="2" align="true">
                    <point x="4" y="0" z="0" />
                    <point x="1.5" y="1.5" z="3" />
                    <point x="-2" y="0" z="3" />
                    <point x="-4" y="-1" z="0" />
                    <point x="-1.5" y="0.5" z="-3" />
                    <point x="2" y="-1.5" z="-3" />
                </translate>
                <scale x="1" y="1" z="1" />
            </transform>
            <group>
                <transform><rotate angle="-90" x="0" y="0" z="1" /></transform>
                <models><model file="marker_cone.3d"><color><diffuse R="255" G="70" B="60" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0.4" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="80" G="230" B="80" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0" z="0.4" /><rotate angle="90" x="1" y="0" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="90" G="140" B="255" /></color></model></models>
            </group>
        </group>
        <group>
            <transform>
                <translate time="1.6" align="true">
                    <point x="4" y="0" z="0" />
                    <point x="1.5" y="1.5" z="3" />
                    <point x="-2" y="0" z="3" />
                    <point x="-4" y="-1" z="0" />
                    <point x="-1.5" y="0.5" z="-3" />
                    <point x="2" y="-1.5" z="-3" />
                </translate>
                <scale x="1" y="1" z="1" />
            </transform>
            <group>
                <transform><rotate angle="-90" x="0" y="0" z="1" /></transform>
                <models><model file="marker_cone.3d"><color><diffuse R="255" G="70" B="60" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0.4" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="80" G="230" B="80" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0" z="0.4" /><rotate angle="90" x="1" y="0" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="90" G="140" B="255" /></color></model></models>
            </group>
        </group>
        <group>
            <transform>
                <translate time="1.33333" align="true">
                    <point x="4" y="0" z="0" />
                    <point x="1.5" y="1.5" z="3" />
                    <point x="-2" y="0" z="3" />
                    <point x="-4" y="-1" z="0" />
                    <point x="-1.5" y="0.5" z="-3" />
                    <point x="2" y="-1.5" z="-3" />
                </translate>
                <scale x="1" y="1" z="1" />
            </transform>
            <group>
                <transform><rotate angle="-90" x="0" y="0" z="1" /></transform>
                <models><model file="marker_cone.3d"><color><diffuse R="255" G="70" B="60" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0.4" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="80" G="230" B="80" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0" z="0.4" /><rotate angle="90" x="1" y="0" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="90" G="140" B="255" /></color></model></models>
            </group>
        </group>
        <group>
            <transform>
                <translate time="1.14286" align="true">
                    <point x="4" y="0" z="0" />
                    <point x="1.5" y="1.5" z="3" />
                    <point x="-2" y="0" z="3" />
                    <point x="-4" y="-1" z="0" />
                    <point x="-1.5" y="0.5" z="-3" />
                    <point x="2" y="-1.5" z="-3" />
                </translate>
                <scale x="1" y="1" z="1" />
            </transform>
            <group>
                <transform><rotate angle="-90" x="0" y="0" z="1" /></transform>
                <models><model file="marker_cone.3d"><color><diffuse R="255" G="70" B="60" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0.4" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="80" G="230" B="80" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0" z="0.4" /><rotate angle="90" x="1" y="0" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="90" G="140" B="255" /></color></model></models>
            </group>
        </group>
        <group>
            <transform>
                <translate time="1" align="true">
                    <point x="4" y="0" z="0" />
                    <point x="1.5" y="1.5" z="3" />
                    <point x="-2" y="0" z="3" />
                    <point x="-4" y="-1" z="0" />
                    <point x="-1.5" y="0.5" z="-3" />
                    <point x="2" y="-1.5" z="-3" />
                </translate>
                <scale x="1" y="1" z="1" />
            </transform>
            <group>
                <transform><rotate angle="-90" x="0" y="0" z="1" /></transform>
                <models><model file="marker_cone.3d"><color><diffuse R="255" G="70" B="60" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0.4" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="80" G="230" B="80" /></color></model></models>
            </group>
            <group>
                <transform><translate x="0" y="0" z="0.4" /><rotate angle="90" x="1" y="0" z="0" /></transform>
                <models><model file="marker_rod.3d"><color><diffuse R="90" G="140" B="255" /></color></model></models>
            </group>
        </group>
    </group>
</world>
