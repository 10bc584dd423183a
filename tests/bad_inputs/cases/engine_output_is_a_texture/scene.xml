<world>
  <group>
    <models>
      <model file="tri.3d"><texture file="tiny.png"/></model>
    </models>
  </group>
</world>
