<world>
  <group>
    <models>
      <model file="m.ply"/>
    </models>
  </group>
</world>
