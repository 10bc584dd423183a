<world>
  <camera>
    <position x="0" y="5" z="0"/>
    <lookAt x="0" y="0" z="0"/>
  </camera>
  <group>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
