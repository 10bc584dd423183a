<world>
  <group>
    <models>
      <model file="m.3d" layout="binary-xyz"/>
    </models>
  </group>
</world>
