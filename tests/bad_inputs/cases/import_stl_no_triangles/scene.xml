<world>
  <group>
    <models>
      <model file="m.stl"/>
    </models>
  </group>
</world>
