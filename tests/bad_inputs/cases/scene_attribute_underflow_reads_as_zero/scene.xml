<world>
  <group>
    <transform>
      <translate x="1e-50" y="-1e-999" z="0"/>
    </transform>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
