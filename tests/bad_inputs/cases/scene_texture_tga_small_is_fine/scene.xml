<world>
  <group>
    <models>
      <model file="tri.3d"><texture file="t.tga"/></model>
    </models>
  </group>
</world>
