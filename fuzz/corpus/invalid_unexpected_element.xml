<ParameterList name="pbxshock"><Comment>x</Comment><!-- c --><Parameter name="a&amp;b" type="string" value="&lt;&quot;&gt;"/></ParameterList>
