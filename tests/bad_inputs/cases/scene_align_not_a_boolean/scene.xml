<world>
  <group>
    <transform>
      <translate time="4" align="yes please"><point x="0" y="0" z="0"/><point x="1" y="0" z="1"/><point x="2" y="0" z="0"/><point x="3" y="0" z="1"/></translate>
    </transform>
    <models>
      <model file="tri.3d"/>
    </models>
  </group>
</world>
