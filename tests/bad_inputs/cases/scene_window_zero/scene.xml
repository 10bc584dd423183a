<world>
  <window width="0" height="512"/>
  <group>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
