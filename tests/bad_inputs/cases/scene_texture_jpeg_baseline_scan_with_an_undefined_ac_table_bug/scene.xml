<world>
  <group>
    <models>
      <model file="tri.3d"><texture file="t.jpg"/></model>
    </models>
  </group>
</world>
