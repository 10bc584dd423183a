<scene>
    <group>
        <translate X="2" />
        <model file="sphere.3d" diffR="255" diffG="128" diffB="0" emiR="255" emiG="255" emiB="255" />
    </group>
</scene>
