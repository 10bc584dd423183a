<world>
  <group>
    <models>
      <model file="cão.3d"/>
    </models>
  </group>
</world>
