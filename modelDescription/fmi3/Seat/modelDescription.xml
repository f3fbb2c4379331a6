<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seat" instantiationToken="{37c875e2-eba3-e4b1-fde6-784966b7d32e}" description="Seat plus occupant, 1-DOF on a moving base (Mondin et al. Table 1), optional end stops, ISO 2631-1 comfort of its acceleration: companion of FullCar with seat.coupling = 1" version="0.1.0" generationTool="fullcar (quick-xml)" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Seat" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="Seat" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Float64 name="seat.m" valueReference="1" description="Mass of seat and occupant (paper Table 1 m1)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1" max="2000" start="100"/>
    <Float64 name="seat.k" valueReference="2" description="Seat stiffness (Table 1 k1)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="1" max="1000000000" start="98935"/>
    <Float64 name="seat.c" valueReference="3" description="Seat damping (Table 1 c1)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="10000000" start="615"/>
    <Float64 name="seat.stop_gap" valueReference="4" description="Free travel |z - z_base| before the end stop engages; 0 = no end stop" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="1" start="0"/>
    <Float64 name="seat.stop_k" valueReference="5" description="End-stop stiffness beyond the gap" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="1000000000" start="0"/>
    <Float64 name="seat.step" valueReference="6" description="Runge-Kutta 4 substep; at most the RK4 stability limit of the seat (checked at fmi2ExitInitializationMode, the limit in the message)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.000001" max="1" start="0.0001"/>
    <Float64 name="base.z" valueReference="10" description="Vertical displacement of the seat mount point (FullCar seat_mount.z)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="base.v_z" valueReference="11" description="Vertical velocity of the mount point (FullCar seat_mount.v_z)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="base.a_z" valueReference="12" description="Vertical acceleration of the mount point (FullCar seat_mount.a_z), for quadratic extrapolation" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="base.f_z" valueReference="20" description="Force of the seat on the body at the mount point, positive up (FullCar seat_mount.f_z)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="seat.z" valueReference="21" description="Seat vertical displacement from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="seat.v" valueReference="22" description="Seat vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="seat.a" valueReference="23" description="Seat vertical acceleration (unweighted; ISO 2631-1 input)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="seat.deflection" valueReference="24" description="Seat deflection z - z_base" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="exposure.duration" valueReference="30" description="Daily exposure time the comfort.A8, comfort.aren and comfort.vdvr outputs assume (Mondin et al.: 4 x 1 h)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001" start="14400"/>
    <Float64 name="comfort.sample_rate" valueReference="31" description="Fixed rate at which the comfort meter samples seat.a, on the seat&apos;s own time grid t0 + k / fs, independent of seat.step and of the communication step" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="200" max="1000000" start="1000"/>
    <Float64 name="comfort.a_w" valueReference="40" description="Wk-weighted seat acceleration at the last meter sample (ISO 2631-1, kz = 1)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.aw" valueReference="41" description="r.m.s. of the weighted seat acceleration since the start (ISO 2631-1 eq. 1)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.mtvv" valueReference="42" description="Maximum transient vibration value, 1 s running r.m.s. (ISO 2631-1 eq. 3)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.vdv" valueReference="43" description="Vibration dose value since the start (ISO 2631-1 eq. 5)" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="comfort.crest_factor" valueReference="44" description="Crest factor max|a_w| / aw (ISO 2631-1 6.2.1)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="comfort.A8" valueReference="45" description="Daily exposure A(8) = aw sqrt(T / 8 h), T = exposure.duration (2002/44/EC)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.aren" valueReference="46" description="Normalised exposure aren (NHO-09), T = exposure.duration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.vdvr" valueReference="47" description="Resulting vibration dose value VDVR (NHO-09), T = exposure.duration" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="state.seat.z" valueReference="100" description="Model Exchange state: seat vertical displacement (seat.z)" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="state.seat.v" valueReference="101" description="Model Exchange state: seat vertical velocity (seat.v)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="state.wk[1]" valueReference="102" description="Model Exchange state: ISO 2631-1 Wk filter state 1 of the seat acceleration (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[2]" valueReference="103" description="Model Exchange state: ISO 2631-1 Wk filter state 2 of the seat acceleration" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[3]" valueReference="104" description="Model Exchange state: ISO 2631-1 Wk filter state 3 of the seat acceleration" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[4]" valueReference="105" description="Model Exchange state: ISO 2631-1 Wk filter state 4 of the seat acceleration" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[5]" valueReference="106" description="Model Exchange state: ISO 2631-1 Wk filter state 5 of the seat acceleration" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[6]" valueReference="107" description="Model Exchange state: ISO 2631-1 Wk filter state 6 of the seat acceleration" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[7]" valueReference="108" description="Model Exchange state: ISO 2631-1 Wk filter state 7 of the seat acceleration" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[8]" valueReference="109" description="Model Exchange state: ISO 2631-1 Wk filter state 8 of the seat acceleration" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.aw2_integral" valueReference="110" description="Model Exchange state: integral of the squared Wk-weighted seat acceleration (comfort.aw = sqrt(it / T))" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="state.aw4_integral" valueReference="111" description="Model Exchange state: integral of the fourth power of the Wk-weighted seat acceleration (comfort.vdv = its fourth root)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="der(state.seat.z)" valueReference="120" description="Time derivative of state.seat.z" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="100"/>
    <Float64 name="der(state.seat.v)" valueReference="121" description="Time derivative of state.seat.v: -(k1 e + c1 e&apos; + end-stop force) / m1, e = state.seat.z - base.z" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="101"/>
    <Float64 name="der(state.wk[1])" valueReference="122" description="Time derivative of state.wk[1]" causality="local" variability="continuous" initial="calculated" derivative="102"/>
    <Float64 name="der(state.wk[2])" valueReference="123" description="Time derivative of state.wk[2]" causality="local" variability="continuous" initial="calculated" derivative="103"/>
    <Float64 name="der(state.wk[3])" valueReference="124" description="Time derivative of state.wk[3]" causality="local" variability="continuous" initial="calculated" derivative="104"/>
    <Float64 name="der(state.wk[4])" valueReference="125" description="Time derivative of state.wk[4]" causality="local" variability="continuous" initial="calculated" derivative="105"/>
    <Float64 name="der(state.wk[5])" valueReference="126" description="Time derivative of state.wk[5]" causality="local" variability="continuous" initial="calculated" derivative="106"/>
    <Float64 name="der(state.wk[6])" valueReference="127" description="Time derivative of state.wk[6]" causality="local" variability="continuous" initial="calculated" derivative="107"/>
    <Float64 name="der(state.wk[7])" valueReference="128" description="Time derivative of state.wk[7]" causality="local" variability="continuous" initial="calculated" derivative="108"/>
    <Float64 name="der(state.wk[8])" valueReference="129" description="Time derivative of state.wk[8]" causality="local" variability="continuous" initial="calculated" derivative="109"/>
    <Float64 name="der(state.aw2_integral)" valueReference="130" description="Time derivative of state.aw2_integral" causality="local" variability="continuous" initial="calculated" derivative="110"/>
    <Float64 name="der(state.aw4_integral)" valueReference="131" description="Time derivative of state.aw4_integral" causality="local" variability="continuous" initial="calculated" derivative="111"/>
    <Float64 name="event.stop_upper" valueReference="112" description="seat.deflection - seat.stop_gap: zero at contact with the upper end stop (1 without an end stop)" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="event.stop_lower" valueReference="113" description="seat.deflection + seat.stop_gap: zero at contact with the lower end stop (1 without an end stop)" causality="local" variability="continuous" initial="calculated" unit="m"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="20" dependencies="10 11 100 101 102 103 104 105 106 107 108 109 110 111"/>
    <Output valueReference="21" dependencies="10 11 100 101 102 103 104 105 106 107 108 109 110 111"/>
    <Output valueReference="22" dependencies="10 11 100 101 102 103 104 105 106 107 108 109 110 111"/>
    <Output valueReference="23" dependencies="10 11 100 101 102 103 104 105 106 107 108 109 110 111"/>
    <Output valueReference="24" dependencies="10 11 100 101 102 103 104 105 106 107 108 109 110 111"/>
    <Output valueReference="40" dependencies="10 11 100 101 102 103 104 105 106 107 108 109 110 111"/>
    <Output valueReference="41" dependencies="10 11 100 101 102 103 104 105 106 107 108 109 110 111"/>
    <Output valueReference="42" dependencies="10 11 100 101 102 103 104 105 106 107 108 109 110 111"/>
    <Output valueReference="43" dependencies="10 11 100 101 102 103 104 105 106 107 108 109 110 111"/>
    <Output valueReference="44" dependencies="10 11 100 101 102 103 104 105 106 107 108 109 110 111"/>
    <Output valueReference="45" dependencies="10 11 100 101 102 103 104 105 106 107 108 109 110 111"/>
    <Output valueReference="46" dependencies="10 11 100 101 102 103 104 105 106 107 108 109 110 111"/>
    <Output valueReference="47" dependencies="10 11 100 101 102 103 104 105 106 107 108 109 110 111"/>
    <ContinuousStateDerivative valueReference="120" dependencies="101"/>
    <ContinuousStateDerivative valueReference="121" dependencies="10 11 100 101"/>
    <ContinuousStateDerivative valueReference="122" dependencies="103"/>
    <ContinuousStateDerivative valueReference="123" dependencies="10 11 100 101 102 103"/>
    <ContinuousStateDerivative valueReference="124" dependencies="105"/>
    <ContinuousStateDerivative valueReference="125" dependencies="10 11 100 101 102 103 104 105"/>
    <ContinuousStateDerivative valueReference="126" dependencies="107"/>
    <ContinuousStateDerivative valueReference="127" dependencies="104 106 107"/>
    <ContinuousStateDerivative valueReference="128" dependencies="109"/>
    <ContinuousStateDerivative valueReference="129" dependencies="106 107 108 109"/>
    <ContinuousStateDerivative valueReference="130" dependencies="106 107 108 109"/>
    <ContinuousStateDerivative valueReference="131" dependencies="106 107 108 109"/>
    <InitialUnknown valueReference="20" dependencies=""/>
    <InitialUnknown valueReference="21" dependencies="10"/>
    <InitialUnknown valueReference="22" dependencies="11"/>
    <InitialUnknown valueReference="23" dependencies=""/>
    <InitialUnknown valueReference="24" dependencies=""/>
    <InitialUnknown valueReference="40" dependencies=""/>
    <InitialUnknown valueReference="41" dependencies=""/>
    <InitialUnknown valueReference="42" dependencies=""/>
    <InitialUnknown valueReference="43" dependencies=""/>
    <InitialUnknown valueReference="44" dependencies=""/>
    <InitialUnknown valueReference="45" dependencies=""/>
    <InitialUnknown valueReference="46" dependencies=""/>
    <InitialUnknown valueReference="47" dependencies=""/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <EventIndicator valueReference="112"/>
    <EventIndicator valueReference="113"/>
  </ModelStructure>
</fmiModelDescription>
