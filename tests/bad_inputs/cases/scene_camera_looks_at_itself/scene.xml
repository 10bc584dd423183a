<world>
  <camera>
    <position x="1" y="2" z="3"/>
    <lookAt x="1" y="2" z="3"/>
  </camera>
  <group>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
