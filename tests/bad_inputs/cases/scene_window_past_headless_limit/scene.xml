<world>
  <window width="8200" height="1"/>
  <group>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
