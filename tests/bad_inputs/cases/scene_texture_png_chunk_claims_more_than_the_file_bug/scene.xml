<world>
  <group>
    <models>
      <model file="tri.3d"><texture file="t.png"/></model>
    </models>
  </group>
</world>
