<world>
  <group>
    <transform>
      <scale x="1" y="big" z="1"/>
    </transform>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
