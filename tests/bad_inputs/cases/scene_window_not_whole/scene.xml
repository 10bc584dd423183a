<world>
  <window width="512.5" height="512"/>
  <group>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
