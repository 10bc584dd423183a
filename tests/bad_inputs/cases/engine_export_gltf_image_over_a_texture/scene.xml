<world>
  <group>
    <models>
      <model file="tri.3d"><texture file="out_0.png"/></model>
    </models>
  </group>
</world>
