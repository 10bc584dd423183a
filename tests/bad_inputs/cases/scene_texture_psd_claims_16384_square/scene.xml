<world>
  <group>
    <models>
      <model file="tri.3d"><texture file="t.psd"/></model>
    </models>
  </group>
</world>
