<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Seat" guid="{808f8d1e-a3e7-230a-12e0-c04776a385e5}" description="Seat plus occupant, 1-DOF on a moving base (Mondin et al. Table 1), optional end stops, ISO 2631-1 comfort of its acceleration: companion of FullCar with seat.coupling = 1" version="0.1.0" generationTool="fullcar (quick-xml)" variableNamingConvention="structured" numberOfEventIndicators="2">
  <ModelExchange modelIdentifier="Seat" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="Seat" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/s1.75"/>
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
    <ScalarVariable name="seat.m" valueReference="1" description="Mass of seat and occupant (paper Table 1 m1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1" max="2000" start="100"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="seat.k" valueReference="2" description="Seat stiffness (Table 1 k1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="98935"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="seat.c" valueReference="3" description="Seat damping (Table 1 c1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="615"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="seat.stop_gap" valueReference="4" description="Free travel |z - z_base| before the end stop engages; 0 = no end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="seat.stop_k" valueReference="5" description="End-stop stiffness beyond the gap" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="seat.step" valueReference="6" description="Runge-Kutta 4 substep; at most the RK4 stability limit of the seat (checked at fmi2ExitInitializationMode, the limit in the message)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000001" max="1" start="0.0001"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="base.z" valueReference="10" description="Vertical displacement of the seat mount point (FullCar seat_mount.z)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="base.v_z" valueReference="11" description="Vertical velocity of the mount point (FullCar seat_mount.v_z)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="base.a_z" valueReference="12" description="Vertical acceleration of the mount point (FullCar seat_mount.a_z), for quadratic extrapolation" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="base.f_z" valueReference="20" description="Force of the seat on the body at the mount point, positive up (FullCar seat_mount.f_z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="seat.z" valueReference="21" description="Seat vertical displacement from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="seat.v" valueReference="22" description="Seat vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="seat.a" valueReference="23" description="Seat vertical acceleration (unweighted; ISO 2631-1 input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="seat.deflection" valueReference="24" description="Seat deflection z - z_base" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="exposure.duration" valueReference="30" description="Daily exposure time the comfort.A8, comfort.aren and comfort.vdvr outputs assume (Mondin et al.: 4 x 1 h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001" start="14400"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="comfort.sample_rate" valueReference="31" description="Fixed rate at which the comfort meter samples seat.a, on the seat&apos;s own time grid t0 + k / fs, independent of seat.step and of the communication step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="200" max="1000000" start="1000"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="comfort.a_w" valueReference="40" description="Wk-weighted seat acceleration at the last meter sample (ISO 2631-1, kz = 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="comfort.aw" valueReference="41" description="r.m.s. of the weighted seat acceleration since the start (ISO 2631-1 eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="comfort.mtvv" valueReference="42" description="Maximum transient vibration value, 1 s running r.m.s. (ISO 2631-1 eq. 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="comfort.vdv" valueReference="43" description="Vibration dose value since the start (ISO 2631-1 eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="comfort.crest_factor" valueReference="44" description="Crest factor max|a_w| / aw (ISO 2631-1 6.2.1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="comfort.A8" valueReference="45" description="Daily exposure A(8) = aw sqrt(T / 8 h), T = exposure.duration (2002/44/EC)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="comfort.aren" valueReference="46" description="Normalised exposure aren (NHO-09), T = exposure.duration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="comfort.vdvr" valueReference="47" description="Resulting vibration dose value VDVR (NHO-09), T = exposure.duration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="state.seat.z" valueReference="100" description="Model Exchange state: seat vertical displacement (seat.z)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="state.seat.v" valueReference="101" description="Model Exchange state: seat vertical velocity (seat.v)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="state.wk[1]" valueReference="102" description="Model Exchange state: ISO 2631-1 Wk filter state 1 of the seat acceleration (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="state.wk[2]" valueReference="103" description="Model Exchange state: ISO 2631-1 Wk filter state 2 of the seat acceleration" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="state.wk[3]" valueReference="104" description="Model Exchange state: ISO 2631-1 Wk filter state 3 of the seat acceleration" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="state.wk[4]" valueReference="105" description="Model Exchange state: ISO 2631-1 Wk filter state 4 of the seat acceleration" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="state.wk[5]" valueReference="106" description="Model Exchange state: ISO 2631-1 Wk filter state 5 of the seat acceleration" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="state.wk[6]" valueReference="107" description="Model Exchange state: ISO 2631-1 Wk filter state 6 of the seat acceleration" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="state.wk[7]" valueReference="108" description="Model Exchange state: ISO 2631-1 Wk filter state 7 of the seat acceleration" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="state.wk[8]" valueReference="109" description="Model Exchange state: ISO 2631-1 Wk filter state 8 of the seat acceleration" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="state.aw2_integral" valueReference="110" description="Model Exchange state: integral of the squared Wk-weighted seat acceleration (comfort.aw = sqrt(it / T))" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="state.aw4_integral" valueReference="111" description="Model Exchange state: integral of the fourth power of the Wk-weighted seat acceleration (comfort.vdv = its fourth root)" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="der(state.seat.z)" valueReference="120" description="Time derivative of state.seat.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="25"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="der(state.seat.v)" valueReference="121" description="Time derivative of state.seat.v: -(k1 e + c1 e&apos; + end-stop force) / m1, e = state.seat.z - base.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="26"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="der(state.wk[1])" valueReference="122" description="Time derivative of state.wk[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="27"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="der(state.wk[2])" valueReference="123" description="Time derivative of state.wk[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="28"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="der(state.wk[3])" valueReference="124" description="Time derivative of state.wk[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="29"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="der(state.wk[4])" valueReference="125" description="Time derivative of state.wk[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="30"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="der(state.wk[5])" valueReference="126" description="Time derivative of state.wk[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="31"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="der(state.wk[6])" valueReference="127" description="Time derivative of state.wk[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="32"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="der(state.wk[7])" valueReference="128" description="Time derivative of state.wk[7]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="33"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="der(state.wk[8])" valueReference="129" description="Time derivative of state.wk[8]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="34"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="der(state.aw2_integral)" valueReference="130" description="Time derivative of state.aw2_integral" causality="local" variability="continuous" initial="calculated">
      <Real derivative="35"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="der(state.aw4_integral)" valueReference="131" description="Time derivative of state.aw4_integral" causality="local" variability="continuous" initial="calculated">
      <Real derivative="36"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies="7 8 25 26 27 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="11" dependencies="7 8 25 26 27 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="12" dependencies="7 8 25 26 27 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="13" dependencies="7 8 25 26 27 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="14" dependencies="7 8 25 26 27 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="17" dependencies="7 8 25 26 27 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="18" dependencies="7 8 25 26 27 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="19" dependencies="7 8 25 26 27 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="20" dependencies="7 8 25 26 27 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="21" dependencies="7 8 25 26 27 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="22" dependencies="7 8 25 26 27 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="23" dependencies="7 8 25 26 27 28 29 30 31 32 33 34 35 36"/>
      <Unknown index="24" dependencies="7 8 25 26 27 28 29 30 31 32 33 34 35 36"/>
    </Outputs>
    <Derivatives>
      <Unknown index="37" dependencies="26"/>
      <Unknown index="38" dependencies="25 26 7 8"/>
      <Unknown index="39" dependencies="28"/>
      <Unknown index="40" dependencies="25 26 7 8 27 28"/>
      <Unknown index="41" dependencies="30"/>
      <Unknown index="42" dependencies="25 26 7 8 27 28 29 30"/>
      <Unknown index="43" dependencies="32"/>
      <Unknown index="44" dependencies="29 31 32"/>
      <Unknown index="45" dependencies="34"/>
      <Unknown index="46" dependencies="31 32 33 34"/>
      <Unknown index="47" dependencies="31 32 33 34"/>
      <Unknown index="48" dependencies="31 32 33 34"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies="7"/>
      <Unknown index="12" dependencies="8"/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
