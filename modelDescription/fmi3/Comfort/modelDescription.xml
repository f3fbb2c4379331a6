<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Comfort" instantiationToken="{1c5bb9b5-d382-a925-4774-f6dae01abea6}" description="ISO 2631-1 whole-body vibration meter (Wk / Wd / Wf weighting, aw, MTVV, VDV, crest factor, MSDV) with EU A(8) and NHO-09 aren / VDVR: the comfort verdict for any seat model&apos;s acceleration" version="0.1.0" generationTool="fullcar (quick-xml)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Comfort" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/s1.75"/>
    <Unit name="m/s1.5"/>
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
    <Int32 name="comfort.weighting" valueReference="5" description="ISO 2631-1 Annex A frequency weighting of the input: 0 none (the input is taken as already weighted), 1 Wk (vertical, seated, health and comfort), 2 Wd (horizontal x/y, seated), 3 Wf (vertical, motion sickness, 0.1-0.5 Hz: read comfort.msdv)" causality="parameter" variability="fixed" initial="exact" min="0" max="3" start="1"/>
    <Float64 name="comfort.k" valueReference="1" description="Axis multiplying factor k applied to the weighted acceleration (ISO 2631-1 7.2.3, health, seated: 1 for z, 1.4 for x and y)" causality="parameter" variability="fixed" initial="exact" min="0.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001" start="1"/>
    <Float64 name="exposure.duration" valueReference="2" description="Daily exposure time the comfort.A8, comfort.aren and comfort.vdvr outputs assume (Mondin et al.: 4 x 1 h)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001" start="14400"/>
    <Float64 name="comfort.sample_rate" valueReference="3" description="Fixed rate at which the meter samples the input, on its own time grid t0 + k / fs (&gt; 200 Hz; at 1 kHz the digital Wk is within 1.4 % of Annex A up to 80 Hz)" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="200" max="1000000" start="1000"/>
    <Float64 name="acceleration" valueReference="10" description="Acceleration to evaluate (unweighted unless comfort.weighting = 0), e.g. a seat model&apos;s seat acceleration. Between communication points: the value set plus its input derivative times the elapsed time if the host gives one, else held; sampled at comfort.sample_rate" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="acceleration_x" valueReference="11" description="Seat-surface fore-and-aft acceleration (unweighted), always weighted Wd with kx = 1.4 (ISO 2631-1 Table 1, 7.2.3, health, seated); 0 unless connected. Held or first-order hold and sampled as acceleration" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="acceleration_y" valueReference="12" description="Seat-surface lateral acceleration (unweighted), always weighted Wd with ky = 1.4 (ISO 2631-1 Table 1, 7.2.3, health, seated); 0 unless connected. Held or first-order hold and sampled as acceleration" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="comfort.a_w" valueReference="20" description="Weighted acceleration times comfort.k at the last sample" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.aw" valueReference="21" description="r.m.s. of the weighted acceleration since the start (ISO 2631-1 eq. 1)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.mtvv" valueReference="22" description="Maximum transient vibration value, 1 s running r.m.s. (ISO 2631-1 eq. 3)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.vdv" valueReference="23" description="Vibration dose value since the start (ISO 2631-1 eq. 5)" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="comfort.crest_factor" valueReference="24" description="Crest factor max|a_w| / aw (ISO 2631-1 6.2.1); 0 while aw is 0" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="comfort.A8" valueReference="25" description="Daily exposure A(8) = aw sqrt(T / 8 h), T = exposure.duration (2002/44/EC)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.aren" valueReference="26" description="Normalised exposure aren (NHO-09), T = exposure.duration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.vdvr" valueReference="27" description="Resulting vibration dose value VDVR (NHO-09), the dose extrapolated to T = exposure.duration" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="comfort.msdv" valueReference="28" description="Motion sickness dose value MSDV = (integral of (k a_w)^2 dt)^(1/2) since the start (ISO 2631-1 9.2.2 eq. 12), the clause 9 measure with comfort.weighting = 3 (Wf)" causality="output" variability="continuous" initial="calculated" unit="m/s1.5"/>
    <Float64 name="comfort_x.aw" valueReference="40" description="r.m.s. of the Wd-weighted acceleration_x times kx = 1.4 since the start (ISO 2631-1 eq. 1, 7.2.3)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort_x.vdv" valueReference="41" description="Vibration dose value of acceleration_x since the start (Wd, 1.4; ISO 2631-1 eq. 5)" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="comfort_x.A8" valueReference="42" description="A(8) of the x axis, 1.4 awx sqrt(T / 8 h), T = exposure.duration (2002/44/EC)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort_y.aw" valueReference="43" description="r.m.s. of the Wd-weighted acceleration_y times ky = 1.4 since the start (ISO 2631-1 eq. 1, 7.2.3)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort_y.vdv" valueReference="44" description="Vibration dose value of acceleration_y since the start (Wd, 1.4; ISO 2631-1 eq. 5)" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="comfort_y.A8" valueReference="45" description="A(8) of the y axis, 1.4 awy sqrt(T / 8 h), T = exposure.duration (2002/44/EC)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.vector_sum" valueReference="46" description="ISO 2631-1 vector sum sqrt(comfort_x.aw^2 + comfort_y.aw^2 + comfort.aw^2) for health (6.5, 7.2.3); the three-axis values are the regulations&apos; with the default comfort.weighting = 1 (Wk) and comfort.k = 1 on the z input acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.A8_highest" valueReference="47" description="Directive 2002/44/EC A(8): the highest of comfort_x.A8, comfort_y.A8 and comfort.A8 (Annex part B point 1); the regulation&apos;s value with comfort.weighting = 1 (Wk) and comfort.k = 1" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.A8_axis" valueReference="48" description="The axis of comfort.A8_highest: 1 x, 2 y, 3 z (the input acceleration); the first on a tie" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="comfort.vdv_highest" valueReference="49" description="Directive 2002/44/EC daily VDV: the highest of the three axes&apos; VDV extrapolated to exposure.duration (comfort.vdvr is the z axis alone)" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="comfort.vdv_axis" valueReference="50" description="The axis of comfort.vdv_highest: 1 x, 2 y, 3 z (the input acceleration); the first on a tie" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="comfort.aren_resultant" valueReference="51" description="NHO-09 aren of the resultant sqrt((1.4 awx)^2 + (1.4 awy)^2 + awz^2), T = exposure.duration (comfort.aren is the z axis alone); the regulation&apos;s value with comfort.weighting = 1 (Wk) and comfort.k = 1" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.vdvr_resultant" valueReference="52" description="NHO-09 VDVR of the three axes, the fourth-power resultant of their doses extrapolated to exposure.duration (comfort.vdvr is the z axis alone)" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <Output valueReference="47" dependencies=""/>
    <Output valueReference="48" dependencies=""/>
    <Output valueReference="49" dependencies=""/>
    <Output valueReference="50" dependencies=""/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <InitialUnknown valueReference="20" dependencies=""/>
    <InitialUnknown valueReference="21" dependencies=""/>
    <InitialUnknown valueReference="22" dependencies=""/>
    <InitialUnknown valueReference="23" dependencies=""/>
    <InitialUnknown valueReference="24" dependencies=""/>
    <InitialUnknown valueReference="25" dependencies=""/>
    <InitialUnknown valueReference="26" dependencies=""/>
    <InitialUnknown valueReference="27" dependencies=""/>
    <InitialUnknown valueReference="28" dependencies=""/>
    <InitialUnknown valueReference="40" dependencies=""/>
    <InitialUnknown valueReference="41" dependencies=""/>
    <InitialUnknown valueReference="42" dependencies=""/>
    <InitialUnknown valueReference="43" dependencies=""/>
    <InitialUnknown valueReference="44" dependencies=""/>
    <InitialUnknown valueReference="45" dependencies=""/>
    <InitialUnknown valueReference="46" dependencies=""/>
    <InitialUnknown valueReference="47" dependencies=""/>
    <InitialUnknown valueReference="48" dependencies=""/>
    <InitialUnknown valueReference="49" dependencies=""/>
    <InitialUnknown valueReference="50" dependencies=""/>
    <InitialUnknown valueReference="51" dependencies=""/>
    <InitialUnknown valueReference="52" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
