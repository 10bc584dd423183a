<world>
  <group>
    <transform>
      <scale x="" y="1" z="1"/>
    </transform>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
