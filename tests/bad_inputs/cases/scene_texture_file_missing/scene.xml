<world>
  <group>
    <models>
      <model file="tri.3d"><texture file="grass.jpg"/></model>
    </models>
  </group>
</world>
