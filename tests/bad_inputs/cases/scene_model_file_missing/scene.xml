<world>
  <group>
    <models>
      <model file="nowhere.3d"/>
    </models>
  </group>
</world>
