<world>
  <group>
    <models>
      <model file="folder"/>
    </models>
  </group>
</world>
