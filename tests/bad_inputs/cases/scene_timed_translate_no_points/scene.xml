<world>
  <group>
    <transform>
      <translate time="10"></translate>
    </transform>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
