<world>
  <group>
    <transform>
      <translate x="+-1" y="0" z="0"/>
    </transform>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
