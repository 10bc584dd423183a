<world>
  <group>
    <models>
      <model file="m.3d" layout="bogus"/>
    </models>
  </group>
</world>
