<world>
  <window width="99999999999" height="512"/>
  <group>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
