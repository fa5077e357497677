<!-- One patch for two ranks: an input error every rank must report together (exit 2, no hang). -->
<ParameterList name="pbxshock">
  <ParameterList name="Mesh">
    <Parameter name="cells_x" type="int" value="16"/>
    <Parameter name="cells_y" type="int" value="16"/>
    <Parameter name="patch_cells_x" type="int" value="16"/>
    <Parameter name="patch_cells_y" type="int" value="16"/>
  </ParameterList>
  <ParameterList name="Output"><Parameter name="directory" type="string" value="one_patch_out"/></ParameterList>
</ParameterList>
