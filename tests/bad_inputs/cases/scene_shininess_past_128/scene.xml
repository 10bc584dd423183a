<world>
  <group>
    <models>
      <model file="tri.3d"><color><shininess value="500"/></color></model>
    </models>
  </group>
</world>
