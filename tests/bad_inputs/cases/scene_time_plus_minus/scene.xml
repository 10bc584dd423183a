<world>
  <group>
    <transform>
      <rotate time="+-4" x="0" y="1" z="0"/>
    </transform>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
