<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Seat" guid="{35bd0c32-2b48-03d1-9fff-7e87b12c6b2c}" description="Seat plus occupant, 1-DOF on a moving base (Mondin et al. Table 1), optional end stops, ISO 2631-1 comfort of its acceleration: companion of FullCar with seat.coupling = 1" version="0.1.0" generationTool="fullcar (quick-xml)" variableNamingConvention="structured">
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
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies="7 8"/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies="7 8"/>
      <Unknown index="14" dependencies="7"/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
    </Outputs>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
