<world>
  <group>
    <models>
      <model file="tri.3d" shiny="very"/>
    </models>
  </group>
</world>
