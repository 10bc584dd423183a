<world>
  <group>
    <models>
      <model file="m.3d" layout="nine"/>
    </models>
  </group>
</world>
