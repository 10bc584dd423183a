<world>
  <group>
    <transform>
      <translate x="1" y="2"/>
    </transform>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
