<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Comfort" guid="{f50de0a4-b86c-1d52-2e31-2a76c4938369}" description="ISO 2631-1 whole-body vibration meter (Wk / Wd / Wf weighting, aw, MTVV, VDV, crest factor, MSDV) with EU A(8) and NHO-09 aren / VDVR: the comfort verdict for any seat model&apos;s acceleration" version="0.1.0" generationTool="fullcar (quick-xml)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Comfort" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="comfort.weighting" valueReference="5" description="ISO 2631-1 Annex A frequency weighting of the input: 0 none (the input is taken as already weighted), 1 Wk (vertical, seated, health and comfort), 2 Wd (horizontal x/y, seated), 3 Wf (vertical, motion sickness, 0.1-0.5 Hz: read comfort.msdv)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="comfort.k" valueReference="1" description="Axis multiplying factor k applied to the weighted acceleration (ISO 2631-1 7.2.3, health, seated: 1 for z, 1.4 for x and y)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001" start="1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="exposure.duration" valueReference="2" description="Daily exposure time the comfort.A8, comfort.aren and comfort.vdvr outputs assume (Mondin et al.: 4 x 1 h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001" start="14400"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="comfort.sample_rate" valueReference="3" description="Fixed rate at which the meter samples the input, on its own time grid t0 + k / fs (&gt; 200 Hz; at 1 kHz the digital Wk is within 1.4 % of Annex A up to 80 Hz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="200" max="1000000" start="1000"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="acceleration" valueReference="10" description="Acceleration to evaluate (unweighted unless comfort.weighting = 0), e.g. a seat model&apos;s seat acceleration. Between communication points: the value set plus its input derivative times the elapsed time if the host gives one, else held; sampled at comfort.sample_rate" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="acceleration_x" valueReference="11" description="Seat-surface fore-and-aft acceleration (unweighted), always weighted Wd with kx = 1.4 (ISO 2631-1 Table 1, 7.2.3, health, seated); 0 unless connected. Held or first-order hold and sampled as acceleration" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="acceleration_y" valueReference="12" description="Seat-surface lateral acceleration (unweighted), always weighted Wd with ky = 1.4 (ISO 2631-1 Table 1, 7.2.3, health, seated); 0 unless connected. Held or first-order hold and sampled as acceleration" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="comfort.a_w" valueReference="20" description="Weighted acceleration times comfort.k at the last sample" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="comfort.aw" valueReference="21" description="r.m.s. of the weighted acceleration since the start (ISO 2631-1 eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="comfort.mtvv" valueReference="22" description="Maximum transient vibration value, 1 s running r.m.s. (ISO 2631-1 eq. 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="comfort.vdv" valueReference="23" description="Vibration dose value since the start (ISO 2631-1 eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="comfort.crest_factor" valueReference="24" description="Crest factor max|a_w| / aw (ISO 2631-1 6.2.1); 0 while aw is 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="comfort.A8" valueReference="25" description="Daily exposure A(8) = aw sqrt(T / 8 h), T = exposure.duration (2002/44/EC)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="comfort.aren" valueReference="26" description="Normalised exposure aren (NHO-09), T = exposure.duration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="comfort.vdvr" valueReference="27" description="Resulting vibration dose value VDVR (NHO-09), the dose extrapolated to T = exposure.duration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="comfort.msdv" valueReference="28" description="Motion sickness dose value MSDV = (integral of (k a_w)^2 dt)^(1/2) since the start (ISO 2631-1 9.2.2 eq. 12), the clause 9 measure with comfort.weighting = 3 (Wf)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.5"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="comfort_x.aw" valueReference="40" description="r.m.s. of the Wd-weighted acceleration_x times kx = 1.4 since the start (ISO 2631-1 eq. 1, 7.2.3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="comfort_x.vdv" valueReference="41" description="Vibration dose value of acceleration_x since the start (Wd, 1.4; ISO 2631-1 eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="comfort_x.A8" valueReference="42" description="A(8) of the x axis, 1.4 awx sqrt(T / 8 h), T = exposure.duration (2002/44/EC)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="comfort_y.aw" valueReference="43" description="r.m.s. of the Wd-weighted acceleration_y times ky = 1.4 since the start (ISO 2631-1 eq. 1, 7.2.3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="comfort_y.vdv" valueReference="44" description="Vibration dose value of acceleration_y since the start (Wd, 1.4; ISO 2631-1 eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="comfort_y.A8" valueReference="45" description="A(8) of the y axis, 1.4 awy sqrt(T / 8 h), T = exposure.duration (2002/44/EC)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="comfort.vector_sum" valueReference="46" description="ISO 2631-1 vector sum sqrt(comfort_x.aw^2 + comfort_y.aw^2 + comfort.aw^2) for health (6.5, 7.2.3); the three-axis values are the regulations&apos; with the default comfort.weighting = 1 (Wk) and comfort.k = 1 on the z input acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="comfort.A8_highest" valueReference="47" description="Directive 2002/44/EC A(8): the highest of comfort_x.A8, comfort_y.A8 and comfort.A8 (Annex part B point 1); the regulation&apos;s value with comfort.weighting = 1 (Wk) and comfort.k = 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="comfort.A8_axis" valueReference="48" description="The axis of comfort.A8_highest: 1 x, 2 y, 3 z (the input acceleration); the first on a tie" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="comfort.vdv_highest" valueReference="49" description="Directive 2002/44/EC daily VDV: the highest of the three axes&apos; VDV extrapolated to exposure.duration (comfort.vdvr is the z axis alone)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="comfort.vdv_axis" valueReference="50" description="The axis of comfort.vdv_highest: 1 x, 2 y, 3 z (the input acceleration); the first on a tie" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="comfort.aren_resultant" valueReference="51" description="NHO-09 aren of the resultant sqrt((1.4 awx)^2 + (1.4 awy)^2 + awz^2), T = exposure.duration (comfort.aren is the z axis alone); the regulation&apos;s value with comfort.weighting = 1 (Wk) and comfort.k = 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="comfort.vdvr_resultant" valueReference="52" description="NHO-09 VDVR of the three axes, the fourth-power resultant of their doses extrapolated to exposure.duration (comfort.vdvr is the z axis alone)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
