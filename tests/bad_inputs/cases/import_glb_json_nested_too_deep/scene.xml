<world>
  <group>
    <models>
      <model file="m.glb"/>
    </models>
  </group>
</world>
