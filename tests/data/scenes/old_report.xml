<!-- The old <scene> dialect (2020/21 and before), in the forms the project's founding report
     uses: <point X Y Z/> and <rotate time X Y Z/>; transforms directly in <group>; several
     top-level groups; a model directly under <scene>; material and texture as attributes. -->
<scene>
    <lights>
        <light type="POINT" posX="0" posY="5" posZ="0" diffR="1" diffG="0.5" diffB="0.25" />
        <light type="DIRECTIONAL" dirX="1" />
    </lights>
    <model file="legacy_tri.3d" />
    <group>
        <translate time="20">
            <point X="10" Y="0" Z="0" />
            <point X="0" Y="0" Z="10" />
            <point X="-10" Y="0" Z="0" />
            <point X="0" Y="0" Z="-10" />
            <point X="5" Z="5" />
        </translate>
        <rotate time="4" X="0" Y="1" Z="0" />
        <scale X="0.5" Y="0.5" Z="0.5" />
        <models>
            <model file="sphere.3d" texture="textures/checker.png" diffR="0.8" diffG="0.6" diffB="0.2" emiR="0.1" shine="32" />
        </models>
        <group>
            <translate X="8" />
            <rotate angle="-90" axisX="1" />
            <scale Y="2" />
            <models>
                <model file="cone.3d" />
            </models>
        </group>
    </group>
    <group>
        <rotate time="3" axisZ="1" />
        <models>
            <model file="box.3d" texture="textures/checker.png" />
        </models>
    </group>
</scene>
