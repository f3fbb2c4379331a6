<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Comfort" instantiationToken="{957b77b5-5368-d03e-ab02-9d42458d5f0d}" description="ISO 2631-1 whole-body vibration meter (Wk / Wd / Wf weighting, aw, MTVV, VDV, crest factor, MSDV) with EU A(8) and NHO-09 aren / VDVR: the comfort verdict for any seat model&apos;s acceleration" version="0.1.0" generationTool="fullcar (quick-xml)" variableNamingConvention="structured">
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
    <Float64 name="comfort.a_w" valueReference="20" description="Weighted acceleration times comfort.k at the last sample" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.aw" valueReference="21" description="r.m.s. of the weighted acceleration since the start (ISO 2631-1 eq. 1)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.mtvv" valueReference="22" description="Maximum transient vibration value, 1 s running r.m.s. (ISO 2631-1 eq. 3)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.vdv" valueReference="23" description="Vibration dose value since the start (ISO 2631-1 eq. 5)" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="comfort.crest_factor" valueReference="24" description="Crest factor max|a_w| / aw (ISO 2631-1 6.2.1); 0 while aw is 0" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="comfort.A8" valueReference="25" description="Daily exposure A(8) = aw sqrt(T / 8 h), T = exposure.duration (2002/44/EC)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.aren" valueReference="26" description="Normalised exposure aren (NHO-09), T = exposure.duration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="comfort.vdvr" valueReference="27" description="Resulting vibration dose value VDVR (NHO-09), the dose extrapolated to T = exposure.duration" causality="output" variability="continuous" initial="calculated" unit="m/s1.75"/>
    <Float64 name="comfort.msdv" valueReference="28" description="Motion sickness dose value MSDV = (integral of (k a_w)^2 dt)^(1/2) since the start (ISO 2631-1 9.2.2 eq. 12), the clause 9 measure with comfort.weighting = 3 (Wf)" causality="output" variability="continuous" initial="calculated" unit="m/s1.5"/>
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
    <InitialUnknown valueReference="20" dependencies=""/>
    <InitialUnknown valueReference="21" dependencies=""/>
    <InitialUnknown valueReference="22" dependencies=""/>
    <InitialUnknown valueReference="23" dependencies=""/>
    <InitialUnknown valueReference="24" dependencies=""/>
    <InitialUnknown valueReference="25" dependencies=""/>
    <InitialUnknown valueReference="26" dependencies=""/>
    <InitialUnknown valueReference="27" dependencies=""/>
    <InitialUnknown valueReference="28" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
