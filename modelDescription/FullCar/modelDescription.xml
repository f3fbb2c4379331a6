<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FullCar" guid="{e16d0ed9-79d1-bb7a-5a5f-b216443459e3}" description="8-DOF full-car ride model with driver&apos;s seat (Mondin et al., CILAMCE 2024): ISO 8608 road, ISO 2631-1 comfort" version="0.1.0" generationTool="fullcar (quick-xml)" variableNamingConvention="structured" numberOfEventIndicators="90">
  <ModelExchange modelIdentifier="FullCar" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="FullCar" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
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
    <Category name="logSolver" description="Integrator and step information"/>
    <Category name="logInfo" description="Information about the configuration at fmi2OK: what a coupling expects, inputs held or parameters unused in this interface"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" tolerance="0.000001" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="seat.m" valueReference="1" description="Mass of the driver&apos;s seat with its occupant (m1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1" max="2000" start="100"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="seat.k" valueReference="2" description="Seat stiffness (k1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="98935"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="seat.c" valueReference="3" description="Seat damping (c1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="615"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="seat.x" valueReference="4" description="Longitudinal position of the seat ahead of the CG (ls)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50" max="50" start="0.234"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="seat.y" valueReference="5" description="Lateral position of the seat, positive to the left of the CG (bs)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50" max="50" start="0.52"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="body.m" valueReference="6" description="Sprung (body) mass (m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="10" max="1000000" start="3500"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="body.I_pitch" valueReference="7" description="Body pitch moment of inertia (Ip)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.1" max="100000000" start="4140"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="body.I_roll" valueReference="8" description="Body roll moment of inertia (Ir)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.1" max="100000000" start="700.7"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="geometry.lf" valueReference="9" description="Distance from the CG forward to the front axle (lf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="50" start="1.55"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="geometry.lr" valueReference="10" description="Distance from the CG back to the rear axle (lr)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="50" start="1.98"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="geometry.bl" valueReference="11" description="Lateral distance from the CG to the left wheels (bl)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="50" start="1.04"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="geometry.br" valueReference="12" description="Lateral distance from the CG to the right wheels (br)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="50" start="1.04"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="wheel.m" valueReference="13" description="Unsprung mass of each wheel (m3..m6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.1" max="100000" start="44"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="front.k_susp" valueReference="14" description="Front suspension stiffness (k2, k3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="96861"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="front.c_susp" valueReference="15" description="Front suspension damping (c2, c3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="2460"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="rear.k_susp" valueReference="16" description="Rear suspension stiffness (k4, k5; printed &apos;front&apos; in Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="52310"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="rear.c_susp" valueReference="17" description="Rear suspension damping (c4, c5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="2500"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="front.k_tire" valueReference="18" description="Front tire stiffness (k6, k7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="200000"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="front.c_tire" valueReference="19" description="Front tire damping (c6, c7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="615"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="rear.k_tire" valueReference="20" description="Rear tire stiffness (k8, k9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="200000"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="rear.c_tire" valueReference="21" description="Rear tire damping (c8, c9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="615"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="seat.h" valueReference="22" description="Height of the seat surface above the body&apos;s CG (hs; not in the paper: docs/domain.md section 4a), the lever of pitch and roll in the seat&apos;s x and y accelerations" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-5" max="10" start="1"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="solver" valueReference="501" description="Integrator: 1 Newmark (paper eq. 9), 2 central differences (eqs. 7-8), 3 exact state-space discretisation (eq. 10)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="solver.step" valueReference="30" description="Internal integration step h; the communication step need not be a multiple of it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000001" max="1" start="0.001"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="newmark.beta" valueReference="31" description="Newmark beta (1/4 = average acceleration, after Bathe)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.25" max="1" start="0.25"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="newmark.gamma" valueReference="32" description="Newmark gamma" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="road.source" valueReference="502" description="Road: 0 = the road.z_* inputs, 1 = built-in ISO 8608 random road" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="road.class" valueReference="503" description="ISO 8608 road class 1..8 = A..H (5 = E, the paper&apos;s road)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="5"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="road.Gd_n0" valueReference="40" description="Displacement PSD Gd(n0) at n0 = 0.1 cycles/m; 0 = the class&apos;s geometric mean" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="road.seed" valueReference="504" description="Seed of the built-in road&apos;s random phases (same seed, same road)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="road.coherence_model" valueReference="508" description="How the left/right coherence gamma(n) of paper eq. 2 is read (a modelling assumption): 0 ordinary coherence, cross-spectrum gamma Gd (right = gamma left + sqrt(1 - gamma^2) independent); 1 squared coherence, right = sqrt(gamma) left + sqrt(1 - gamma) independent (tracks more alike, less roll)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="road.coherence_cutoff" valueReference="41" description="Left/right coherence cut-off nl, cycles/m (paper, after Fossati et al.)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" min="0" max="100" start="0.2"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="road.n_min" valueReference="42" description="Lowest spatial frequency of the built-in road, cycles/m (&lt; road.n_max, &gt;= road.n_max / 4096)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" min="0.000001" max="100" start="0.011"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="road.n_max" valueReference="43" description="Highest spatial frequency of the built-in road, cycles/m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" min="0.000001" max="100" start="2.83"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="road.waviness" valueReference="44" description="Exponent w of the road PSD Gd(n) = Gd(n0) (n / n0)^-w (ISO 8608: 2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="5" start="2"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="exposure.duration" valueReference="50" description="Daily exposure time the comfort.A8 and comfort.aren outputs assume (paper: 4 x 1 h; at most one day)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1" max="86400" start="14400"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="seat.coupling" valueReference="505" description="Seat: 0 built-in (paper eq. 6), 1 external (the seat DoF is dropped; seat_mount.* ports; seat and comfort outputs are 0)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="tire.coupling" valueReference="506" description="Tires: 0 built-in, 1 external (the four tire spring-dampers are dropped; wheel_*.f_z inputs)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="coupling.extrapolation" valueReference="507" description="Port forces between communication points when the host gives no input derivative: 0 held, 1 continued with the slope of the last two values set (first-order hold, for hosts that pass values only, e.g. libcosim, ecos)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="seat.axes" valueReference="509" description="Seat x and y health meters (Wd, 1.4) and roll and pitch comfort meters (We) from seat.a_x, seat.a_y, body.roll_acc, body.pitch_acc: 0 off (the comfort_x.*, comfort_y.* and three-axis comfort.* outputs are 0), 1 on (Co-Simulation: solver.step &lt;= 0.001 s; Model Exchange: the meters are 32 more continuous states, whose derivatives are 0 while off)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="seat.trade_offs" valueReference="511" description="The seat designer&apos;s trade-offs (SEAT value, seat travel, suspension working space, dynamic tire load; ISO 10326-1 for the SEAT value): 0 off (the trade_offs.* outputs and the per-corner deflection_rms, deflection_peak, dynamic_load_ratio read 0 with trade_offs.valid = 0), 1 on from the start of the run (Co-Simulation with the built-in seat only, solver.step &lt;= 0.001 s; Model Exchange refuses it: its integrator has no per-step meters)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="seat.end_stop_gap" valueReference="51" description="End-stop gap of the seat&apos;s travel relative to its mount (m, +-): trade_offs.beyond_end_stop is the share of the time beyond it (default 0.05, half a suspension seat&apos;s typical 100 mm stroke; used with seat.trade_offs = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="0.5" start="0.05"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="seat.rebound_ratio" valueReference="1000" description="Rebound over bump damping of the seat damper: seat.c in bump (compression), this times seat.c in rebound (1 = the paper&apos;s symmetric damper)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="10" start="1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="seat.damper_points" valueReference="1001" description="Points of the tabulated seat damper curve (0 = none, the damper is seat.c with seat.rebound_ratio; 2..10 = the curve replaces both)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="seat.spring_points" valueReference="1002" description="Points of the tabulated seat spring curve (0 = none, the spring is seat.k; 2..10 = the curve replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="seat.bump_stop_gap" valueReference="1003" description="Compression travel of the seat element from the static equilibrium to its bump stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.05"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="seat.bump_stop_k" valueReference="1004" description="Contact stiffness of the seat bump stop (0 = no stop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="seat.bump_stop_c" valueReference="1005" description="Contact damping of the seat bump stop (only in contact; the contact never pulls)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="seat.rebound_stop_gap" valueReference="1006" description="Extension travel of the seat element from the static equilibrium to its rebound stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.05"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="seat.rebound_stop_k" valueReference="1007" description="Contact stiffness of the seat rebound stop (0 = no stop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="seat.rebound_stop_c" valueReference="1008" description="Contact damping of the seat rebound stop (only in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="seat.damper_v1" valueReference="1009" description="Elongation rate (extension positive) of point 1 of the seat damper curve (used when seat.damper_points &gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="seat.damper_f1" valueReference="1010" description="Damper force (tension positive) at point 1 of the seat damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="seat.damper_v2" valueReference="1011" description="Elongation rate (extension positive) of point 2 of the seat damper curve (used when seat.damper_points &gt;= 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="seat.damper_f2" valueReference="1012" description="Damper force (tension positive) at point 2 of the seat damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="seat.damper_v3" valueReference="1013" description="Elongation rate (extension positive) of point 3 of the seat damper curve (used when seat.damper_points &gt;= 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="seat.damper_f3" valueReference="1014" description="Damper force (tension positive) at point 3 of the seat damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="seat.damper_v4" valueReference="1015" description="Elongation rate (extension positive) of point 4 of the seat damper curve (used when seat.damper_points &gt;= 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="seat.damper_f4" valueReference="1016" description="Damper force (tension positive) at point 4 of the seat damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="seat.damper_v5" valueReference="1017" description="Elongation rate (extension positive) of point 5 of the seat damper curve (used when seat.damper_points &gt;= 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="seat.damper_f5" valueReference="1018" description="Damper force (tension positive) at point 5 of the seat damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="seat.damper_v6" valueReference="1019" description="Elongation rate (extension positive) of point 6 of the seat damper curve (used when seat.damper_points &gt;= 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="seat.damper_f6" valueReference="1020" description="Damper force (tension positive) at point 6 of the seat damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="seat.damper_v7" valueReference="1021" description="Elongation rate (extension positive) of point 7 of the seat damper curve (used when seat.damper_points &gt;= 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="seat.damper_f7" valueReference="1022" description="Damper force (tension positive) at point 7 of the seat damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="seat.damper_v8" valueReference="1023" description="Elongation rate (extension positive) of point 8 of the seat damper curve (used when seat.damper_points &gt;= 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="seat.damper_f8" valueReference="1024" description="Damper force (tension positive) at point 8 of the seat damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="seat.damper_v9" valueReference="1025" description="Elongation rate (extension positive) of point 9 of the seat damper curve (used when seat.damper_points &gt;= 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="seat.damper_f9" valueReference="1026" description="Damper force (tension positive) at point 9 of the seat damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="seat.damper_v10" valueReference="1027" description="Elongation rate (extension positive) of point 10 of the seat damper curve (used when seat.damper_points &gt;= 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="seat.damper_f10" valueReference="1028" description="Damper force (tension positive) at point 10 of the seat damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="seat.spring_x1" valueReference="1029" description="Elongation from the static equilibrium (extension positive) of point 1 of the seat spring curve (used when seat.spring_points &gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="seat.spring_f1" valueReference="1030" description="Spring force over the static load (tension positive) at point 1 of the seat spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="seat.spring_x2" valueReference="1031" description="Elongation from the static equilibrium (extension positive) of point 2 of the seat spring curve (used when seat.spring_points &gt;= 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="seat.spring_f2" valueReference="1032" description="Spring force over the static load (tension positive) at point 2 of the seat spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="seat.spring_x3" valueReference="1033" description="Elongation from the static equilibrium (extension positive) of point 3 of the seat spring curve (used when seat.spring_points &gt;= 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="seat.spring_f3" valueReference="1034" description="Spring force over the static load (tension positive) at point 3 of the seat spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="seat.spring_x4" valueReference="1035" description="Elongation from the static equilibrium (extension positive) of point 4 of the seat spring curve (used when seat.spring_points &gt;= 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="seat.spring_f4" valueReference="1036" description="Spring force over the static load (tension positive) at point 4 of the seat spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="seat.spring_x5" valueReference="1037" description="Elongation from the static equilibrium (extension positive) of point 5 of the seat spring curve (used when seat.spring_points &gt;= 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="seat.spring_f5" valueReference="1038" description="Spring force over the static load (tension positive) at point 5 of the seat spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="seat.spring_x6" valueReference="1039" description="Elongation from the static equilibrium (extension positive) of point 6 of the seat spring curve (used when seat.spring_points &gt;= 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="seat.spring_f6" valueReference="1040" description="Spring force over the static load (tension positive) at point 6 of the seat spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="seat.spring_x7" valueReference="1041" description="Elongation from the static equilibrium (extension positive) of point 7 of the seat spring curve (used when seat.spring_points &gt;= 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="seat.spring_f7" valueReference="1042" description="Spring force over the static load (tension positive) at point 7 of the seat spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="seat.spring_x8" valueReference="1043" description="Elongation from the static equilibrium (extension positive) of point 8 of the seat spring curve (used when seat.spring_points &gt;= 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="seat.spring_f8" valueReference="1044" description="Spring force over the static load (tension positive) at point 8 of the seat spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="seat.spring_x9" valueReference="1045" description="Elongation from the static equilibrium (extension positive) of point 9 of the seat spring curve (used when seat.spring_points &gt;= 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="seat.spring_f9" valueReference="1046" description="Spring force over the static load (tension positive) at point 9 of the seat spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="seat.spring_x10" valueReference="1047" description="Elongation from the static equilibrium (extension positive) of point 10 of the seat spring curve (used when seat.spring_points &gt;= 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="seat.spring_f10" valueReference="1048" description="Spring force over the static load (tension positive) at point 10 of the seat spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="front.rebound_ratio" valueReference="1049" description="Rebound over bump damping of the front damper: front.c_susp in bump (compression), this times front.c_susp in rebound (1 = the paper&apos;s symmetric damper)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="10" start="1"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="front.damper_points" valueReference="1050" description="Points of the tabulated front damper curve (0 = none, the damper is front.c_susp with front.rebound_ratio; 2..10 = the curve replaces both)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="front.spring_points" valueReference="1051" description="Points of the tabulated front spring curve (0 = none, the spring is front.k_susp; 2..10 = the curve replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="front.bump_stop_gap" valueReference="1052" description="Compression travel of the front element from the static equilibrium to its bump stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.05"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="front.bump_stop_k" valueReference="1053" description="Contact stiffness of the front bump stop (0 = no stop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="front.bump_stop_c" valueReference="1054" description="Contact damping of the front bump stop (only in contact; the contact never pulls)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="front.rebound_stop_gap" valueReference="1055" description="Extension travel of the front element from the static equilibrium to its rebound stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.05"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="front.rebound_stop_k" valueReference="1056" description="Contact stiffness of the front rebound stop (0 = no stop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="front.rebound_stop_c" valueReference="1057" description="Contact damping of the front rebound stop (only in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="front.damper_v1" valueReference="1058" description="Elongation rate (extension positive) of point 1 of the front damper curve (used when front.damper_points &gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="front.damper_f1" valueReference="1059" description="Damper force (tension positive) at point 1 of the front damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="front.damper_v2" valueReference="1060" description="Elongation rate (extension positive) of point 2 of the front damper curve (used when front.damper_points &gt;= 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="front.damper_f2" valueReference="1061" description="Damper force (tension positive) at point 2 of the front damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="front.damper_v3" valueReference="1062" description="Elongation rate (extension positive) of point 3 of the front damper curve (used when front.damper_points &gt;= 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="front.damper_f3" valueReference="1063" description="Damper force (tension positive) at point 3 of the front damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="front.damper_v4" valueReference="1064" description="Elongation rate (extension positive) of point 4 of the front damper curve (used when front.damper_points &gt;= 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="front.damper_f4" valueReference="1065" description="Damper force (tension positive) at point 4 of the front damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="front.damper_v5" valueReference="1066" description="Elongation rate (extension positive) of point 5 of the front damper curve (used when front.damper_points &gt;= 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="front.damper_f5" valueReference="1067" description="Damper force (tension positive) at point 5 of the front damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="front.damper_v6" valueReference="1068" description="Elongation rate (extension positive) of point 6 of the front damper curve (used when front.damper_points &gt;= 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="front.damper_f6" valueReference="1069" description="Damper force (tension positive) at point 6 of the front damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="front.damper_v7" valueReference="1070" description="Elongation rate (extension positive) of point 7 of the front damper curve (used when front.damper_points &gt;= 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="front.damper_f7" valueReference="1071" description="Damper force (tension positive) at point 7 of the front damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="front.damper_v8" valueReference="1072" description="Elongation rate (extension positive) of point 8 of the front damper curve (used when front.damper_points &gt;= 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="front.damper_f8" valueReference="1073" description="Damper force (tension positive) at point 8 of the front damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="front.damper_v9" valueReference="1074" description="Elongation rate (extension positive) of point 9 of the front damper curve (used when front.damper_points &gt;= 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="front.damper_f9" valueReference="1075" description="Damper force (tension positive) at point 9 of the front damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="front.damper_v10" valueReference="1076" description="Elongation rate (extension positive) of point 10 of the front damper curve (used when front.damper_points &gt;= 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="front.damper_f10" valueReference="1077" description="Damper force (tension positive) at point 10 of the front damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="front.spring_x1" valueReference="1078" description="Elongation from the static equilibrium (extension positive) of point 1 of the front spring curve (used when front.spring_points &gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="front.spring_f1" valueReference="1079" description="Spring force over the static load (tension positive) at point 1 of the front spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="front.spring_x2" valueReference="1080" description="Elongation from the static equilibrium (extension positive) of point 2 of the front spring curve (used when front.spring_points &gt;= 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="front.spring_f2" valueReference="1081" description="Spring force over the static load (tension positive) at point 2 of the front spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="front.spring_x3" valueReference="1082" description="Elongation from the static equilibrium (extension positive) of point 3 of the front spring curve (used when front.spring_points &gt;= 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="front.spring_f3" valueReference="1083" description="Spring force over the static load (tension positive) at point 3 of the front spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="front.spring_x4" valueReference="1084" description="Elongation from the static equilibrium (extension positive) of point 4 of the front spring curve (used when front.spring_points &gt;= 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="front.spring_f4" valueReference="1085" description="Spring force over the static load (tension positive) at point 4 of the front spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="front.spring_x5" valueReference="1086" description="Elongation from the static equilibrium (extension positive) of point 5 of the front spring curve (used when front.spring_points &gt;= 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="front.spring_f5" valueReference="1087" description="Spring force over the static load (tension positive) at point 5 of the front spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="front.spring_x6" valueReference="1088" description="Elongation from the static equilibrium (extension positive) of point 6 of the front spring curve (used when front.spring_points &gt;= 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="front.spring_f6" valueReference="1089" description="Spring force over the static load (tension positive) at point 6 of the front spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="front.spring_x7" valueReference="1090" description="Elongation from the static equilibrium (extension positive) of point 7 of the front spring curve (used when front.spring_points &gt;= 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="front.spring_f7" valueReference="1091" description="Spring force over the static load (tension positive) at point 7 of the front spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="front.spring_x8" valueReference="1092" description="Elongation from the static equilibrium (extension positive) of point 8 of the front spring curve (used when front.spring_points &gt;= 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="front.spring_f8" valueReference="1093" description="Spring force over the static load (tension positive) at point 8 of the front spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="front.spring_x9" valueReference="1094" description="Elongation from the static equilibrium (extension positive) of point 9 of the front spring curve (used when front.spring_points &gt;= 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="front.spring_f9" valueReference="1095" description="Spring force over the static load (tension positive) at point 9 of the front spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="front.spring_x10" valueReference="1096" description="Elongation from the static equilibrium (extension positive) of point 10 of the front spring curve (used when front.spring_points &gt;= 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="front.spring_f10" valueReference="1097" description="Spring force over the static load (tension positive) at point 10 of the front spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="rear.rebound_ratio" valueReference="1098" description="Rebound over bump damping of the rear damper: rear.c_susp in bump (compression), this times rear.c_susp in rebound (1 = the paper&apos;s symmetric damper)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="10" start="1"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="rear.damper_points" valueReference="1099" description="Points of the tabulated rear damper curve (0 = none, the damper is rear.c_susp with rear.rebound_ratio; 2..10 = the curve replaces both)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="rear.spring_points" valueReference="1100" description="Points of the tabulated rear spring curve (0 = none, the spring is rear.k_susp; 2..10 = the curve replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="rear.bump_stop_gap" valueReference="1101" description="Compression travel of the rear element from the static equilibrium to its bump stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.05"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="rear.bump_stop_k" valueReference="1102" description="Contact stiffness of the rear bump stop (0 = no stop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="rear.bump_stop_c" valueReference="1103" description="Contact damping of the rear bump stop (only in contact; the contact never pulls)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="rear.rebound_stop_gap" valueReference="1104" description="Extension travel of the rear element from the static equilibrium to its rebound stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.05"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="rear.rebound_stop_k" valueReference="1105" description="Contact stiffness of the rear rebound stop (0 = no stop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="rear.rebound_stop_c" valueReference="1106" description="Contact damping of the rear rebound stop (only in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="rear.damper_v1" valueReference="1107" description="Elongation rate (extension positive) of point 1 of the rear damper curve (used when rear.damper_points &gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="rear.damper_f1" valueReference="1108" description="Damper force (tension positive) at point 1 of the rear damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="rear.damper_v2" valueReference="1109" description="Elongation rate (extension positive) of point 2 of the rear damper curve (used when rear.damper_points &gt;= 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="rear.damper_f2" valueReference="1110" description="Damper force (tension positive) at point 2 of the rear damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="rear.damper_v3" valueReference="1111" description="Elongation rate (extension positive) of point 3 of the rear damper curve (used when rear.damper_points &gt;= 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="rear.damper_f3" valueReference="1112" description="Damper force (tension positive) at point 3 of the rear damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="rear.damper_v4" valueReference="1113" description="Elongation rate (extension positive) of point 4 of the rear damper curve (used when rear.damper_points &gt;= 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="rear.damper_f4" valueReference="1114" description="Damper force (tension positive) at point 4 of the rear damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="rear.damper_v5" valueReference="1115" description="Elongation rate (extension positive) of point 5 of the rear damper curve (used when rear.damper_points &gt;= 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="rear.damper_f5" valueReference="1116" description="Damper force (tension positive) at point 5 of the rear damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="rear.damper_v6" valueReference="1117" description="Elongation rate (extension positive) of point 6 of the rear damper curve (used when rear.damper_points &gt;= 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="rear.damper_f6" valueReference="1118" description="Damper force (tension positive) at point 6 of the rear damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="rear.damper_v7" valueReference="1119" description="Elongation rate (extension positive) of point 7 of the rear damper curve (used when rear.damper_points &gt;= 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="rear.damper_f7" valueReference="1120" description="Damper force (tension positive) at point 7 of the rear damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="rear.damper_v8" valueReference="1121" description="Elongation rate (extension positive) of point 8 of the rear damper curve (used when rear.damper_points &gt;= 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="rear.damper_f8" valueReference="1122" description="Damper force (tension positive) at point 8 of the rear damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="rear.damper_v9" valueReference="1123" description="Elongation rate (extension positive) of point 9 of the rear damper curve (used when rear.damper_points &gt;= 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="rear.damper_f9" valueReference="1124" description="Damper force (tension positive) at point 9 of the rear damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="rear.damper_v10" valueReference="1125" description="Elongation rate (extension positive) of point 10 of the rear damper curve (used when rear.damper_points &gt;= 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="rear.damper_f10" valueReference="1126" description="Damper force (tension positive) at point 10 of the rear damper curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="rear.spring_x1" valueReference="1127" description="Elongation from the static equilibrium (extension positive) of point 1 of the rear spring curve (used when rear.spring_points &gt;= 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="rear.spring_f1" valueReference="1128" description="Spring force over the static load (tension positive) at point 1 of the rear spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="rear.spring_x2" valueReference="1129" description="Elongation from the static equilibrium (extension positive) of point 2 of the rear spring curve (used when rear.spring_points &gt;= 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="rear.spring_f2" valueReference="1130" description="Spring force over the static load (tension positive) at point 2 of the rear spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="rear.spring_x3" valueReference="1131" description="Elongation from the static equilibrium (extension positive) of point 3 of the rear spring curve (used when rear.spring_points &gt;= 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="rear.spring_f3" valueReference="1132" description="Spring force over the static load (tension positive) at point 3 of the rear spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="rear.spring_x4" valueReference="1133" description="Elongation from the static equilibrium (extension positive) of point 4 of the rear spring curve (used when rear.spring_points &gt;= 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="rear.spring_f4" valueReference="1134" description="Spring force over the static load (tension positive) at point 4 of the rear spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="rear.spring_x5" valueReference="1135" description="Elongation from the static equilibrium (extension positive) of point 5 of the rear spring curve (used when rear.spring_points &gt;= 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="rear.spring_f5" valueReference="1136" description="Spring force over the static load (tension positive) at point 5 of the rear spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="rear.spring_x6" valueReference="1137" description="Elongation from the static equilibrium (extension positive) of point 6 of the rear spring curve (used when rear.spring_points &gt;= 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="rear.spring_f6" valueReference="1138" description="Spring force over the static load (tension positive) at point 6 of the rear spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="rear.spring_x7" valueReference="1139" description="Elongation from the static equilibrium (extension positive) of point 7 of the rear spring curve (used when rear.spring_points &gt;= 7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="rear.spring_f7" valueReference="1140" description="Spring force over the static load (tension positive) at point 7 of the rear spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="speed" valueReference="60" description="Forward speed, |speed| &lt;= 277 m/s; negative drives backwards (x decreases, the rear wheels lead); 0 on the built-in road from the start: a standing car; held constant within a communication step" causality="input" variability="continuous">
      <Real unit="m/s" min="-277" max="277" start="10"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="road.z_fr" valueReference="61" description="Road height under the front-right wheel (used when road.source = 0)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="road.z_fl" valueReference="62" description="Road height under the front-left wheel (used when road.source = 0)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="road.z_rr" valueReference="63" description="Road height under the rear-right wheel (used when road.source = 0)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="road.z_rl" valueReference="64" description="Road height under the rear-left wheel (used when road.source = 0)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="rear.spring_x8" valueReference="1141" description="Elongation from the static equilibrium (extension positive) of point 8 of the rear spring curve (used when rear.spring_points &gt;= 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="rear.spring_f8" valueReference="1142" description="Spring force over the static load (tension positive) at point 8 of the rear spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="rear.spring_x9" valueReference="1143" description="Elongation from the static equilibrium (extension positive) of point 9 of the rear spring curve (used when rear.spring_points &gt;= 9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="rear.spring_f9" valueReference="1144" description="Spring force over the static load (tension positive) at point 9 of the rear spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="rear.spring_x10" valueReference="1145" description="Elongation from the static equilibrium (extension positive) of point 10 of the rear spring curve (used when rear.spring_points &gt;= 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="rear.spring_f10" valueReference="1146" description="Spring force over the static load (tension positive) at point 10 of the rear spring curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-10000000" max="10000000" start="0"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="road.v_fr" valueReference="380" description="Rate of road.z_fr (road.source = 0) under Model Exchange, where a host cannot give input derivatives: the tire damping&apos;s road rate in tire_fr.force and wheel_fr.road_v (the states need none); ignored under Co-Simulation, which takes the input derivative of road.z_fr" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="road.v_fl" valueReference="381" description="Rate of road.z_fl under Model Exchange (road.source = 0); ignored under Co-Simulation" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="road.v_rr" valueReference="382" description="Rate of road.z_rr under Model Exchange (road.source = 0); ignored under Co-Simulation" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="road.v_rl" valueReference="383" description="Rate of road.z_rl under Model Exchange (road.source = 0); ignored under Co-Simulation" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="seat_mount.f_z" valueReference="70" description="Force of the external seat on the body at the seat mount point, positive up (seat.coupling = 1)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="wheel_fr.f_z" valueReference="71" description="Total vertical tire force on the front-right wheel, positive up; the static load tire_fr.f_static is subtracted (tire.coupling = 1). Start: the default vehicle&apos;s static load; until set, the FMU uses tire_fr.f_static of the parameters set" causality="input" variability="continuous">
      <Real unit="N" start="10215.190084"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="wheel_fl.f_z" valueReference="72" description="Total vertical tire force on the front-left wheel (tire.coupling = 1); until set, tire_fl.f_static" causality="input" variability="continuous">
      <Real unit="N" start="10515.012343"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="wheel_rr.f_z" valueReference="73" description="Total vertical tire force on the rear-right wheel (tire.coupling = 1); until set, tire_rr.f_static" causality="input" variability="continuous">
      <Real unit="N" start="8054.598866"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="wheel_rl.f_z" valueReference="74" description="Total vertical tire force on the rear-left wheel (tire.coupling = 1); until set, tire_rl.f_static" causality="input" variability="continuous">
      <Real unit="N" start="8245.109107"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="seat.z" valueReference="100" description="Seat vertical displacement (q1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="seat.v" valueReference="101" description="Seat vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="seat.a" valueReference="102" description="Seat vertical acceleration (unweighted)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="body.z" valueReference="103" description="Body (CG) vertical displacement (q2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="body.v" valueReference="104" description="Body vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="body.a" valueReference="105" description="Body vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="body.pitch" valueReference="106" description="Body pitch angle (q3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="body.pitch_rate" valueReference="107" description="Body pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="body.pitch_acc" valueReference="108" description="Body pitch acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="body.roll" valueReference="109" description="Body roll angle (q4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="body.roll_rate" valueReference="110" description="Body roll rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="body.roll_acc" valueReference="111" description="Body roll acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="wheel_fr.z" valueReference="112" description="Front-right wheel vertical displacement (q5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="wheel_fl.z" valueReference="113" description="Front-left wheel vertical displacement (q6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="wheel_rr.z" valueReference="114" description="Rear-right wheel vertical displacement (q7)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="wheel_rl.z" valueReference="115" description="Rear-left wheel vertical displacement (q8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="wheel_fr.road_z" valueReference="116" description="Road height applied under the front-right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="wheel_fl.road_z" valueReference="117" description="Road height applied under the front-left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="wheel_rr.road_z" valueReference="118" description="Road height applied under the rear-right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="wheel_rl.road_z" valueReference="119" description="Road height applied under the rear-left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="suspension_fr.deflection" valueReference="120" description="Front-right suspension deflection" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="suspension_fl.deflection" valueReference="121" description="Front-left suspension deflection" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="suspension_rr.deflection" valueReference="122" description="Rear-right suspension deflection" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="suspension_rl.deflection" valueReference="123" description="Rear-left suspension deflection" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="tire_fr.force" valueReference="124" description="Front-right dynamic tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="tire_fl.force" valueReference="125" description="Front-left dynamic tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="tire_rr.force" valueReference="126" description="Rear-right dynamic tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="tire_rl.force" valueReference="127" description="Rear-left dynamic tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="comfort.a_w" valueReference="128" description="Wk-weighted seat acceleration now (ISO 2631-1); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="comfort.aw" valueReference="129" description="r.m.s. of the weighted seat acceleration since the start (ISO 2631-1 eq. 1); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="comfort.mtvv" valueReference="130" description="Maximum transient vibration value, 1 s running r.m.s. (ISO 2631-1 eq. 3); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="comfort.vdv" valueReference="131" description="Vibration dose value since the start (ISO 2631-1 eq. 5); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="comfort.crest_factor" valueReference="132" description="Crest factor max|a_w| / aw (ISO 2631-1 6.2.1); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="comfort.A8" valueReference="133" description="Daily exposure A(8) = aw sqrt(T / 8 h), T = exposure.duration (2002/44/EC); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="comfort.aren" valueReference="134" description="Normalised exposure aren (NHO-09), T = exposure.duration; 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="comfort.vdvr" valueReference="135" description="Resulting vibration dose value VDVR (NHO-09), T = exposure.duration; 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="seat_mount.z" valueReference="136" description="Seat mount point on the body: vertical displacement (the external seat&apos;s base)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="seat_mount.v_z" valueReference="137" description="Seat mount point vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="seat_mount.a_z" valueReference="138" description="Seat mount point vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="wheel_fr.v_z" valueReference="139" description="Front-right wheel hub vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="wheel_fl.v_z" valueReference="140" description="Front-left wheel hub vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="wheel_rr.v_z" valueReference="141" description="Rear-right wheel hub vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="wheel_rl.v_z" valueReference="142" description="Rear-left wheel hub vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="wheel_fr.road_v" valueReference="143" description="Road rate under the front-right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="wheel_fl.road_v" valueReference="144" description="Road rate under the front-left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="wheel_rr.road_v" valueReference="145" description="Road rate under the rear-right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="wheel_rl.road_v" valueReference="146" description="Road rate under the rear-left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="tire.lift_off_time" valueReference="147" description="Total time with any total tire force (tire_*.f_static + tire_*.force) below zero since the start, in internal steps: the linear tire pulls the wheel to the road, outside its range (use Tire.fmu with tire.lift_off = 1); fmi2Warning when it first happens" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="tire.min_force" valueReference="148" description="Smallest total tire force tire_*.f_static + tire_*.force of any wheel since the start; below zero the linear tire model is outside its range" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="tire.lift_off_count" valueReference="510" description="Wheel lift-off events since the start, summed over the four wheels: a total tire force tire_*.f_static + tire_*.force going below zero" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="seat.a_x" valueReference="150" description="Seat-surface fore-and-aft acceleration in the seat&apos;s axes, seat.h * body.pitch_acc - g * body.pitch (pitch lever and gravity along the tilted x axis; unweighted; the seat is rigid horizontally, so it is also the mount&apos;s: the base input of an external seat model)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="seat.a_y" valueReference="151" description="Seat-surface lateral acceleration in the seat&apos;s axes, -seat.h * body.roll_acc + g * body.roll (roll lever and gravity along the tilted y axis; unweighted; also the mount&apos;s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="comfort_x.aw" valueReference="152" description="r.m.s. of the Wd-weighted seat fore-and-aft acceleration seat.a_x times kx = 1.4 since the start (ISO 2631-1 eq. 1, 7.2.3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="comfort_x.mtvv" valueReference="153" description="MTVV of the seat fore-and-aft axis, 1 s running r.m.s. (Wd, 1.4; ISO 2631-1 eq. 3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="comfort_x.vdv" valueReference="154" description="Vibration dose value of the seat fore-and-aft axis since the start (Wd, 1.4; ISO 2631-1 eq. 5); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="comfort_x.crest_factor" valueReference="155" description="Crest factor of the seat fore-and-aft axis (Wd; ISO 2631-1 6.2.1); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="comfort_x.A8" valueReference="156" description="A(8) of the seat fore-and-aft axis, 1.4 awx sqrt(T / 8 h), T = exposure.duration (2002/44/EC); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="comfort_y.aw" valueReference="157" description="r.m.s. of the Wd-weighted seat lateral acceleration seat.a_y times ky = 1.4 since the start (ISO 2631-1 eq. 1, 7.2.3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="comfort_y.mtvv" valueReference="158" description="MTVV of the seat lateral axis, 1 s running r.m.s. (Wd, 1.4; ISO 2631-1 eq. 3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="comfort_y.vdv" valueReference="159" description="Vibration dose value of the seat lateral axis since the start (Wd, 1.4; ISO 2631-1 eq. 5); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="comfort_y.crest_factor" valueReference="160" description="Crest factor of the seat lateral axis (Wd; ISO 2631-1 6.2.1); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="comfort_y.A8" valueReference="161" description="A(8) of the seat lateral axis, 1.4 awy sqrt(T / 8 h), T = exposure.duration (2002/44/EC); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="comfort.vector_sum" valueReference="162" description="ISO 2631-1 vector sum sqrt((1.4 awx)^2 + (1.4 awy)^2 + awz^2) for health (6.5, 7.2.3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="comfort.A8_highest" valueReference="163" description="Directive 2002/44/EC A(8): the highest of the three axes&apos; A(8) (1.4 awx, 1.4 awy, awz; Annex part B point 1); comfort.A8 is the z axis alone; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="comfort.A8_axis" valueReference="164" description="The axis of comfort.A8_highest: 1 x, 2 y, 3 z (0 when not measured); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="comfort.vdv_highest" valueReference="165" description="Directive 2002/44/EC daily VDV: the highest of the three axes&apos; VDV extrapolated to exposure.duration; comfort.vdvr is the z axis alone; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="comfort.vdv_axis" valueReference="166" description="The axis of comfort.vdv_highest: 1 x, 2 y, 3 z (0 when not measured); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="comfort.aren_resultant" valueReference="167" description="NHO-09 aren of the resultant sqrt((1.4 awx)^2 + (1.4 awy)^2 + awz^2), T = exposure.duration; comfort.aren is the z axis alone, as in the paper; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="comfort.vdvr_resultant" valueReference="168" description="NHO-09 VDVR of the three axes, ((1.4 VDVx)^4 + (1.4 VDVy)^4 + VDVz^4)^(1/4) extrapolated to exposure.duration; comfort.vdvr is the z axis alone; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="comfort.point_vibration_total" valueReference="169" description="ISO 2631-1 8.2 point vibration total value at the seat surface for comfort: sqrt(awx^2 + awy^2 + awz^2 + (0.63 aw_roll)^2 + (0.4 aw_pitch)^2), translational factors 1, no yaw in the model; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="comfort.aw_roll" valueReference="170" description="r.m.s. of the We-weighted body roll acceleration since the start (ISO 2631-1 Table A.2), the seat&apos;s rx; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="comfort.aw_pitch" valueReference="171" description="r.m.s. of the We-weighted body pitch acceleration since the start, the seat&apos;s ry; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="trade_offs.valid" valueReference="180" description="1 when the seat designer&apos;s trade-offs (trade_offs.*, suspension_*.deflection_rms/_peak, tire_*.dynamic_load_ratio) hold a measurement, 0 when they are not measured (seat.trade_offs = 0, seat.coupling = 1) or before the first step: then they read 0, which is not a figure" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="trade_offs.seat_value" valueReference="181" description="SEAT value 100 trade_offs.aw_seat / trade_offs.aw_floor in percent (ISO 10326-1 seat effective amplitude transmissibility, Wk): below 100 the seat isolates; 0 also while the floor has not moved (trade_offs.aw_floor = 0, e.g. a standing car: no SEAT value); 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="trade_offs.aw_seat" valueReference="182" description="Wk-weighted r.m.s. seat-surface acceleration over the trade-offs&apos; samples (ISO 2631-1 Table 3); 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="trade_offs.aw_floor" valueReference="183" description="Wk-weighted r.m.s. floor acceleration at the seat mount (the SEAT value&apos;s denominator); 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="trade_offs.seat_travel_rms" valueReference="184" description="r.m.s. of the seat&apos;s travel relative to its mount, seat.z - seat_mount.z; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="trade_offs.seat_travel_peak" valueReference="185" description="Largest |seat.z - seat_mount.z|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="trade_offs.beyond_end_stop" valueReference="186" description="Share of the samples (0..1) with |seat.z - seat_mount.z| above seat.end_stop_gap; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="suspension_fr.deflection_rms" valueReference="187" description="Front-right suspension working space: r.m.s. of suspension_fr.deflection; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="suspension_fl.deflection_rms" valueReference="188" description="Front-left suspension working space: r.m.s. of suspension_fl.deflection; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="suspension_rr.deflection_rms" valueReference="189" description="Rear-right suspension working space: r.m.s. of suspension_rr.deflection; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="suspension_rl.deflection_rms" valueReference="190" description="Rear-left suspension working space: r.m.s. of suspension_rl.deflection; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="suspension_fr.deflection_peak" valueReference="191" description="Front-right suspension working space: largest |suspension_fr.deflection|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="suspension_fl.deflection_peak" valueReference="192" description="Front-left suspension working space: largest |suspension_fl.deflection|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="suspension_rr.deflection_peak" valueReference="193" description="Rear-right suspension working space: largest |suspension_rr.deflection|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="suspension_rl.deflection_peak" valueReference="194" description="Rear-left suspension working space: largest |suspension_rl.deflection|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="tire_fr.dynamic_load_ratio" valueReference="195" description="Front-right dynamic load coefficient: r.m.s. of tire_fr.force over the static load tire_fr.f_static; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="tire_fl.dynamic_load_ratio" valueReference="196" description="Front-left dynamic load coefficient: r.m.s. of tire_fl.force over the static load tire_fl.f_static; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="tire_rr.dynamic_load_ratio" valueReference="197" description="Rear-right dynamic load coefficient: r.m.s. of tire_rr.force over the static load tire_rr.f_static; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="tire_rl.dynamic_load_ratio" valueReference="198" description="Rear-left dynamic load coefficient: r.m.s. of tire_rl.force over the static load tire_rl.f_static; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="modal.f1" valueReference="200" description="Undamped natural frequency 1 (lowest) for the parameters set" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="modal.f2" valueReference="201" description="Undamped natural frequency 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="modal.f3" valueReference="202" description="Undamped natural frequency 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="modal.f4" valueReference="203" description="Undamped natural frequency 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="modal.f5" valueReference="204" description="Undamped natural frequency 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="modal.f6" valueReference="205" description="Undamped natural frequency 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="modal.f7" valueReference="206" description="Undamped natural frequency 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="modal.f8" valueReference="207" description="Undamped natural frequency 8 (highest)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="solver.cfd_max_step" valueReference="210" description="Stability limit of central differences (paper eq. 8, damping included) for the equations integrated: without the springs of an external seat or tires when coupled" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="tire_fr.f_static" valueReference="220" description="Static front-right tire load from the weight distribution (the Tire preload)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="tire_fl.f_static" valueReference="221" description="Static front-left tire load" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="tire_rr.f_static" valueReference="222" description="Static rear-right tire load" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="tire_rl.f_static" valueReference="223" description="Static rear-left tire load" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="expected.valid" valueReference="230" description="1 when the expected.* values below hold: the stationary (spectral) method of the linear car on the built-in ISO 8608 road (road.source = 1, seat.coupling = tire.coupling = 0) at the speed at initialization, |speed| &gt;= 0.01 m/s, every mode damped; else 0, the expected.* values are 0 and the reason is logged at OK. Computed at the first read (about 1 ms), never per step" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="expected.aw" valueReference="231" description="Expected Wk-weighted r.m.s. of the seat&apos;s z over all road realisations (ISO 2631-1 eq. 1, kz = 1; exposure --method spectral): valid for the built-in road and the linear car only (no lift-off, no end stops), see expected.valid" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="expected.awx" valueReference="232" description="Expected 1.4 x Wd-weighted r.m.s. of the seat&apos;s fore-and-aft acceleration (ISO 2631-1 7.2.3), the rigid seat seat.h above the CG; valid for the built-in road and the linear car only, see expected.valid" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="expected.awy" valueReference="233" description="Expected 1.4 x Wd-weighted r.m.s. of the seat&apos;s lateral acceleration (ISO 2631-1 7.2.3); valid for the built-in road and the linear car only, see expected.valid" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="expected.A8_highest" valueReference="234" description="Directive 2002/44/EC A(8) of an 8 h day of this drive: the highest of expected.aw, expected.awx, expected.awy (Annex part B point 1); valid for the built-in road and the linear car only, see expected.valid" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="expected.aren_resultant" valueReference="235" description="NHO-09 aren of an 8 h day of this drive, the resultant of the three axes sqrt(expected.aw^2 + expected.awx^2 + expected.awy^2); valid for the built-in road and the linear car only, see expected.valid" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="expected.aren" valueReference="236" description="NHO-09 aren of an 8 h day of this drive from the z axis alone, as the paper; valid for the built-in road and the linear car only, see expected.valid" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="state.seat.z" valueReference="300" description="Model Exchange state: Seat displacement q1" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="state.body.z" valueReference="301" description="Model Exchange state: Body displacement q2" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="state.body.pitch" valueReference="302" description="Model Exchange state: Body pitch q3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="state.body.roll" valueReference="303" description="Model Exchange state: Body roll q4" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="state.wheel_fr.z" valueReference="304" description="Model Exchange state: Front-right wheel displacement q5" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="state.wheel_fl.z" valueReference="305" description="Model Exchange state: Front-left wheel displacement q6" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="state.wheel_rr.z" valueReference="306" description="Model Exchange state: Rear-right wheel displacement q7" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="state.wheel_rl.z" valueReference="307" description="Model Exchange state: Rear-left wheel displacement q8" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="state.seat.v" valueReference="308" description="Model Exchange state: Seat velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="state.body.v" valueReference="309" description="Model Exchange state: Body velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="state.body.pitch_rate" valueReference="310" description="Model Exchange state: Body pitch rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="state.body.roll_rate" valueReference="311" description="Model Exchange state: Body roll rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="state.wheel_fr.v_shifted" valueReference="312" description="Model Exchange state: Front-right wheel velocity minus (c_tire / m_wheel) times the road height under it (the paper eq. 10 state q&apos; - M^-1 Cr zr)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="state.wheel_fl.v_shifted" valueReference="313" description="Model Exchange state: Front-left wheel velocity minus (c_tire / m_wheel) times the road height under it (the paper eq. 10 state q&apos; - M^-1 Cr zr)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="state.wheel_rr.v_shifted" valueReference="314" description="Model Exchange state: Rear-right wheel velocity minus (c_tire / m_wheel) times the road height under it (the paper eq. 10 state q&apos; - M^-1 Cr zr)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="state.wheel_rl.v_shifted" valueReference="315" description="Model Exchange state: Rear-left wheel velocity minus (c_tire / m_wheel) times the road height under it (the paper eq. 10 state q&apos; - M^-1 Cr zr)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="state.distance" valueReference="316" description="Model Exchange state: Distance travelled by the front axle; the built-in road is evaluated at it (rear axle: minus the wheelbase)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="state.wk[1]" valueReference="317" description="Model Exchange state: ISO 2631-1 Wk filter state 1 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="state.wk[2]" valueReference="318" description="Model Exchange state: ISO 2631-1 Wk filter state 2 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="state.wk[3]" valueReference="319" description="Model Exchange state: ISO 2631-1 Wk filter state 3 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="state.wk[4]" valueReference="320" description="Model Exchange state: ISO 2631-1 Wk filter state 4 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="state.wk[5]" valueReference="321" description="Model Exchange state: ISO 2631-1 Wk filter state 5 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="state.wk[6]" valueReference="322" description="Model Exchange state: ISO 2631-1 Wk filter state 6 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="state.wk[7]" valueReference="323" description="Model Exchange state: ISO 2631-1 Wk filter state 7 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="state.wk[8]" valueReference="324" description="Model Exchange state: ISO 2631-1 Wk filter state 8 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="state.aw2_integral" valueReference="325" description="Model Exchange state: Integral of the squared Wk-weighted seat acceleration (comfort.aw = sqrt(it / T))" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="state.aw4_integral" valueReference="326" description="Model Exchange state: Integral of the fourth power of the Wk-weighted seat acceleration (comfort.vdv = its fourth root)" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="der(state.seat.z)" valueReference="340" description="Time derivative of state.seat.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="315"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="der(state.body.z)" valueReference="341" description="Time derivative of state.body.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="316"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="der(state.body.pitch)" valueReference="342" description="Time derivative of state.body.pitch" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="317"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="der(state.body.roll)" valueReference="343" description="Time derivative of state.body.roll" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="318"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="der(state.wheel_fr.z)" valueReference="344" description="Time derivative of state.wheel_fr.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="319"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="der(state.wheel_fl.z)" valueReference="345" description="Time derivative of state.wheel_fl.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="320"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="der(state.wheel_rr.z)" valueReference="346" description="Time derivative of state.wheel_rr.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="321"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="der(state.wheel_rl.z)" valueReference="347" description="Time derivative of state.wheel_rl.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="322"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="der(state.seat.v)" valueReference="348" description="Time derivative of state.seat.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="323"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="der(state.body.v)" valueReference="349" description="Time derivative of state.body.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="324"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="der(state.body.pitch_rate)" valueReference="350" description="Time derivative of state.body.pitch_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="325"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="der(state.body.roll_rate)" valueReference="351" description="Time derivative of state.body.roll_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="326"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="der(state.wheel_fr.v_shifted)" valueReference="352" description="Time derivative of state.wheel_fr.v_shifted" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="327"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="der(state.wheel_fl.v_shifted)" valueReference="353" description="Time derivative of state.wheel_fl.v_shifted" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="328"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="der(state.wheel_rr.v_shifted)" valueReference="354" description="Time derivative of state.wheel_rr.v_shifted" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="329"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="der(state.wheel_rl.v_shifted)" valueReference="355" description="Time derivative of state.wheel_rl.v_shifted" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="330"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="der(state.distance)" valueReference="356" description="Time derivative of state.distance" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="331"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="der(state.wk[1])" valueReference="357" description="Time derivative of state.wk[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="332"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="der(state.wk[2])" valueReference="358" description="Time derivative of state.wk[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="333"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="der(state.wk[3])" valueReference="359" description="Time derivative of state.wk[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="334"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="der(state.wk[4])" valueReference="360" description="Time derivative of state.wk[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="335"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="der(state.wk[5])" valueReference="361" description="Time derivative of state.wk[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="336"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="der(state.wk[6])" valueReference="362" description="Time derivative of state.wk[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="337"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="der(state.wk[7])" valueReference="363" description="Time derivative of state.wk[7]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="338"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="der(state.wk[8])" valueReference="364" description="Time derivative of state.wk[8]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="339"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="der(state.aw2_integral)" valueReference="365" description="Time derivative of state.aw2_integral" causality="local" variability="continuous" initial="calculated">
      <Real derivative="340"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="der(state.aw4_integral)" valueReference="366" description="Time derivative of state.aw4_integral" causality="local" variability="continuous" initial="calculated">
      <Real derivative="341"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="state.wd_x[1]" valueReference="600" description="Model Exchange state: ISO 2631-1 Wd filter state 1 of seat.a_x relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="state.wd_x[2]" valueReference="601" description="Model Exchange state: ISO 2631-1 Wd filter state 2 of seat.a_x relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="state.wd_x[3]" valueReference="602" description="Model Exchange state: ISO 2631-1 Wd filter state 3 of seat.a_x relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="state.wd_x[4]" valueReference="603" description="Model Exchange state: ISO 2631-1 Wd filter state 4 of seat.a_x relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="state.wd_x[5]" valueReference="604" description="Model Exchange state: ISO 2631-1 Wd filter state 5 of seat.a_x relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="state.wd_x[6]" valueReference="605" description="Model Exchange state: ISO 2631-1 Wd filter state 6 of seat.a_x relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="state.aw2_integral_x" valueReference="606" description="Model Exchange state: Integral of the squared Wd-weighted seat x acceleration times 1.4 (comfort_x.aw = sqrt(it / T); 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="state.aw4_integral_x" valueReference="607" description="Model Exchange state: Integral of the fourth power of the Wd-weighted seat x acceleration times 1.4 (comfort_x.vdv = its fourth root; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="state.wd_y[1]" valueReference="608" description="Model Exchange state: ISO 2631-1 Wd filter state 1 of seat.a_y relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="state.wd_y[2]" valueReference="609" description="Model Exchange state: ISO 2631-1 Wd filter state 2 of seat.a_y relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="state.wd_y[3]" valueReference="610" description="Model Exchange state: ISO 2631-1 Wd filter state 3 of seat.a_y relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="state.wd_y[4]" valueReference="611" description="Model Exchange state: ISO 2631-1 Wd filter state 4 of seat.a_y relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="state.wd_y[5]" valueReference="612" description="Model Exchange state: ISO 2631-1 Wd filter state 5 of seat.a_y relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="state.wd_y[6]" valueReference="613" description="Model Exchange state: ISO 2631-1 Wd filter state 6 of seat.a_y relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="state.aw2_integral_y" valueReference="614" description="Model Exchange state: Integral of the squared Wd-weighted seat y acceleration times 1.4 (comfort_y.aw = sqrt(it / T); 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="state.aw4_integral_y" valueReference="615" description="Model Exchange state: Integral of the fourth power of the Wd-weighted seat y acceleration times 1.4 (comfort_y.vdv = its fourth root; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="state.we_roll[1]" valueReference="616" description="Model Exchange state: ISO 2631-1 We filter state 1 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="state.we_roll[2]" valueReference="617" description="Model Exchange state: ISO 2631-1 We filter state 2 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="state.we_roll[3]" valueReference="618" description="Model Exchange state: ISO 2631-1 We filter state 3 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="state.we_roll[4]" valueReference="619" description="Model Exchange state: ISO 2631-1 We filter state 4 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="state.we_roll[5]" valueReference="620" description="Model Exchange state: ISO 2631-1 We filter state 5 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="state.we_roll[6]" valueReference="621" description="Model Exchange state: ISO 2631-1 We filter state 6 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="state.aw2_integral_roll" valueReference="622" description="Model Exchange state: Integral of the squared We-weighted body roll acceleration (comfort.aw_roll = sqrt(it / T); 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="state.aw4_integral_roll" valueReference="623" description="Model Exchange state: Integral of the fourth power of the We-weighted body roll acceleration (0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="state.we_pitch[1]" valueReference="624" description="Model Exchange state: ISO 2631-1 We filter state 1 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="state.we_pitch[2]" valueReference="625" description="Model Exchange state: ISO 2631-1 We filter state 2 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="state.we_pitch[3]" valueReference="626" description="Model Exchange state: ISO 2631-1 We filter state 3 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="state.we_pitch[4]" valueReference="627" description="Model Exchange state: ISO 2631-1 We filter state 4 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="state.we_pitch[5]" valueReference="628" description="Model Exchange state: ISO 2631-1 We filter state 5 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="state.we_pitch[6]" valueReference="629" description="Model Exchange state: ISO 2631-1 We filter state 6 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="state.aw2_integral_pitch" valueReference="630" description="Model Exchange state: Integral of the squared We-weighted body pitch acceleration (comfort.aw_pitch = sqrt(it / T); 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="state.aw4_integral_pitch" valueReference="631" description="Model Exchange state: Integral of the fourth power of the We-weighted body pitch acceleration (0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="der(state.wd_x[1])" valueReference="640" description="Time derivative of state.wd_x[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="369"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="der(state.wd_x[2])" valueReference="641" description="Time derivative of state.wd_x[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="370"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="der(state.wd_x[3])" valueReference="642" description="Time derivative of state.wd_x[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="371"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="der(state.wd_x[4])" valueReference="643" description="Time derivative of state.wd_x[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="372"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="der(state.wd_x[5])" valueReference="644" description="Time derivative of state.wd_x[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="373"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="der(state.wd_x[6])" valueReference="645" description="Time derivative of state.wd_x[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="374"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="der(state.aw2_integral_x)" valueReference="646" description="Time derivative of state.aw2_integral_x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="375"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="der(state.aw4_integral_x)" valueReference="647" description="Time derivative of state.aw4_integral_x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="376"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="der(state.wd_y[1])" valueReference="648" description="Time derivative of state.wd_y[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="377"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="der(state.wd_y[2])" valueReference="649" description="Time derivative of state.wd_y[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="378"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="der(state.wd_y[3])" valueReference="650" description="Time derivative of state.wd_y[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="379"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="der(state.wd_y[4])" valueReference="651" description="Time derivative of state.wd_y[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="380"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="der(state.wd_y[5])" valueReference="652" description="Time derivative of state.wd_y[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="381"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="der(state.wd_y[6])" valueReference="653" description="Time derivative of state.wd_y[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="382"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="der(state.aw2_integral_y)" valueReference="654" description="Time derivative of state.aw2_integral_y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="383"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="der(state.aw4_integral_y)" valueReference="655" description="Time derivative of state.aw4_integral_y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="384"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="der(state.we_roll[1])" valueReference="656" description="Time derivative of state.we_roll[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="385"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="der(state.we_roll[2])" valueReference="657" description="Time derivative of state.we_roll[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="386"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="der(state.we_roll[3])" valueReference="658" description="Time derivative of state.we_roll[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="387"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="der(state.we_roll[4])" valueReference="659" description="Time derivative of state.we_roll[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="388"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="der(state.we_roll[5])" valueReference="660" description="Time derivative of state.we_roll[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="389"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="der(state.we_roll[6])" valueReference="661" description="Time derivative of state.we_roll[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="390"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="der(state.aw2_integral_roll)" valueReference="662" description="Time derivative of state.aw2_integral_roll" causality="local" variability="continuous" initial="calculated">
      <Real derivative="391"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="der(state.aw4_integral_roll)" valueReference="663" description="Time derivative of state.aw4_integral_roll" causality="local" variability="continuous" initial="calculated">
      <Real derivative="392"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="der(state.we_pitch[1])" valueReference="664" description="Time derivative of state.we_pitch[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="393"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="der(state.we_pitch[2])" valueReference="665" description="Time derivative of state.we_pitch[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="394"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="der(state.we_pitch[3])" valueReference="666" description="Time derivative of state.we_pitch[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="395"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="der(state.we_pitch[4])" valueReference="667" description="Time derivative of state.we_pitch[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="396"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="der(state.we_pitch[5])" valueReference="668" description="Time derivative of state.we_pitch[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="397"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="der(state.we_pitch[6])" valueReference="669" description="Time derivative of state.we_pitch[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="398"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="der(state.aw2_integral_pitch)" valueReference="670" description="Time derivative of state.aw2_integral_pitch" causality="local" variability="continuous" initial="calculated">
      <Real derivative="399"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="der(state.aw4_integral_pitch)" valueReference="671" description="Time derivative of state.aw4_integral_pitch" causality="local" variability="continuous" initial="calculated">
      <Real derivative="400"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="204" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="205" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="206" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="207" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="208" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="209" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="210" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="211" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="212" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="213" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="214" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="215" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="216" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="217" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="218" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="219" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="220" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="221" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="222" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="223" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="224" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="225" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="226" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="227" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="228" dependencies="184 185 186 187 188 195 196 197 198 200 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="229" dependencies="184 185 186 187 188 195 196 197 198 201 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="230" dependencies="184 185 186 187 188 195 196 197 198 202 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="231" dependencies="184 185 186 187 188 195 196 197 198 203 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="232" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="233" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="234" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="235" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="236" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="237" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="238" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="239" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="240" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="241" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="242" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="243" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="244" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="245" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="246" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="247" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="248" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="249" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="250" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="251" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="252" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="253" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="254" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="255" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="256" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="257" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="258" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="259" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="260" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="261" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="262" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="263" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="264" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="265" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="266" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="267" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="268" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="269" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="270" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="271" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="272" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="273" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="274" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="275" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="276" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="277" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="278" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="279" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="280" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="281" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="282" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="283" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="284" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="285" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="286" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="287" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="288" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="289" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="290" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="291" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="292" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="293" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
      <Unknown index="294" dependencies="184 185 186 187 188 195 196 197 198 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400"/>
    </Outputs>
    <Derivatives>
      <Unknown index="342" dependencies="323"/>
      <Unknown index="343" dependencies="324"/>
      <Unknown index="344" dependencies="325"/>
      <Unknown index="345" dependencies="326"/>
      <Unknown index="346" dependencies="327 331 185"/>
      <Unknown index="347" dependencies="328 331 186"/>
      <Unknown index="348" dependencies="329 331 187"/>
      <Unknown index="349" dependencies="330 331 188"/>
      <Unknown index="350" dependencies="315 316 317 318 323 324 325 326"/>
      <Unknown index="351" dependencies="315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 185 186 187 188"/>
      <Unknown index="352" dependencies="315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 185 186 187 188"/>
      <Unknown index="353" dependencies="315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 185 186 187 188"/>
      <Unknown index="354" dependencies="316 317 318 319 324 325 326 327 331 185"/>
      <Unknown index="355" dependencies="316 317 318 320 324 325 326 328 331 186"/>
      <Unknown index="356" dependencies="316 317 318 321 324 325 326 329 331 187"/>
      <Unknown index="357" dependencies="316 317 318 322 324 325 326 330 331 188"/>
      <Unknown index="358" dependencies="184"/>
      <Unknown index="359" dependencies="333"/>
      <Unknown index="360" dependencies="315 316 317 318 323 324 325 326 332 333"/>
      <Unknown index="361" dependencies="335"/>
      <Unknown index="362" dependencies="315 316 317 318 323 324 325 326 332 333 334 335"/>
      <Unknown index="363" dependencies="337"/>
      <Unknown index="364" dependencies="334 336 337"/>
      <Unknown index="365" dependencies="339"/>
      <Unknown index="366" dependencies="336 337 338 339"/>
      <Unknown index="367" dependencies="336 337 338 339"/>
      <Unknown index="368" dependencies="336 337 338 339"/>
      <Unknown index="401" dependencies="370"/>
      <Unknown index="402" dependencies="315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 369 370 185 186 187 188"/>
      <Unknown index="403" dependencies="372"/>
      <Unknown index="404" dependencies="315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 369 370 371 372 185 186 187 188"/>
      <Unknown index="405" dependencies="374"/>
      <Unknown index="406" dependencies="371 373 374"/>
      <Unknown index="407" dependencies="373 374"/>
      <Unknown index="408" dependencies="373 374"/>
      <Unknown index="409" dependencies="378"/>
      <Unknown index="410" dependencies="315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 377 378 185 186 187 188"/>
      <Unknown index="411" dependencies="380"/>
      <Unknown index="412" dependencies="315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 377 378 379 380 185 186 187 188"/>
      <Unknown index="413" dependencies="382"/>
      <Unknown index="414" dependencies="379 381 382"/>
      <Unknown index="415" dependencies="381 382"/>
      <Unknown index="416" dependencies="381 382"/>
      <Unknown index="417" dependencies="386"/>
      <Unknown index="418" dependencies="315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 385 386 185 186 187 188"/>
      <Unknown index="419" dependencies="388"/>
      <Unknown index="420" dependencies="315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 385 386 387 388 185 186 187 188"/>
      <Unknown index="421" dependencies="390"/>
      <Unknown index="422" dependencies="387 389 390"/>
      <Unknown index="423" dependencies="389 390"/>
      <Unknown index="424" dependencies="389 390"/>
      <Unknown index="425" dependencies="394"/>
      <Unknown index="426" dependencies="315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 393 394 185 186 187 188"/>
      <Unknown index="427" dependencies="396"/>
      <Unknown index="428" dependencies="315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 393 394 395 396 185 186 187 188"/>
      <Unknown index="429" dependencies="398"/>
      <Unknown index="430" dependencies="395 397 398"/>
      <Unknown index="431" dependencies="397 398"/>
      <Unknown index="432" dependencies="397 398"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 199 200 201 202 203"/>
      <Unknown index="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 199 200 201 202 203"/>
      <Unknown index="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 199 200 201 202 203"/>
      <Unknown index="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 199 200 201 202 203"/>
      <Unknown index="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="217" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="219" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="221" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="222" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="223" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="224" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="225" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="226" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="227" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="228" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 200"/>
      <Unknown index="229" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 201"/>
      <Unknown index="230" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 202"/>
      <Unknown index="231" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 203"/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 185 186 187 188 189 190 191 192 193 194"/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 199 200 201 202 203"/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 189 190 191 192 193 194"/>
      <Unknown index="248" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 189 190 191 192 193 194"/>
      <Unknown index="249" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 189 190 191 192 193 194"/>
      <Unknown index="250" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 189 190 191 192 193 194"/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 199 200 201 202 203"/>
      <Unknown index="253" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 199 200 201 202 203"/>
      <Unknown index="254" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 199 200 201 202 203"/>
      <Unknown index="255" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 199 200 201 202 203"/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 189 190 191 192 193 194"/>
      <Unknown index="296" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 189 190 191 192 193 194"/>
      <Unknown index="297" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 189 190 191 192 193 194"/>
      <Unknown index="298" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 189 190 191 192 193 194"/>
      <Unknown index="299" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 189 190 191 192 193 194"/>
      <Unknown index="300" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 189 190 191 192 193 194"/>
      <Unknown index="301" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 189 190 191 192 193 194"/>
      <Unknown index="302" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 189 190 191 192 193 194"/>
      <Unknown index="303" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 189 190 191 192 193 194 37 38"/>
      <Unknown index="304" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 189 190 191 192 193 194"/>
      <Unknown index="305" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 189 190 191 192 193 194"/>
      <Unknown index="306" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 189 190 191 192 193 194"/>
      <Unknown index="307" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 189 190 191 192 193 194"/>
      <Unknown index="308" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 189 190 191 192 193 194"/>
      <Unknown index="309" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 189 190 191 192 193 194"/>
      <Unknown index="310" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 189 190 191 192 193 194"/>
      <Unknown index="311" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 189 190 191 192 193 194"/>
      <Unknown index="312" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 189 190 191 192 193 194"/>
      <Unknown index="313" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 189 190 191 192 193 194"/>
      <Unknown index="314" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 189 190 191 192 193 194"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
