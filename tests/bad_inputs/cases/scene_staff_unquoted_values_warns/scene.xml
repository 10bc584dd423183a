<world>
  <camera>
    <position x=10 y=10 z=10/>
    <lookAt x=0 y=0 z=0/>
    <up x=0 y=1, z=0 />
  </camera>
  <group>
    <transform>
      <translate x=4  y=0 z =0 />
    </transform>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
