<ParameterList name="other"><ParameterList name="Time"/></ParameterList>
