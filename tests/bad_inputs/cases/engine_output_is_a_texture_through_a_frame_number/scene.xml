<world>
  <group>
    <models>
      <model file="tri.3d"><texture file="f_0001.png"/></model>
    </models>
  </group>
</world>
