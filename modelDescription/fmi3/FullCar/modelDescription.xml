<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FullCar" instantiationToken="{d9d4b624-06ca-f5fa-ba7d-09ed9ab8a16d}" description="8-DOF full-car ride model with driver&apos;s seat (Mondin et al., CILAMCE 2024): ISO 8608 road, ISO 2631-1 comfort" version="0.1.0" generationTool="fullcar (quick-xml)" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="FullCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="FullCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusError" description="Messages with status fmi3Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal"/>
    <Category name="logCalls" description="Every FMI function call"/>
    <Category name="logSolver" description="Integrator and step information"/>
    <Category name="logInfo" description="Information about the configuration at fmi3OK: what a coupling expects, inputs held or parameters unused in this interface"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" tolerance="0.000001" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="seat.m" valueReference="1" description="Mass of the driver&apos;s seat with its occupant (m1)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1" max="2000" start="100"/>
    <Float64 name="seat.k" valueReference="2" description="Seat stiffness (k1)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="1" max="1000000000" start="98935"/>
    <Float64 name="seat.c" valueReference="3" description="Seat damping (c1)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="10000000" start="615"/>
    <Float64 name="seat.x" valueReference="4" description="Longitudinal position of the seat ahead of the CG (ls)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-50" max="50" start="0.234"/>
    <Float64 name="seat.y" valueReference="5" description="Lateral position of the seat, positive to the left of the CG (bs)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-50" max="50" start="0.52"/>
    <Float64 name="body.m" valueReference="6" description="Sprung (body) mass (m2)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="10" max="1000000" start="3500"/>
    <Float64 name="body.I_pitch" valueReference="7" description="Body pitch moment of inertia (Ip)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.1" max="100000000" start="4140"/>
    <Float64 name="body.I_roll" valueReference="8" description="Body roll moment of inertia (Ir)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.1" max="100000000" start="700.7"/>
    <Float64 name="geometry.lf" valueReference="9" description="Distance from the CG forward to the front axle (lf)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="50" start="1.55"/>
    <Float64 name="geometry.lr" valueReference="10" description="Distance from the CG back to the rear axle (lr)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="50" start="1.98"/>
    <Float64 name="geometry.bl" valueReference="11" description="Lateral distance from the CG to the left wheels (bl)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="50" start="1.04"/>
    <Float64 name="geometry.br" valueReference="12" description="Lateral distance from the CG to the right wheels (br)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="50" start="1.04"/>
    <Float64 name="wheel.m" valueReference="13" description="Unsprung mass of each wheel (m3..m6)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.1" max="100000" start="44"/>
    <Float64 name="front.k_susp" valueReference="14" description="Front suspension stiffness (k2, k3)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="1" max="1000000000" start="96861"/>
    <Float64 name="front.c_susp" valueReference="15" description="Front suspension damping (c2, c3)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="10000000" start="2460"/>
    <Float64 name="rear.k_susp" valueReference="16" description="Rear suspension stiffness (k4, k5; printed &apos;front&apos; in Table 1)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="1" max="1000000000" start="52310"/>
    <Float64 name="rear.c_susp" valueReference="17" description="Rear suspension damping (c4, c5)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="10000000" start="2500"/>
    <Float64 name="front.k_tire" valueReference="18" description="Front tire stiffness (k6, k7)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="1" max="1000000000" start="200000"/>
    <Float64 name="front.c_tire" valueReference="19" description="Front tire damping (c6, c7)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="10000000" start="615"/>
    <Float64 name="rear.k_tire" valueReference="20" description="Rear tire stiffness (k8, k9)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="1" max="1000000000" start="200000"/>
    <Float64 name="rear.c_tire" valueReference="21" description="Rear tire damping (c8, c9)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="10000000" start="615"/>
    <Float64 name="seat.h" valueReference="22" description="Height of the seat surface above the body&apos;s CG (hs; not in the paper: docs/domain.md section 4a), the lever of pitch and roll in the seat&apos;s x and y accelerations" causality="parameter" variability="fixed" initial="exact" unit="m" min="-5" max="10" start="1"/>
    <Int32 name="solver" valueReference="501" description="Integrator: 1 Newmark (paper eq. 9), 2 central differences (eqs. 7-8), 3 exact state-space discretisation (eq. 10)" causality="parameter" variability="fixed" initial="exact" min="1" max="3" start="1"/>
    <Float64 name="solver.step" valueReference="30" description="Internal integration step h; the communication step need not be a multiple of it" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.000001" max="1" start="0.001"/>
    <Float64 name="newmark.beta" valueReference="31" description="Newmark beta (1/4 = average acceleration, after Bathe)" causality="parameter" variability="fixed" initial="exact" min="0.25" max="1" start="0.25"/>
    <Float64 name="newmark.gamma" valueReference="32" description="Newmark gamma" causality="parameter" variability="fixed" initial="exact" min="0.5" max="1" start="0.5"/>
    <Int32 name="road.source" valueReference="502" description="Road: 0 = the road.z_* inputs, 1 = built-in ISO 8608 random road" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="1"/>
    <Int32 name="road.class" valueReference="503" description="ISO 8608 road class 1..8 = A..H (5 = E, the paper&apos;s road)" causality="parameter" variability="fixed" initial="exact" min="1" max="8" start="5"/>
    <Float64 name="road.Gd_n0" valueReference="40" description="Displacement PSD Gd(n0) at n0 = 0.1 cycles/m; 0 = the class&apos;s geometric mean" causality="parameter" variability="fixed" initial="exact" unit="m3" min="0" max="1" start="0"/>
    <Int32 name="road.seed" valueReference="504" description="Seed of the built-in road&apos;s random phases (same seed, same road)" causality="parameter" variability="fixed" initial="exact" min="0" max="2147483647" start="1"/>
    <Int32 name="road.coherence_model" valueReference="508" description="How the left/right coherence gamma(n) of paper eq. 2 is read (a modelling assumption): 0 ordinary coherence, cross-spectrum gamma Gd (right = gamma left + sqrt(1 - gamma^2) independent); 1 squared coherence, right = sqrt(gamma) left + sqrt(1 - gamma) independent (tracks more alike, less roll)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="road.coherence_cutoff" valueReference="41" description="Left/right coherence cut-off nl, cycles/m (paper, after Fossati et al.)" causality="parameter" variability="fixed" initial="exact" unit="1/m" min="0" max="100" start="0.2"/>
    <Float64 name="road.n_min" valueReference="42" description="Lowest spatial frequency of the built-in road, cycles/m (&lt; road.n_max, &gt;= road.n_max / 4096)" causality="parameter" variability="fixed" initial="exact" unit="1/m" min="0.000001" max="100" start="0.011"/>
    <Float64 name="road.n_max" valueReference="43" description="Highest spatial frequency of the built-in road, cycles/m" causality="parameter" variability="fixed" initial="exact" unit="1/m" min="0.000001" max="100" start="2.83"/>
    <Float64 name="road.waviness" valueReference="44" description="Exponent w of the road PSD Gd(n) = Gd(n0) (n / n0)^-w (ISO 8608: 2)" causality="parameter" variability="fixed" initial="exact" min="0.5" max="5" start="2"/>
    <Float64 name="exposure.duration" valueReference="50" description="Daily exposure time the comfort.A8 and comfort.aren outputs assume (paper: 4 x 1 h; at most one day)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1" max="86400" start="14400"/>
    <Float64 name="speed" valueReference="60" description="Forward speed, |speed| &lt;= 277 m/s; negative drives backwards (x decreases, the rear wheels lead); 0 on the built-in road from the start: a standing car; held constant within a communication step" causality="input" variability="continuous" unit="m/s" min="-277" max="277" start="10"/>
    <Float64 name="road.z_fr" valueReference="61" description="Road height under the front-right wheel (used when road.source = 0)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="road.z_fl" valueReference="62" description="Road height under the front-left wheel (used when road.source = 0)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="road.z_rr" valueReference="63" description="Road height under the rear-right wheel (used when road.source = 0)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="road.z_rl" valueReference="64" description="Road height under the rear-left wheel (used when road.source = 0)" causality="input" variability="continuous" unit="m" start="0"/>
    <Int32 name="seat.coupling" valueReference="505" description="Seat: 0 built-in (paper eq. 6), 1 external (the seat DoF is dropped; seat_mount.* ports; seat and comfort outputs are 0)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Int32 name="tire.coupling" valueReference="506" description="Tires: 0 built-in, 1 external (the four tire spring-dampers are dropped; wheel_*.f_z inputs)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Int32 name="coupling.extrapolation" valueReference="507" description="Port forces between communication points when the host gives no input derivative: 0 held, 1 continued with the slope of the last two values set (first-order hold, for hosts that pass values only, e.g. libcosim, ecos)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Int32 name="seat.axes" valueReference="509" description="Seat x and y health meters (Wd, 1.4) and roll and pitch comfort meters (We) from seat.a_x, seat.a_y, body.roll_acc, body.pitch_acc: 0 off (the comfort_x.*, comfort_y.* and three-axis comfort.* outputs are 0), 1 on (Co-Simulation: solver.step &lt;= 0.001 s; Model Exchange: the meters are 32 more continuous states, whose derivatives are 0 while off)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Int32 name="seat.trade_offs" valueReference="511" description="The seat designer&apos;s trade-offs (SEAT value, seat travel, suspension working space, dynamic tire load; ISO 10326-1 for the SEAT value): 0 off (the trade_offs.* outputs and the per-corner deflection_rms, deflection_peak, dynamic_load_ratio read 0 with trade_offs.valid = 0), 1 on from the start of the run (Co-Simulation with the built-in seat only, solver.step &lt;= 0.001 s; Model Exchange refuses it: its integrator has no per-step meters)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="seat.end_stop_gap" valueReference="51" description="End-stop gap of the seat&apos;s travel relative to its mount (m, +-): trade_offs.beyond_end_stop is the share of the time beyond it (default 0.05, half a suspension seat&apos;s typical 100 mm stroke; used with seat.trade_offs = 1)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="0.5" start="0.05"/>
    <Float64 name="road.v_fr" valueReference="380" description="Rate of road.z_fr (road.source = 0) under Model Exchange, where a host cannot give input derivatives: the tire damping&apos;s road rate in tire_fr.force and wheel_fr.road_v (the states need none); ignored under Co-Simulation, which takes the input derivative of road.z_fr" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="road.v_fl" valueReference="381" description="Rate of road.z_fl under Model Exchange (road.source = 0); ignored under Co-Simulation" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="road.v_rr" valueReference="382" description="Rate of road.z_rr under Model Exchange (road.source = 0); ignored under Co-Simulation" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="road.v_rl" valueReference="383" description="Rate of road.z_rl under Model Exchange (road.source = 0); ignored under Co-Simulation" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="seat_mount.f_z" valueReference="70" description="Force of the external seat on the body at the seat mount point, positive up (seat.coupling = 1)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="wheel_fr.f_z" valueReference="71" description="Total vertical tire force on the front-right wheel, positive up; the static load tire_fr.f_static is subtracted (tire.coupling = 1). Start: the default vehicle&apos;s static load; until set, the FMU uses tire_fr.f_static of the parameters set" causality="input" variability="continuous" unit="N" start="10215.190084"/>
    <Float64 name="wheel_fl.f_z" valueReference="72" description="Total vertical tire force on the front-left wheel (tire.coupling = 1); until set, tire_fl.f_static" causality="input" variability="continuous" unit="N" start="10515.012343"/>
    <Float64 name="wheel_rr.f_z" valueReference="73" description="Total vertical tire force on the rear-right wheel (tire.coupling = 1); until set, tire_rr.f_static" causality="input" variability="continuous" unit="N" start="8054.598866"/>
    <Float64 name="wheel_rl.f_z" valueReference="74" description="Total vertical tire force on the rear-left wheel (tire.coupling = 1); until set, tire_rl.f_static" causality="input" variability="continuous" unit="N" start="8245.109107"/>
    <Float64 name="seat.z" valueReference="100" description="Seat vertical displacement (q1)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="seat.v" valueReference="101" description="Seat vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="seat.a" valueReference="102" description="Seat vertical acceleration (unweighted)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="body.z" valueReference="103" description="Body (CG) vertical displacement (q2)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="body.v" valueReference="104" description="Body vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="body.a" valueReference="105" description="Body vertical acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="body.pitch" valueReference="106" description="Body pitch angle (q3)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="body.pitch_rate" valueReference="107" description="Body pitch rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="body.pitch_acc" valueReference="108" description="Body pitch acceleration" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="body.roll" valueReference="109" description="Body roll angle (q4)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="body.roll_rate" valueReference="110" description="Body roll rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="body.roll_acc" valueReference="111" description="Body roll acceleration" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="wheel_fr.z" valueReference="112" description="Front-right wheel vertical displacement (q5)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel_fl.z" valueReference="113" description="Front-left wheel vertical displacement (q6)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel_rr.z" valueReference="114" description="Rear-right wheel vertical displacement (q7)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel_rl.z" valueReference="115" description="Rear-left wheel vertical displacement (q8)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel_fr.road_z" valueReference="116" description="Road height applied under the front-right wheel" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel_fl.road_z" valueReference="117" description="Road height applied under the front-left wheel" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel_rr.road_z" valueReference="118" description="Road height applied under the rear-right wheel" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel_rl.road_z" valueReference="119" description="Road height applied under the rear-left wheel" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="suspension_fr.deflection" valueReference="120" description="Front-right suspension deflection" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="suspension_fl.deflection" valueReference="121" description="Front-left suspension deflection" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="suspension_rr.deflection" valueReference="122" description="Rear-right suspension deflection" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="suspension_rl.deflection" valueReference="123" description="Rear-left suspension deflection" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tire_fr.force" valueReference="124" description="Front-right dynamic tire force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tire_fl.force" valueReference="125" description="Front-left dynamic tire force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tire_rr.force" valueReference="126" description="Rear-right dynamic tire force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tire_rl.force" valueReference="127" description="Rear-left dynamic tire force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="comfort.a_w" valueReference="128" description="Wk-weighted seat acceleration now (ISO 2631-1); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.aw" valueReference="129" description="r.m.s. of the weighted seat acceleration since the start (ISO 2631-1 eq. 1); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.mtvv" valueReference="130" description="Maximum transient vibration value, 1 s running r.m.s. (ISO 2631-1 eq. 3); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.vdv" valueReference="131" description="Vibration dose value since the start (ISO 2631-1 eq. 5); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="comfort.crest_factor" valueReference="132" description="Crest factor max|a_w| / aw (ISO 2631-1 6.2.1); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="comfort.A8" valueReference="133" description="Daily exposure A(8) = aw sqrt(T / 8 h), T = exposure.duration (2002/44/EC); 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.aren" valueReference="134" description="Normalised exposure aren (NHO-09), T = exposure.duration; 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.vdvr" valueReference="135" description="Resulting vibration dose value VDVR (NHO-09), T = exposure.duration; 0 with seat.coupling = 1 (no seat in FullCar then: use the comfort.* outputs of Seat.fmu or Comfort.fmu)" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="seat_mount.z" valueReference="136" description="Seat mount point on the body: vertical displacement (the external seat&apos;s base)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="seat_mount.v_z" valueReference="137" description="Seat mount point vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="seat_mount.a_z" valueReference="138" description="Seat mount point vertical acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="wheel_fr.v_z" valueReference="139" description="Front-right wheel hub vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel_fl.v_z" valueReference="140" description="Front-left wheel hub vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel_rr.v_z" valueReference="141" description="Rear-right wheel hub vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel_rl.v_z" valueReference="142" description="Rear-left wheel hub vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel_fr.road_v" valueReference="143" description="Road rate under the front-right wheel" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel_fl.road_v" valueReference="144" description="Road rate under the front-left wheel" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel_rr.road_v" valueReference="145" description="Road rate under the rear-right wheel" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel_rl.road_v" valueReference="146" description="Road rate under the rear-left wheel" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="tire.lift_off_time" valueReference="147" description="Total time with any total tire force (tire_*.f_static + tire_*.force) below zero since the start, in internal steps: the linear tire pulls the wheel to the road, outside its range (use Tire.fmu with tire.lift_off = 1); fmi2Warning when it first happens" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="tire.min_force" valueReference="148" description="Smallest total tire force tire_*.f_static + tire_*.force of any wheel since the start; below zero the linear tire model is outside its range" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Int32 name="tire.lift_off_count" valueReference="510" description="Wheel lift-off events since the start, summed over the four wheels: a total tire force tire_*.f_static + tire_*.force going below zero" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="seat.a_x" valueReference="150" description="Seat-surface fore-and-aft acceleration in the seat&apos;s axes, seat.h * body.pitch_acc - g * body.pitch (pitch lever and gravity along the tilted x axis; unweighted; the seat is rigid horizontally, so it is also the mount&apos;s: the base input of an external seat model)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="seat.a_y" valueReference="151" description="Seat-surface lateral acceleration in the seat&apos;s axes, -seat.h * body.roll_acc + g * body.roll (roll lever and gravity along the tilted y axis; unweighted; also the mount&apos;s)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort_x.aw" valueReference="152" description="r.m.s. of the Wd-weighted seat fore-and-aft acceleration seat.a_x times kx = 1.4 since the start (ISO 2631-1 eq. 1, 7.2.3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort_x.mtvv" valueReference="153" description="MTVV of the seat fore-and-aft axis, 1 s running r.m.s. (Wd, 1.4; ISO 2631-1 eq. 3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort_x.vdv" valueReference="154" description="Vibration dose value of the seat fore-and-aft axis since the start (Wd, 1.4; ISO 2631-1 eq. 5); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="comfort_x.crest_factor" valueReference="155" description="Crest factor of the seat fore-and-aft axis (Wd; ISO 2631-1 6.2.1); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="comfort_x.A8" valueReference="156" description="A(8) of the seat fore-and-aft axis, 1.4 awx sqrt(T / 8 h), T = exposure.duration (2002/44/EC); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort_y.aw" valueReference="157" description="r.m.s. of the Wd-weighted seat lateral acceleration seat.a_y times ky = 1.4 since the start (ISO 2631-1 eq. 1, 7.2.3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort_y.mtvv" valueReference="158" description="MTVV of the seat lateral axis, 1 s running r.m.s. (Wd, 1.4; ISO 2631-1 eq. 3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort_y.vdv" valueReference="159" description="Vibration dose value of the seat lateral axis since the start (Wd, 1.4; ISO 2631-1 eq. 5); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="comfort_y.crest_factor" valueReference="160" description="Crest factor of the seat lateral axis (Wd; ISO 2631-1 6.2.1); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="comfort_y.A8" valueReference="161" description="A(8) of the seat lateral axis, 1.4 awy sqrt(T / 8 h), T = exposure.duration (2002/44/EC); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.vector_sum" valueReference="162" description="ISO 2631-1 vector sum sqrt((1.4 awx)^2 + (1.4 awy)^2 + awz^2) for health (6.5, 7.2.3); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.A8_highest" valueReference="163" description="Directive 2002/44/EC A(8): the highest of the three axes&apos; A(8) (1.4 awx, 1.4 awy, awz; Annex part B point 1); comfort.A8 is the z axis alone; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.A8_axis" valueReference="164" description="The axis of comfort.A8_highest: 1 x, 2 y, 3 z (0 when not measured); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="comfort.vdv_highest" valueReference="165" description="Directive 2002/44/EC daily VDV: the highest of the three axes&apos; VDV extrapolated to exposure.duration; comfort.vdvr is the z axis alone; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="comfort.vdv_axis" valueReference="166" description="The axis of comfort.vdv_highest: 1 x, 2 y, 3 z (0 when not measured); the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="comfort.aren_resultant" valueReference="167" description="NHO-09 aren of the resultant sqrt((1.4 awx)^2 + (1.4 awy)^2 + awz^2), T = exposure.duration; comfort.aren is the z axis alone, as in the paper; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.vdvr_resultant" valueReference="168" description="NHO-09 VDVR of the three axes, ((1.4 VDVx)^4 + (1.4 VDVy)^4 + VDVz^4)^(1/4) extrapolated to exposure.duration; comfort.vdvr is the z axis alone; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="comfort.point_vibration_total" valueReference="169" description="ISO 2631-1 8.2 point vibration total value at the seat surface for comfort: sqrt(awx^2 + awy^2 + awz^2 + (0.63 aw_roll)^2 + (0.4 aw_pitch)^2), translational factors 1, no yaw in the model; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.aw_roll" valueReference="170" description="r.m.s. of the We-weighted body roll acceleration since the start (ISO 2631-1 Table A.2), the seat&apos;s rx; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="comfort.aw_pitch" valueReference="171" description="r.m.s. of the We-weighted body pitch acceleration since the start, the seat&apos;s ry; the seat is rigid horizontally, with no fore-and-aft or lateral road input and no seat back or feet; 0 unless seat.axes = 1 and seat.coupling = 0" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="trade_offs.valid" valueReference="180" description="1 when the seat designer&apos;s trade-offs (trade_offs.*, suspension_*.deflection_rms/_peak, tire_*.dynamic_load_ratio) hold a measurement, 0 when they are not measured (seat.trade_offs = 0, seat.coupling = 1) or before the first step: then they read 0, which is not a figure" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="trade_offs.seat_value" valueReference="181" description="SEAT value 100 trade_offs.aw_seat / trade_offs.aw_floor in percent (ISO 10326-1 seat effective amplitude transmissibility, Wk): below 100 the seat isolates; 0 also while the floor has not moved (trade_offs.aw_floor = 0, e.g. a standing car: no SEAT value); 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="trade_offs.aw_seat" valueReference="182" description="Wk-weighted r.m.s. seat-surface acceleration over the trade-offs&apos; samples (ISO 2631-1 Table 3); 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="trade_offs.aw_floor" valueReference="183" description="Wk-weighted r.m.s. floor acceleration at the seat mount (the SEAT value&apos;s denominator); 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="trade_offs.seat_travel_rms" valueReference="184" description="r.m.s. of the seat&apos;s travel relative to its mount, seat.z - seat_mount.z; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="trade_offs.seat_travel_peak" valueReference="185" description="Largest |seat.z - seat_mount.z|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="trade_offs.beyond_end_stop" valueReference="186" description="Share of the samples (0..1) with |seat.z - seat_mount.z| above seat.end_stop_gap; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="suspension_fr.deflection_rms" valueReference="187" description="Front-right suspension working space: r.m.s. of suspension_fr.deflection; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="suspension_fl.deflection_rms" valueReference="188" description="Front-left suspension working space: r.m.s. of suspension_fl.deflection; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="suspension_rr.deflection_rms" valueReference="189" description="Rear-right suspension working space: r.m.s. of suspension_rr.deflection; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="suspension_rl.deflection_rms" valueReference="190" description="Rear-left suspension working space: r.m.s. of suspension_rl.deflection; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="suspension_fr.deflection_peak" valueReference="191" description="Front-right suspension working space: largest |suspension_fr.deflection|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="suspension_fl.deflection_peak" valueReference="192" description="Front-left suspension working space: largest |suspension_fl.deflection|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="suspension_rr.deflection_peak" valueReference="193" description="Rear-right suspension working space: largest |suspension_rr.deflection|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="suspension_rl.deflection_peak" valueReference="194" description="Rear-left suspension working space: largest |suspension_rl.deflection|; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tire_fr.dynamic_load_ratio" valueReference="195" description="Front-right dynamic load coefficient: r.m.s. of tire_fr.force over the static load tire_fr.f_static; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="tire_fl.dynamic_load_ratio" valueReference="196" description="Front-left dynamic load coefficient: r.m.s. of tire_fl.force over the static load tire_fl.f_static; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="tire_rr.dynamic_load_ratio" valueReference="197" description="Rear-right dynamic load coefficient: r.m.s. of tire_rr.force over the static load tire_rr.f_static; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="tire_rl.dynamic_load_ratio" valueReference="198" description="Rear-left dynamic load coefficient: r.m.s. of tire_rl.force over the static load tire_rl.f_static; 0 with trade_offs.valid = 0 unless seat.trade_offs = 1 and seat.coupling = 0; measured from the start of the run over every internal step (a restored FMU state restarts it)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="modal.f1" valueReference="200" description="Undamped natural frequency 1 (lowest) for the parameters set" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="modal.f2" valueReference="201" description="Undamped natural frequency 2" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="modal.f3" valueReference="202" description="Undamped natural frequency 3" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="modal.f4" valueReference="203" description="Undamped natural frequency 4" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="modal.f5" valueReference="204" description="Undamped natural frequency 5" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="modal.f6" valueReference="205" description="Undamped natural frequency 6" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="modal.f7" valueReference="206" description="Undamped natural frequency 7" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="modal.f8" valueReference="207" description="Undamped natural frequency 8 (highest)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="solver.cfd_max_step" valueReference="210" description="Stability limit of central differences (paper eq. 8, damping included) for the equations integrated: without the springs of an external seat or tires when coupled" causality="calculatedParameter" variability="fixed" initial="calculated" unit="s"/>
    <Float64 name="tire_fr.f_static" valueReference="220" description="Static front-right tire load from the weight distribution (the Tire preload)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="tire_fl.f_static" valueReference="221" description="Static front-left tire load" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="tire_rr.f_static" valueReference="222" description="Static rear-right tire load" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="tire_rl.f_static" valueReference="223" description="Static rear-left tire load" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="expected.valid" valueReference="230" description="1 when the expected.* values below hold: the stationary (spectral) method of the linear car on the built-in ISO 8608 road (road.source = 1, seat.coupling = tire.coupling = 0) at the speed at initialization, |speed| &gt;= 0.01 m/s, every mode damped; else 0, the expected.* values are 0 and the reason is logged at OK. Computed at the first read (about 1 ms), never per step" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="expected.aw" valueReference="231" description="Expected Wk-weighted r.m.s. of the seat&apos;s z over all road realisations (ISO 2631-1 eq. 1, kz = 1; exposure --method spectral): valid for the built-in road and the linear car only (no lift-off, no end stops), see expected.valid" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m/s2"/>
    <Float64 name="expected.awx" valueReference="232" description="Expected 1.4 x Wd-weighted r.m.s. of the seat&apos;s fore-and-aft acceleration (ISO 2631-1 7.2.3), the rigid seat seat.h above the CG; valid for the built-in road and the linear car only, see expected.valid" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m/s2"/>
    <Float64 name="expected.awy" valueReference="233" description="Expected 1.4 x Wd-weighted r.m.s. of the seat&apos;s lateral acceleration (ISO 2631-1 7.2.3); valid for the built-in road and the linear car only, see expected.valid" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m/s2"/>
    <Float64 name="expected.A8_highest" valueReference="234" description="Directive 2002/44/EC A(8) of an 8 h day of this drive: the highest of expected.aw, expected.awx, expected.awy (Annex part B point 1); valid for the built-in road and the linear car only, see expected.valid" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m/s2"/>
    <Float64 name="expected.aren_resultant" valueReference="235" description="NHO-09 aren of an 8 h day of this drive, the resultant of the three axes sqrt(expected.aw^2 + expected.awx^2 + expected.awy^2); valid for the built-in road and the linear car only, see expected.valid" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m/s2"/>
    <Float64 name="expected.aren" valueReference="236" description="NHO-09 aren of an 8 h day of this drive from the z axis alone, as the paper; valid for the built-in road and the linear car only, see expected.valid" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m/s2"/>
    <Float64 name="state.seat.z" valueReference="300" description="Model Exchange state: Seat displacement q1" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="state.body.z" valueReference="301" description="Model Exchange state: Body displacement q2" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="state.body.pitch" valueReference="302" description="Model Exchange state: Body pitch q3" causality="local" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="state.body.roll" valueReference="303" description="Model Exchange state: Body roll q4" causality="local" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="state.wheel_fr.z" valueReference="304" description="Model Exchange state: Front-right wheel displacement q5" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="state.wheel_fl.z" valueReference="305" description="Model Exchange state: Front-left wheel displacement q6" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="state.wheel_rr.z" valueReference="306" description="Model Exchange state: Rear-right wheel displacement q7" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="state.wheel_rl.z" valueReference="307" description="Model Exchange state: Rear-left wheel displacement q8" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="state.seat.v" valueReference="308" description="Model Exchange state: Seat velocity" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="state.body.v" valueReference="309" description="Model Exchange state: Body velocity" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="state.body.pitch_rate" valueReference="310" description="Model Exchange state: Body pitch rate" causality="local" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="state.body.roll_rate" valueReference="311" description="Model Exchange state: Body roll rate" causality="local" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="state.wheel_fr.v_shifted" valueReference="312" description="Model Exchange state: Front-right wheel velocity minus (c_tire / m_wheel) times the road height under it (the paper eq. 10 state q&apos; - M^-1 Cr zr)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="state.wheel_fl.v_shifted" valueReference="313" description="Model Exchange state: Front-left wheel velocity minus (c_tire / m_wheel) times the road height under it (the paper eq. 10 state q&apos; - M^-1 Cr zr)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="state.wheel_rr.v_shifted" valueReference="314" description="Model Exchange state: Rear-right wheel velocity minus (c_tire / m_wheel) times the road height under it (the paper eq. 10 state q&apos; - M^-1 Cr zr)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="state.wheel_rl.v_shifted" valueReference="315" description="Model Exchange state: Rear-left wheel velocity minus (c_tire / m_wheel) times the road height under it (the paper eq. 10 state q&apos; - M^-1 Cr zr)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="state.distance" valueReference="316" description="Model Exchange state: Distance travelled by the front axle; the built-in road is evaluated at it (rear axle: minus the wheelbase)" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="state.wk[1]" valueReference="317" description="Model Exchange state: ISO 2631-1 Wk filter state 1 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[2]" valueReference="318" description="Model Exchange state: ISO 2631-1 Wk filter state 2 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[3]" valueReference="319" description="Model Exchange state: ISO 2631-1 Wk filter state 3 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[4]" valueReference="320" description="Model Exchange state: ISO 2631-1 Wk filter state 4 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[5]" valueReference="321" description="Model Exchange state: ISO 2631-1 Wk filter state 5 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[6]" valueReference="322" description="Model Exchange state: ISO 2631-1 Wk filter state 6 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[7]" valueReference="323" description="Model Exchange state: ISO 2631-1 Wk filter state 7 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wk[8]" valueReference="324" description="Model Exchange state: ISO 2631-1 Wk filter state 8 (analogue Annex A sections in state space)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.aw2_integral" valueReference="325" description="Model Exchange state: Integral of the squared Wk-weighted seat acceleration (comfort.aw = sqrt(it / T))" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="state.aw4_integral" valueReference="326" description="Model Exchange state: Integral of the fourth power of the Wk-weighted seat acceleration (comfort.vdv = its fourth root)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="der(state.seat.z)" valueReference="340" description="Time derivative of state.seat.z" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="300"/>
    <Float64 name="der(state.body.z)" valueReference="341" description="Time derivative of state.body.z" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="301"/>
    <Float64 name="der(state.body.pitch)" valueReference="342" description="Time derivative of state.body.pitch" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="302"/>
    <Float64 name="der(state.body.roll)" valueReference="343" description="Time derivative of state.body.roll" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="303"/>
    <Float64 name="der(state.wheel_fr.z)" valueReference="344" description="Time derivative of state.wheel_fr.z" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="304"/>
    <Float64 name="der(state.wheel_fl.z)" valueReference="345" description="Time derivative of state.wheel_fl.z" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="305"/>
    <Float64 name="der(state.wheel_rr.z)" valueReference="346" description="Time derivative of state.wheel_rr.z" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="306"/>
    <Float64 name="der(state.wheel_rl.z)" valueReference="347" description="Time derivative of state.wheel_rl.z" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="307"/>
    <Float64 name="der(state.seat.v)" valueReference="348" description="Time derivative of state.seat.v" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="308"/>
    <Float64 name="der(state.body.v)" valueReference="349" description="Time derivative of state.body.v" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="309"/>
    <Float64 name="der(state.body.pitch_rate)" valueReference="350" description="Time derivative of state.body.pitch_rate" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="310"/>
    <Float64 name="der(state.body.roll_rate)" valueReference="351" description="Time derivative of state.body.roll_rate" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="311"/>
    <Float64 name="der(state.wheel_fr.v_shifted)" valueReference="352" description="Time derivative of state.wheel_fr.v_shifted" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="312"/>
    <Float64 name="der(state.wheel_fl.v_shifted)" valueReference="353" description="Time derivative of state.wheel_fl.v_shifted" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="313"/>
    <Float64 name="der(state.wheel_rr.v_shifted)" valueReference="354" description="Time derivative of state.wheel_rr.v_shifted" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="314"/>
    <Float64 name="der(state.wheel_rl.v_shifted)" valueReference="355" description="Time derivative of state.wheel_rl.v_shifted" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="315"/>
    <Float64 name="der(state.distance)" valueReference="356" description="Time derivative of state.distance" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="316"/>
    <Float64 name="der(state.wk[1])" valueReference="357" description="Time derivative of state.wk[1]" causality="local" variability="continuous" initial="calculated" derivative="317"/>
    <Float64 name="der(state.wk[2])" valueReference="358" description="Time derivative of state.wk[2]" causality="local" variability="continuous" initial="calculated" derivative="318"/>
    <Float64 name="der(state.wk[3])" valueReference="359" description="Time derivative of state.wk[3]" causality="local" variability="continuous" initial="calculated" derivative="319"/>
    <Float64 name="der(state.wk[4])" valueReference="360" description="Time derivative of state.wk[4]" causality="local" variability="continuous" initial="calculated" derivative="320"/>
    <Float64 name="der(state.wk[5])" valueReference="361" description="Time derivative of state.wk[5]" causality="local" variability="continuous" initial="calculated" derivative="321"/>
    <Float64 name="der(state.wk[6])" valueReference="362" description="Time derivative of state.wk[6]" causality="local" variability="continuous" initial="calculated" derivative="322"/>
    <Float64 name="der(state.wk[7])" valueReference="363" description="Time derivative of state.wk[7]" causality="local" variability="continuous" initial="calculated" derivative="323"/>
    <Float64 name="der(state.wk[8])" valueReference="364" description="Time derivative of state.wk[8]" causality="local" variability="continuous" initial="calculated" derivative="324"/>
    <Float64 name="der(state.aw2_integral)" valueReference="365" description="Time derivative of state.aw2_integral" causality="local" variability="continuous" initial="calculated" derivative="325"/>
    <Float64 name="der(state.aw4_integral)" valueReference="366" description="Time derivative of state.aw4_integral" causality="local" variability="continuous" initial="calculated" derivative="326"/>
    <Float64 name="state.wd_x[1]" valueReference="600" description="Model Exchange state: ISO 2631-1 Wd filter state 1 of seat.a_x relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wd_x[2]" valueReference="601" description="Model Exchange state: ISO 2631-1 Wd filter state 2 of seat.a_x relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wd_x[3]" valueReference="602" description="Model Exchange state: ISO 2631-1 Wd filter state 3 of seat.a_x relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wd_x[4]" valueReference="603" description="Model Exchange state: ISO 2631-1 Wd filter state 4 of seat.a_x relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wd_x[5]" valueReference="604" description="Model Exchange state: ISO 2631-1 Wd filter state 5 of seat.a_x relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wd_x[6]" valueReference="605" description="Model Exchange state: ISO 2631-1 Wd filter state 6 of seat.a_x relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.aw2_integral_x" valueReference="606" description="Model Exchange state: Integral of the squared Wd-weighted seat x acceleration times 1.4 (comfort_x.aw = sqrt(it / T); 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="state.aw4_integral_x" valueReference="607" description="Model Exchange state: Integral of the fourth power of the Wd-weighted seat x acceleration times 1.4 (comfort_x.vdv = its fourth root; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="state.wd_y[1]" valueReference="608" description="Model Exchange state: ISO 2631-1 Wd filter state 1 of seat.a_y relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wd_y[2]" valueReference="609" description="Model Exchange state: ISO 2631-1 Wd filter state 2 of seat.a_y relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wd_y[3]" valueReference="610" description="Model Exchange state: ISO 2631-1 Wd filter state 3 of seat.a_y relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wd_y[4]" valueReference="611" description="Model Exchange state: ISO 2631-1 Wd filter state 4 of seat.a_y relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wd_y[5]" valueReference="612" description="Model Exchange state: ISO 2631-1 Wd filter state 5 of seat.a_y relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.wd_y[6]" valueReference="613" description="Model Exchange state: ISO 2631-1 Wd filter state 6 of seat.a_y relative to the start&apos;s tilt (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="state.aw2_integral_y" valueReference="614" description="Model Exchange state: Integral of the squared Wd-weighted seat y acceleration times 1.4 (comfort_y.aw = sqrt(it / T); 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="state.aw4_integral_y" valueReference="615" description="Model Exchange state: Integral of the fourth power of the Wd-weighted seat y acceleration times 1.4 (comfort_y.vdv = its fourth root; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="state.we_roll[1]" valueReference="616" description="Model Exchange state: ISO 2631-1 We filter state 1 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="state.we_roll[2]" valueReference="617" description="Model Exchange state: ISO 2631-1 We filter state 2 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="state.we_roll[3]" valueReference="618" description="Model Exchange state: ISO 2631-1 We filter state 3 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="state.we_roll[4]" valueReference="619" description="Model Exchange state: ISO 2631-1 We filter state 4 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="state.we_roll[5]" valueReference="620" description="Model Exchange state: ISO 2631-1 We filter state 5 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="state.we_roll[6]" valueReference="621" description="Model Exchange state: ISO 2631-1 We filter state 6 of the body roll acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="state.aw2_integral_roll" valueReference="622" description="Model Exchange state: Integral of the squared We-weighted body roll acceleration (comfort.aw_roll = sqrt(it / T); 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="state.aw4_integral_roll" valueReference="623" description="Model Exchange state: Integral of the fourth power of the We-weighted body roll acceleration (0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="state.we_pitch[1]" valueReference="624" description="Model Exchange state: ISO 2631-1 We filter state 1 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="state.we_pitch[2]" valueReference="625" description="Model Exchange state: ISO 2631-1 We filter state 2 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="state.we_pitch[3]" valueReference="626" description="Model Exchange state: ISO 2631-1 We filter state 3 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="state.we_pitch[4]" valueReference="627" description="Model Exchange state: ISO 2631-1 We filter state 4 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="state.we_pitch[5]" valueReference="628" description="Model Exchange state: ISO 2631-1 We filter state 5 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="state.we_pitch[6]" valueReference="629" description="Model Exchange state: ISO 2631-1 We filter state 6 of the body pitch acceleration (analogue Annex A sections in state space; 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="state.aw2_integral_pitch" valueReference="630" description="Model Exchange state: Integral of the squared We-weighted body pitch acceleration (comfort.aw_pitch = sqrt(it / T); 0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="state.aw4_integral_pitch" valueReference="631" description="Model Exchange state: Integral of the fourth power of the We-weighted body pitch acceleration (0 unless seat.axes = 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="der(state.wd_x[1])" valueReference="640" description="Time derivative of state.wd_x[1]" causality="local" variability="continuous" initial="calculated" derivative="600"/>
    <Float64 name="der(state.wd_x[2])" valueReference="641" description="Time derivative of state.wd_x[2]" causality="local" variability="continuous" initial="calculated" derivative="601"/>
    <Float64 name="der(state.wd_x[3])" valueReference="642" description="Time derivative of state.wd_x[3]" causality="local" variability="continuous" initial="calculated" derivative="602"/>
    <Float64 name="der(state.wd_x[4])" valueReference="643" description="Time derivative of state.wd_x[4]" causality="local" variability="continuous" initial="calculated" derivative="603"/>
    <Float64 name="der(state.wd_x[5])" valueReference="644" description="Time derivative of state.wd_x[5]" causality="local" variability="continuous" initial="calculated" derivative="604"/>
    <Float64 name="der(state.wd_x[6])" valueReference="645" description="Time derivative of state.wd_x[6]" causality="local" variability="continuous" initial="calculated" derivative="605"/>
    <Float64 name="der(state.aw2_integral_x)" valueReference="646" description="Time derivative of state.aw2_integral_x" causality="local" variability="continuous" initial="calculated" derivative="606"/>
    <Float64 name="der(state.aw4_integral_x)" valueReference="647" description="Time derivative of state.aw4_integral_x" causality="local" variability="continuous" initial="calculated" derivative="607"/>
    <Float64 name="der(state.wd_y[1])" valueReference="648" description="Time derivative of state.wd_y[1]" causality="local" variability="continuous" initial="calculated" derivative="608"/>
    <Float64 name="der(state.wd_y[2])" valueReference="649" description="Time derivative of state.wd_y[2]" causality="local" variability="continuous" initial="calculated" derivative="609"/>
    <Float64 name="der(state.wd_y[3])" valueReference="650" description="Time derivative of state.wd_y[3]" causality="local" variability="continuous" initial="calculated" derivative="610"/>
    <Float64 name="der(state.wd_y[4])" valueReference="651" description="Time derivative of state.wd_y[4]" causality="local" variability="continuous" initial="calculated" derivative="611"/>
    <Float64 name="der(state.wd_y[5])" valueReference="652" description="Time derivative of state.wd_y[5]" causality="local" variability="continuous" initial="calculated" derivative="612"/>
    <Float64 name="der(state.wd_y[6])" valueReference="653" description="Time derivative of state.wd_y[6]" causality="local" variability="continuous" initial="calculated" derivative="613"/>
    <Float64 name="der(state.aw2_integral_y)" valueReference="654" description="Time derivative of state.aw2_integral_y" causality="local" variability="continuous" initial="calculated" derivative="614"/>
    <Float64 name="der(state.aw4_integral_y)" valueReference="655" description="Time derivative of state.aw4_integral_y" causality="local" variability="continuous" initial="calculated" derivative="615"/>
    <Float64 name="der(state.we_roll[1])" valueReference="656" description="Time derivative of state.we_roll[1]" causality="local" variability="continuous" initial="calculated" derivative="616"/>
    <Float64 name="der(state.we_roll[2])" valueReference="657" description="Time derivative of state.we_roll[2]" causality="local" variability="continuous" initial="calculated" derivative="617"/>
    <Float64 name="der(state.we_roll[3])" valueReference="658" description="Time derivative of state.we_roll[3]" causality="local" variability="continuous" initial="calculated" derivative="618"/>
    <Float64 name="der(state.we_roll[4])" valueReference="659" description="Time derivative of state.we_roll[4]" causality="local" variability="continuous" initial="calculated" derivative="619"/>
    <Float64 name="der(state.we_roll[5])" valueReference="660" description="Time derivative of state.we_roll[5]" causality="local" variability="continuous" initial="calculated" derivative="620"/>
    <Float64 name="der(state.we_roll[6])" valueReference="661" description="Time derivative of state.we_roll[6]" causality="local" variability="continuous" initial="calculated" derivative="621"/>
    <Float64 name="der(state.aw2_integral_roll)" valueReference="662" description="Time derivative of state.aw2_integral_roll" causality="local" variability="continuous" initial="calculated" derivative="622"/>
    <Float64 name="der(state.aw4_integral_roll)" valueReference="663" description="Time derivative of state.aw4_integral_roll" causality="local" variability="continuous" initial="calculated" derivative="623"/>
    <Float64 name="der(state.we_pitch[1])" valueReference="664" description="Time derivative of state.we_pitch[1]" causality="local" variability="continuous" initial="calculated" derivative="624"/>
    <Float64 name="der(state.we_pitch[2])" valueReference="665" description="Time derivative of state.we_pitch[2]" causality="local" variability="continuous" initial="calculated" derivative="625"/>
    <Float64 name="der(state.we_pitch[3])" valueReference="666" description="Time derivative of state.we_pitch[3]" causality="local" variability="continuous" initial="calculated" derivative="626"/>
    <Float64 name="der(state.we_pitch[4])" valueReference="667" description="Time derivative of state.we_pitch[4]" causality="local" variability="continuous" initial="calculated" derivative="627"/>
    <Float64 name="der(state.we_pitch[5])" valueReference="668" description="Time derivative of state.we_pitch[5]" causality="local" variability="continuous" initial="calculated" derivative="628"/>
    <Float64 name="der(state.we_pitch[6])" valueReference="669" description="Time derivative of state.we_pitch[6]" causality="local" variability="continuous" initial="calculated" derivative="629"/>
    <Float64 name="der(state.aw2_integral_pitch)" valueReference="670" description="Time derivative of state.aw2_integral_pitch" causality="local" variability="continuous" initial="calculated" derivative="630"/>
    <Float64 name="der(state.aw4_integral_pitch)" valueReference="671" description="Time derivative of state.aw4_integral_pitch" causality="local" variability="continuous" initial="calculated" derivative="631"/>
    <Float64 name="road.z" valueReference="400" description="Road heights under the wheels fr, fl, rr, rl (used when road.source = 0)" causality="input" variability="continuous" unit="m" start="0 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="road.v" valueReference="401" description="Rates of road.z under Model Exchange (road.source = 0); ignored under Co-Simulation" causality="input" variability="continuous" unit="m/s" start="0 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheel.f_z" valueReference="402" description="Total vertical tire forces on the wheels fr, fl, rr, rl (tire.coupling = 1)" causality="input" variability="continuous" unit="N" start="10215.190084 10515.012343 8054.598866 8245.109107">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheel.z" valueReference="403" description="Wheel vertical displacements fr, fl, rr, rl (q5..q8)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheel.road_z" valueReference="404" description="Road heights applied under the wheels fr, fl, rr, rl" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="suspension.deflection" valueReference="405" description="Suspension deflections fr, fl, rr, rl" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="tire.force" valueReference="406" description="Dynamic tire forces fr, fl, rr, rl" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheel.v_z" valueReference="407" description="Wheel hub vertical velocities fr, fl, rr, rl" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheel.road_v" valueReference="408" description="Road rates under the wheels fr, fl, rr, rl" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="tire.f_static" valueReference="409" description="Static tire loads fr, fl, rr, rl" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N">
      <Dimension start="4"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="100" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="101" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="102" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="103" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="104" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="105" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="106" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="107" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="108" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="109" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="110" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="111" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="112" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="113" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="114" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="115" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="116" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="117" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="118" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="119" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="120" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="121" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="122" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="123" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="124" dependencies="60 61 62 63 64 71 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 402 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="125" dependencies="60 61 62 63 64 72 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 402 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="126" dependencies="60 61 62 63 64 73 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 402 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="127" dependencies="60 61 62 63 64 74 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 402 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="128" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="129" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="130" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="131" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="132" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="133" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="134" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="135" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="136" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="137" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="138" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="139" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="140" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="141" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="142" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="143" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="144" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="145" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="146" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="147" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="148" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="510" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="150" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="151" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="152" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="153" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="154" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="155" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="156" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="157" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="158" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="159" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="160" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="161" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="162" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="163" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="164" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="165" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="166" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="167" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="168" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="169" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="170" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="171" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="180" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="181" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="182" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="183" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="184" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="185" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="186" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="187" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="188" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="189" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="190" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="191" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="192" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="193" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="194" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="195" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="196" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="197" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="198" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="403" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="404" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="405" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="406" dependencies="60 61 62 63 64 71 72 73 74 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 402 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="407" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <Output valueReference="408" dependencies="60 61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 380 381 382 383 400 401 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631"/>
    <ContinuousStateDerivative valueReference="340" dependencies="308"/>
    <ContinuousStateDerivative valueReference="341" dependencies="309"/>
    <ContinuousStateDerivative valueReference="342" dependencies="310"/>
    <ContinuousStateDerivative valueReference="343" dependencies="311"/>
    <ContinuousStateDerivative valueReference="344" dependencies="61 312 316 400"/>
    <ContinuousStateDerivative valueReference="345" dependencies="62 313 316 400"/>
    <ContinuousStateDerivative valueReference="346" dependencies="63 314 316 400"/>
    <ContinuousStateDerivative valueReference="347" dependencies="64 315 316 400"/>
    <ContinuousStateDerivative valueReference="348" dependencies="300 301 302 303 308 309 310 311"/>
    <ContinuousStateDerivative valueReference="349" dependencies="61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 400"/>
    <ContinuousStateDerivative valueReference="350" dependencies="61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 400"/>
    <ContinuousStateDerivative valueReference="351" dependencies="61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 400"/>
    <ContinuousStateDerivative valueReference="352" dependencies="61 301 302 303 304 309 310 311 312 316 400"/>
    <ContinuousStateDerivative valueReference="353" dependencies="62 301 302 303 305 309 310 311 313 316 400"/>
    <ContinuousStateDerivative valueReference="354" dependencies="63 301 302 303 306 309 310 311 314 316 400"/>
    <ContinuousStateDerivative valueReference="355" dependencies="64 301 302 303 307 309 310 311 315 316 400"/>
    <ContinuousStateDerivative valueReference="356" dependencies="60"/>
    <ContinuousStateDerivative valueReference="357" dependencies="318"/>
    <ContinuousStateDerivative valueReference="358" dependencies="300 301 302 303 308 309 310 311 317 318"/>
    <ContinuousStateDerivative valueReference="359" dependencies="320"/>
    <ContinuousStateDerivative valueReference="360" dependencies="300 301 302 303 308 309 310 311 317 318 319 320"/>
    <ContinuousStateDerivative valueReference="361" dependencies="322"/>
    <ContinuousStateDerivative valueReference="362" dependencies="319 321 322"/>
    <ContinuousStateDerivative valueReference="363" dependencies="324"/>
    <ContinuousStateDerivative valueReference="364" dependencies="321 322 323 324"/>
    <ContinuousStateDerivative valueReference="365" dependencies="321 322 323 324"/>
    <ContinuousStateDerivative valueReference="366" dependencies="321 322 323 324"/>
    <ContinuousStateDerivative valueReference="640" dependencies="601"/>
    <ContinuousStateDerivative valueReference="641" dependencies="61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 400 600 601"/>
    <ContinuousStateDerivative valueReference="642" dependencies="603"/>
    <ContinuousStateDerivative valueReference="643" dependencies="61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 400 600 601 602 603"/>
    <ContinuousStateDerivative valueReference="644" dependencies="605"/>
    <ContinuousStateDerivative valueReference="645" dependencies="602 604 605"/>
    <ContinuousStateDerivative valueReference="646" dependencies="604 605"/>
    <ContinuousStateDerivative valueReference="647" dependencies="604 605"/>
    <ContinuousStateDerivative valueReference="648" dependencies="609"/>
    <ContinuousStateDerivative valueReference="649" dependencies="61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 400 608 609"/>
    <ContinuousStateDerivative valueReference="650" dependencies="611"/>
    <ContinuousStateDerivative valueReference="651" dependencies="61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 400 608 609 610 611"/>
    <ContinuousStateDerivative valueReference="652" dependencies="613"/>
    <ContinuousStateDerivative valueReference="653" dependencies="610 612 613"/>
    <ContinuousStateDerivative valueReference="654" dependencies="612 613"/>
    <ContinuousStateDerivative valueReference="655" dependencies="612 613"/>
    <ContinuousStateDerivative valueReference="656" dependencies="617"/>
    <ContinuousStateDerivative valueReference="657" dependencies="61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 400 616 617"/>
    <ContinuousStateDerivative valueReference="658" dependencies="619"/>
    <ContinuousStateDerivative valueReference="659" dependencies="61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 400 616 617 618 619"/>
    <ContinuousStateDerivative valueReference="660" dependencies="621"/>
    <ContinuousStateDerivative valueReference="661" dependencies="618 620 621"/>
    <ContinuousStateDerivative valueReference="662" dependencies="620 621"/>
    <ContinuousStateDerivative valueReference="663" dependencies="620 621"/>
    <ContinuousStateDerivative valueReference="664" dependencies="625"/>
    <ContinuousStateDerivative valueReference="665" dependencies="61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 400 624 625"/>
    <ContinuousStateDerivative valueReference="666" dependencies="627"/>
    <ContinuousStateDerivative valueReference="667" dependencies="61 62 63 64 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 400 624 625 626 627"/>
    <ContinuousStateDerivative valueReference="668" dependencies="629"/>
    <ContinuousStateDerivative valueReference="669" dependencies="626 628 629"/>
    <ContinuousStateDerivative valueReference="670" dependencies="628 629"/>
    <ContinuousStateDerivative valueReference="671" dependencies="628 629"/>
    <InitialUnknown valueReference="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="101" dependencies=""/>
    <InitialUnknown valueReference="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 70 71 72 73 74 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="104" dependencies=""/>
    <InitialUnknown valueReference="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 70 71 72 73 74 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="107" dependencies=""/>
    <InitialUnknown valueReference="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 70 71 72 73 74 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="110" dependencies=""/>
    <InitialUnknown valueReference="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 70 71 72 73 74 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 71 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 72 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 73 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 74 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="128" dependencies=""/>
    <InitialUnknown valueReference="129" dependencies=""/>
    <InitialUnknown valueReference="130" dependencies=""/>
    <InitialUnknown valueReference="131" dependencies=""/>
    <InitialUnknown valueReference="132" dependencies=""/>
    <InitialUnknown valueReference="133" dependencies=""/>
    <InitialUnknown valueReference="134" dependencies=""/>
    <InitialUnknown valueReference="135" dependencies=""/>
    <InitialUnknown valueReference="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="137" dependencies=""/>
    <InitialUnknown valueReference="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 70 71 72 73 74 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="139" dependencies=""/>
    <InitialUnknown valueReference="140" dependencies=""/>
    <InitialUnknown valueReference="141" dependencies=""/>
    <InitialUnknown valueReference="142" dependencies=""/>
    <InitialUnknown valueReference="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="147" dependencies=""/>
    <InitialUnknown valueReference="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 70 71 72 73 74 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="510" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 70 71 72 73 74 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 70 71 72 73 74 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 70 71 72 73 74 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="152" dependencies=""/>
    <InitialUnknown valueReference="153" dependencies=""/>
    <InitialUnknown valueReference="154" dependencies=""/>
    <InitialUnknown valueReference="155" dependencies=""/>
    <InitialUnknown valueReference="156" dependencies=""/>
    <InitialUnknown valueReference="157" dependencies=""/>
    <InitialUnknown valueReference="158" dependencies=""/>
    <InitialUnknown valueReference="159" dependencies=""/>
    <InitialUnknown valueReference="160" dependencies=""/>
    <InitialUnknown valueReference="161" dependencies=""/>
    <InitialUnknown valueReference="162" dependencies=""/>
    <InitialUnknown valueReference="163" dependencies=""/>
    <InitialUnknown valueReference="164" dependencies=""/>
    <InitialUnknown valueReference="165" dependencies=""/>
    <InitialUnknown valueReference="166" dependencies=""/>
    <InitialUnknown valueReference="167" dependencies=""/>
    <InitialUnknown valueReference="168" dependencies=""/>
    <InitialUnknown valueReference="169" dependencies=""/>
    <InitialUnknown valueReference="170" dependencies=""/>
    <InitialUnknown valueReference="171" dependencies=""/>
    <InitialUnknown valueReference="180" dependencies=""/>
    <InitialUnknown valueReference="181" dependencies=""/>
    <InitialUnknown valueReference="182" dependencies=""/>
    <InitialUnknown valueReference="183" dependencies=""/>
    <InitialUnknown valueReference="184" dependencies=""/>
    <InitialUnknown valueReference="185" dependencies=""/>
    <InitialUnknown valueReference="186" dependencies=""/>
    <InitialUnknown valueReference="187" dependencies=""/>
    <InitialUnknown valueReference="188" dependencies=""/>
    <InitialUnknown valueReference="189" dependencies=""/>
    <InitialUnknown valueReference="190" dependencies=""/>
    <InitialUnknown valueReference="191" dependencies=""/>
    <InitialUnknown valueReference="192" dependencies=""/>
    <InitialUnknown valueReference="193" dependencies=""/>
    <InitialUnknown valueReference="194" dependencies=""/>
    <InitialUnknown valueReference="195" dependencies=""/>
    <InitialUnknown valueReference="196" dependencies=""/>
    <InitialUnknown valueReference="197" dependencies=""/>
    <InitialUnknown valueReference="198" dependencies=""/>
    <InitialUnknown valueReference="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 505 506"/>
    <InitialUnknown valueReference="220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="221" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="222" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="223" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="230" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="231" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="232" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="233" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="234" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="235" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="236" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="300"/>
    <InitialUnknown valueReference="301"/>
    <InitialUnknown valueReference="302"/>
    <InitialUnknown valueReference="303"/>
    <InitialUnknown valueReference="304"/>
    <InitialUnknown valueReference="305"/>
    <InitialUnknown valueReference="306"/>
    <InitialUnknown valueReference="307"/>
    <InitialUnknown valueReference="308"/>
    <InitialUnknown valueReference="309"/>
    <InitialUnknown valueReference="310"/>
    <InitialUnknown valueReference="311"/>
    <InitialUnknown valueReference="312"/>
    <InitialUnknown valueReference="313"/>
    <InitialUnknown valueReference="314"/>
    <InitialUnknown valueReference="315"/>
    <InitialUnknown valueReference="316"/>
    <InitialUnknown valueReference="317"/>
    <InitialUnknown valueReference="318"/>
    <InitialUnknown valueReference="319"/>
    <InitialUnknown valueReference="320"/>
    <InitialUnknown valueReference="321"/>
    <InitialUnknown valueReference="322"/>
    <InitialUnknown valueReference="323"/>
    <InitialUnknown valueReference="324"/>
    <InitialUnknown valueReference="325"/>
    <InitialUnknown valueReference="326"/>
    <InitialUnknown valueReference="340"/>
    <InitialUnknown valueReference="341"/>
    <InitialUnknown valueReference="342"/>
    <InitialUnknown valueReference="343"/>
    <InitialUnknown valueReference="344"/>
    <InitialUnknown valueReference="345"/>
    <InitialUnknown valueReference="346"/>
    <InitialUnknown valueReference="347"/>
    <InitialUnknown valueReference="348"/>
    <InitialUnknown valueReference="349"/>
    <InitialUnknown valueReference="350"/>
    <InitialUnknown valueReference="351"/>
    <InitialUnknown valueReference="352"/>
    <InitialUnknown valueReference="353"/>
    <InitialUnknown valueReference="354"/>
    <InitialUnknown valueReference="355"/>
    <InitialUnknown valueReference="356"/>
    <InitialUnknown valueReference="357"/>
    <InitialUnknown valueReference="358"/>
    <InitialUnknown valueReference="359"/>
    <InitialUnknown valueReference="360"/>
    <InitialUnknown valueReference="361"/>
    <InitialUnknown valueReference="362"/>
    <InitialUnknown valueReference="363"/>
    <InitialUnknown valueReference="364"/>
    <InitialUnknown valueReference="365"/>
    <InitialUnknown valueReference="366"/>
    <InitialUnknown valueReference="600"/>
    <InitialUnknown valueReference="601"/>
    <InitialUnknown valueReference="602"/>
    <InitialUnknown valueReference="603"/>
    <InitialUnknown valueReference="604"/>
    <InitialUnknown valueReference="605"/>
    <InitialUnknown valueReference="606"/>
    <InitialUnknown valueReference="607"/>
    <InitialUnknown valueReference="608"/>
    <InitialUnknown valueReference="609"/>
    <InitialUnknown valueReference="610"/>
    <InitialUnknown valueReference="611"/>
    <InitialUnknown valueReference="612"/>
    <InitialUnknown valueReference="613"/>
    <InitialUnknown valueReference="614"/>
    <InitialUnknown valueReference="615"/>
    <InitialUnknown valueReference="616"/>
    <InitialUnknown valueReference="617"/>
    <InitialUnknown valueReference="618"/>
    <InitialUnknown valueReference="619"/>
    <InitialUnknown valueReference="620"/>
    <InitialUnknown valueReference="621"/>
    <InitialUnknown valueReference="622"/>
    <InitialUnknown valueReference="623"/>
    <InitialUnknown valueReference="624"/>
    <InitialUnknown valueReference="625"/>
    <InitialUnknown valueReference="626"/>
    <InitialUnknown valueReference="627"/>
    <InitialUnknown valueReference="628"/>
    <InitialUnknown valueReference="629"/>
    <InitialUnknown valueReference="630"/>
    <InitialUnknown valueReference="631"/>
    <InitialUnknown valueReference="640"/>
    <InitialUnknown valueReference="641"/>
    <InitialUnknown valueReference="642"/>
    <InitialUnknown valueReference="643"/>
    <InitialUnknown valueReference="644"/>
    <InitialUnknown valueReference="645"/>
    <InitialUnknown valueReference="646"/>
    <InitialUnknown valueReference="647"/>
    <InitialUnknown valueReference="648"/>
    <InitialUnknown valueReference="649"/>
    <InitialUnknown valueReference="650"/>
    <InitialUnknown valueReference="651"/>
    <InitialUnknown valueReference="652"/>
    <InitialUnknown valueReference="653"/>
    <InitialUnknown valueReference="654"/>
    <InitialUnknown valueReference="655"/>
    <InitialUnknown valueReference="656"/>
    <InitialUnknown valueReference="657"/>
    <InitialUnknown valueReference="658"/>
    <InitialUnknown valueReference="659"/>
    <InitialUnknown valueReference="660"/>
    <InitialUnknown valueReference="661"/>
    <InitialUnknown valueReference="662"/>
    <InitialUnknown valueReference="663"/>
    <InitialUnknown valueReference="664"/>
    <InitialUnknown valueReference="665"/>
    <InitialUnknown valueReference="666"/>
    <InitialUnknown valueReference="667"/>
    <InitialUnknown valueReference="668"/>
    <InitialUnknown valueReference="669"/>
    <InitialUnknown valueReference="670"/>
    <InitialUnknown valueReference="671"/>
    <InitialUnknown valueReference="403" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="404" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="405" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 61 62 63 64 400 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="406" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 61 62 63 64 71 72 73 74 400 402 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="407" dependencies=""/>
    <InitialUnknown valueReference="408" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 30 31 32 40 41 42 43 44 50 51 60 501 502 503 504 505 506 507 508 509 511"/>
    <InitialUnknown valueReference="409" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
  </ModelStructure>
</fmiModelDescription>
