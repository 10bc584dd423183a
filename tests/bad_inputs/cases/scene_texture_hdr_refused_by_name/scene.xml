<world>
  <group>
    <models>
      <model file="tri.3d"><texture file="t.hdr"/></model>
    </models>
  </group>
</world>
