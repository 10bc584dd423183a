<world>
    <!-- The layout tests' scene: one unlit magenta sphere of radius 1 at the scene's centre, seen
         from 5 units away with a 60 degree field of view (it spans about 40 % of the height). -->
    <window width="512" height="512" />
    <camera>
        <position x="0" y="0" z="5" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="0.5" far="100" />
    </camera>
    <group>
        <models>
            <model file="sphere.3d"><color><diffuse R="255" G="0" B="255" /></color></model>
        </models>
    </group>
</world>
