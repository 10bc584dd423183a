<!-- Written by report/make-figures.sh. The old dialect: no camera; the engine frames it. -->
<scene>
    <group><models><model file="ball.3d" /></models></group>
    <group>
        <translate time="40">
            <point X="12" Y="0" Z="0" /><point X="0" Y="0" Z="12" /><point X="-12" Y="0" Z="0" /><point X="0" Y="0" Z="-12" />
        </translate>
        <rotate time="3" axisX="0.2" axisY="1" axisZ="0" />
        <scale X="0.6" Y="0.6" Z="0.6" />
        <models><model file="ball.3d" /></models>
        <group>
            <rotate time="5" axisY="1" />
            <translate X="3" />
            <scale X="0.3" Y="0.3" Z="0.3" />
            <models><model file="ball.3d" /></models>
        </group>
    </group>
    <group>
        <translate time="90" align="true">
            <point X="20" Y="2" Z="0" /><point X="0" Y="4" Z="6" /><point X="-8" Y="0" Z="0" /><point X="0" Y="-3" Z="-6" />
        </translate>
        <scale X="0.5" Y="0.5" Z="2" />
        <models><model file="ball.3d" /></models>
    </group>
</scene>
