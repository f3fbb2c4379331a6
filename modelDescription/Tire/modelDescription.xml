<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Tire" guid="{c5d7ea2f-99a2-4d4a-65ac-9fd929f79e55}" description="Point-contact tire with lift-off (Mondin et al. Table 1 k, c; static preload): companion of FullCar with tire.coupling = 1" version="0.1.0" generationTool="fullcar (quick-xml)" variableNamingConvention="structured" numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="Tire" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="Tire" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusError" description="Messages with status fmi2Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal"/>
    <Category name="logCalls" description="Every FMI function call"/>
    <Category name="logInfo" description="Information about the configuration at fmi2OK: inputs held or parameters unused in this interface"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" tolerance="0.000001" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="tire.k" valueReference="1" description="Tire vertical stiffness (Table 1 k6..k9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="200000"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="tire.c" valueReference="2" description="Tire vertical damping (Table 1 c6..c9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="615"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="tire.preload" valueReference="3" description="Static load F0 (FullCar tire_*.f_static; default: front-right of Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="10000000" start="10215.190084"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="tire.lift_off" valueReference="5" description="1: the force never pulls (max(0, F)), the wheel can leave the road; 0: linear tire" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="tire.extrapolation" valueReference="6" description="1: between communication points the inputs move with their rates (hub.z with hub.v_z, hub.v_z with its input derivative; road likewise), so the force after a step refers to the step end; 0: inputs held as set" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="hub.z" valueReference="10" description="Wheel hub vertical displacement (FullCar wheel_*.z)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="hub.v_z" valueReference="11" description="Wheel hub vertical velocity (FullCar wheel_*.v_z); its input derivative is the hub acceleration (FullCar output derivative of wheel_*.v_z)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="road.z" valueReference="12" description="Road height under the wheel (FullCar wheel_*.road_z)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="road.v_z" valueReference="13" description="Road rate under the wheel (FullCar wheel_*.road_v)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="hub.f_z" valueReference="20" description="Total tire force on the wheel, positive up: max(0, F0 + k (zr - zw) + c (vr - vw)) (FullCar wheel_*.f_z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="tire.in_contact" valueReference="21" description="1 while the tire carries load, 0 while the wheel is off the road" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="tire.lift_off_count" valueReference="22" description="Lift-off episodes since the start" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="tire.lift_off_time" valueReference="23" description="Total time off the road since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="state.airborne_time" valueReference="100" description="Model Exchange state: total time off the road (tire.lift_off_time)" causality="local" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="der(state.airborne_time)" valueReference="120" description="Time derivative of state.airborne_time: 1 while the wheel is off the road, else 0" causality="local" variability="continuous" initial="calculated">
      <Real derivative="14"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies="6 7 8 9 14"/>
      <Unknown index="11" dependencies="6 7 8 9 14"/>
      <Unknown index="12" dependencies="6 7 8 9 14"/>
      <Unknown index="13" dependencies="6 7 8 9 14"/>
    </Outputs>
    <Derivatives>
      <Unknown index="15" dependencies="6 7 8 9"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
