<scene>
    <model file="box.3d" />
    <model file="cone.3d" />
    <model file="box.3d" />
</scene>
