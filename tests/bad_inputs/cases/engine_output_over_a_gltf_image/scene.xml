<world>
  <group>
    <models>
      <model file="m.gltf"/>
    </models>
  </group>
</world>
