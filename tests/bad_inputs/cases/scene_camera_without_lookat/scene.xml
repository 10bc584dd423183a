<world>
  <camera>
    <position x="1" y="1" z="1"/>
  </camera>
  <group>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
