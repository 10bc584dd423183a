<world>
  <group>
    <transform>
      <translate x="0" y="0" z="0"/>
    </transform>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
