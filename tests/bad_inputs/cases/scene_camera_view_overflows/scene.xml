<world>
  <camera>
    <position x="3e38" y="0" z="0"/>
    <lookAt x="-3e38" y="0" z="0"/>
    <up x="0" y="1" z="0"/>
  </camera>
  <group>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
