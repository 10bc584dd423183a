<world>
  <group>
    <models>
      <model file="tri2.3d"/>
    </models>
  </group>
</world>
