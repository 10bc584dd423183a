<world>
  <group>
    <models>
      <model file="tri.3d"><texture file="t.gif"/></model>
    </models>
  </group>
</world>
