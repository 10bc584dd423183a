<world>
  <group>
    <models>
      <model file="tri.3d"><texture file="t.ppm"/></model>
    </models>
  </group>
</world>
