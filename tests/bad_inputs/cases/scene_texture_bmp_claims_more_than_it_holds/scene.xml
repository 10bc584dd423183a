<world>
  <group>
    <models>
      <model file="tri.3d"><texture file="t.bmp"/></model>
    </models>
  </group>
</world>
