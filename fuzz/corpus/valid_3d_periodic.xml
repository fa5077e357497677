<ParameterList name="pbxshock">
  <ParameterList name="Mesh"><Parameter name="dimensions" type="int" value="3"/>
    <Parameter name="cells_x" type="int" value="8"/><Parameter name="cells_y" type="int" value="8"/><Parameter name="cells_z" type="int" value="8"/>
    <Parameter name="patch_cells_x" type="int" value="4"/><Parameter name="patch_cells_y" type="int" value="4"/><Parameter name="patch_cells_z" type="int" value="4"/>
    <Parameter name="z_min" type="double" value="-1e-3"/><Parameter name="z_max" type="double" value="1e-3"/></ParameterList>
  <ParameterList name="Boundary"><Parameter name="x_low" type="string" value="periodic"/><Parameter name="x_high" type="string" value="periodic"/></ParameterList>
  <ParameterList name="Output"><Parameter name="checkpoint_every" type="int" value="10"/><Parameter name="restart_from" type="string" value=""/></ParameterList>
  <ParameterList name="Probes"><ParameterList name="z_axis"><Parameter name="start_z" type="double" value="-1e-3"/><Parameter name="end_z" type="double" value="1e-3"/><Parameter name="points" type="int" value="5"/></ParameterList></ParameterList>
</ParameterList>
