<world>
  <group>
    <models>
      <model file="m.3d"/>
    </models>
  </group>
</world>
