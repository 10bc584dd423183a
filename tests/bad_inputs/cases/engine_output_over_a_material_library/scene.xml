<world>
  <group>
    <models>
      <model file="m.obj"/>
    </models>
  </group>
</world>
