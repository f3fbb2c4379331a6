<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Tire" instantiationToken="{17152a02-b663-1c21-e0c9-e27143663bae}" description="Point-contact tire with lift-off (Mondin et al. Table 1 k, c; static preload): companion of FullCar with tire.coupling = 1" version="0.1.0" generationTool="fullcar (quick-xml)" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Tire" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="Tire" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusError" description="Messages with status fmi3Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal"/>
    <Category name="logCalls" description="Every FMI function call"/>
    <Category name="logInfo" description="Information about the configuration at fmi3OK: inputs held or parameters unused in this interface"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" tolerance="0.000001" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="tire.k" valueReference="1" description="Tire vertical stiffness (Table 1 k6..k9)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="1" max="1000000000" start="200000"/>
    <Float64 name="tire.c" valueReference="2" description="Tire vertical damping (Table 1 c6..c9)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="10000000" start="615"/>
    <Float64 name="tire.preload" valueReference="3" description="Static load F0 (FullCar tire_*.f_static; default: front-right of Table 1)" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="10000000" start="10215.190084"/>
    <Int32 name="tire.lift_off" valueReference="5" description="1: the force never pulls (max(0, F)), the wheel can leave the road; 0: linear tire" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="1"/>
    <Int32 name="tire.extrapolation" valueReference="6" description="1: between communication points the inputs move with their rates (hub.z with hub.v_z, hub.v_z with its input derivative; road likewise), so the force after a step refers to the step end; 0: inputs held as set" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="1"/>
    <Float64 name="hub.z" valueReference="10" description="Wheel hub vertical displacement (FullCar wheel_*.z)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="hub.v_z" valueReference="11" description="Wheel hub vertical velocity (FullCar wheel_*.v_z); its input derivative is the hub acceleration (FullCar output derivative of wheel_*.v_z)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="road.z" valueReference="12" description="Road height under the wheel (FullCar wheel_*.road_z)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="road.v_z" valueReference="13" description="Road rate under the wheel (FullCar wheel_*.road_v)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="hub.f_z" valueReference="20" description="Total tire force on the wheel, positive up: max(0, F0 + k (zr - zw) + c (vr - vw)) (FullCar wheel_*.f_z)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tire.in_contact" valueReference="21" description="1 while the tire carries load, 0 while the wheel is off the road" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="tire.lift_off_count" valueReference="22" description="Lift-off episodes since the start" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="tire.lift_off_time" valueReference="23" description="Total time off the road since the start" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="state.airborne_time" valueReference="100" description="Model Exchange state: total time off the road (tire.lift_off_time)" causality="local" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="der(state.airborne_time)" valueReference="120" description="Time derivative of state.airborne_time: 1 while the wheel is off the road, else 0" causality="local" variability="continuous" initial="calculated" derivative="100"/>
    <Float64 name="event.lift_off" valueReference="101" description="F0 + k (road.z - hub.z) + c (road.v_z - hub.v_z), the unclipped force: zero at lift-off and touch-down (1 with tire.lift_off = 0)" causality="local" variability="continuous" initial="calculated" unit="N"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="20" dependencies="10 11 12 13 100"/>
    <Output valueReference="21" dependencies="10 11 12 13 100"/>
    <Output valueReference="22" dependencies="10 11 12 13 100"/>
    <Output valueReference="23" dependencies="10 11 12 13 100"/>
    <ContinuousStateDerivative valueReference="120" dependencies="10 11 12 13"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="120"/>
    <EventIndicator valueReference="101"/>
  </ModelStructure>
</fmiModelDescription>
