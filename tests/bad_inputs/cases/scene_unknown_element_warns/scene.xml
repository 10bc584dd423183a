<world>
  <group>
    <models>
      <model file="tri.3d"/>
    </models>
    <sparkles amount="9"/>
  </group>
</world>
