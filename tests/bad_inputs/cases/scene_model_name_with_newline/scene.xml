<world>
  <group>
    <models>
      <model file="a&#10;b.3d"/>
    </models>
  </group>
</world>
