<world>
  <group>
    <models>
      <model file="[31mÿred.3d"/>
    </models>
  </group>
</world>
