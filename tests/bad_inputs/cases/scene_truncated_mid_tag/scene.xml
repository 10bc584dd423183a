<world>
  <group>
    <models>
      <mo