<world>
  <group>
    <models>
      <model file="tri.3d"><color><diffuse R="256" G="0" B="0"/></color></model>
    </models>
  </group>
</world>
