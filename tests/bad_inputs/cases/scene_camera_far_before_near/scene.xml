<world>
  <camera>
    <position x="5" y="5" z="5"/>
    <lookAt x="0" y="0" z="0"/>
    <projection fov="60" near="10" far="1"/>
  </camera>
  <group>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
