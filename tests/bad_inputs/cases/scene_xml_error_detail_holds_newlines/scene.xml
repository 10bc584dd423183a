<wo2ld>
  <group>
    <transform>
      <?>rot1† z="0Fnsform>
      <?>rot1† z="0F"sform>
    <m<![CDATA[    <modelp>
</world>ø