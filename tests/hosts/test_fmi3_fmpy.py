"""The FMI 3.0 archives (target/fmu/fmi3/<Id>.fmu) through fmpy, against the FMI 2.0 ones.

Both are written from the same variable table and ship the same binary, so: fmpy and the FMI 3.0
XSD find no problem; every variable has the same name, value reference, unit, description, range
and start in both files; and the same parameters, inputs, step and stop time give bit-identical
Co-Simulation outputs. The 3.0 additions (the independent variable `time`, the per-wheel arrays)
are checked through fmpy's FMU3Slave.
"""

import zipfile
from ctypes import c_double, c_uint32

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave, fmi3LogMessageCallback
from fmpy.validation import validate_fmu
from lxml import etree

from conftest import MODELS, ROOT, fmu2_archive, fmu3_archive

WHEELS = ["fr", "fl", "rr", "rl"]
# FMI 2.0 type -> FMI 3.0 type (the contract of the one table: Real -> Float64, ...).
TYPE3 = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String"}
# Everything a host reads of a variable that both versions state alike.
FIELDS = ["valueReference", "description", "causality", "variability", "initial", "unit", "min",
          "max", "start", "nominal"]


def committed(model, version):
    sub = "fmi3/" if version == 3 else ""
    return ROOT / "modelDescription" / f"{sub}{model}" / "modelDescription.xml"


def read(model, version):
    return read_model_description(str(committed(model, version)), validate=True,
                                  validate_variable_names=True, validate_model_structure=True)


def array_elements(name, scalars):
    """The scalars an array view stands for: the four per-wheel ones in the paper's wheel order
    (`road.z` -> road.z_fr, ... or `wheel.z` -> wheel_fr.z, ...), or an element curve's ten
    points (`front.damper_v` -> front.damper_v1 .. front.damper_v10); None if no naming matches."""
    prefix, _, suffix = name.rpartition(".")
    for names in ([f"{prefix}.{suffix}_{w}" for w in WHEELS], [f"{prefix}_{w}.{suffix}" for w in WHEELS],
                  [f"{name}{i}" for i in range(1, 11)]):
        if all(n in scalars for n in names):
            return names
    return None


# ---------------------------------------------------------------------------------------------
# The model descriptions and the archives (no binary needed but the packaged one)


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_description_is_valid_against_the_fmi3_xsd(model):
    """fmpy validates against the FMI 3.0 schema it ships (and checks names, structure, one
    independent variable, unique value references): no problem."""
    md = read(model, 3)
    assert md.fmiVersion == "3.0"
    assert md.coSimulation is not None and md.coSimulation.modelIdentifier == model


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_archive_validates_and_ships_the_2_0_binary(model):
    """validate_fmu finds nothing; the archive holds the committed 3.0 description, the 2.0
    archive's binary under the FMI 3.0 platform tuple, and the same reference result."""
    p3, p2 = fmu3_archive(model), fmu2_archive(model)
    assert validate_fmu(p3) == []
    with zipfile.ZipFile(p3) as z3, zipfile.ZipFile(p2) as z2:
        names = set(z3.namelist())
        assert names == {"modelDescription.xml", f"binaries/x86_64-linux/{model}.so",
                         "documentation/index.html", "resources/reference.csv"}, names
        assert z3.read("modelDescription.xml").decode() == committed(model, 3).read_text()
        assert z3.read(f"binaries/x86_64-linux/{model}.so") == z2.read(f"binaries/linux64/{model}.so")
        assert z3.read("resources/reference.csv") == z2.read("resources/reference.csv")
        html = z3.read("documentation/index.html").decode()
    assert f"{model}: FMI 3.0 FMU" in html and "x86_64-linux" in html


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_variables_equal_the_2_0_ones(model):
    """Variable by variable: the 3.0 file has every 2.0 variable with the same name, value
    reference, description, causality, variability, initial, unit, range and start (the 3.0 type
    of its 2.0 type), plus `time`, the per-wheel arrays, whose attributes are their elements'
    and whose start lists their elements' starts, and the Model Exchange event indicators."""
    md2, md3 = read(model, 2), read(model, 3)
    v2 = {v.name: v for v in md2.modelVariables}
    v3 = {v.name: v for v in md3.modelVariables}
    assert len(v2) == len(md2.modelVariables) and len(v3) == len(md3.modelVariables)
    for name, a in v2.items():
        assert name in v3, name
        b = v3[name]
        assert TYPE3[a.type] == b.type, name
        for f in FIELDS:
            assert getattr(a, f) == getattr(b, f), f"{name}.{f}: {getattr(a, f)!r} vs {getattr(b, f)!r}"
        assert not b.dimensions, name
        if a.derivative is not None:
            assert b.derivative.name == a.derivative.name, name
    t = md3.modelVariables[0]
    assert (t.name, t.valueReference, t.causality, t.variability, t.start, t.type) == \
        ("time", 0, "independent", "continuous", None, "Float64")
    # The event indicators: FMI 3.0 variables (2.0 declares only their number).
    indicators = [u.variable for u in md3.eventIndicators]
    assert len(indicators) == md2.numberOfEventIndicators
    for e in indicators:
        assert e.name not in v2 and e.name.startswith("event."), e.name
        assert (e.type, e.causality, e.variability, e.initial, e.start) == \
            ("Float64", "local", "continuous", "calculated", None), e.name
    extra = [v for n, v in v3.items()
             if n not in v2 and n != "time" and v not in indicators]
    if model != "FullCar":
        assert extra == []
    for arr in extra:
        els = array_elements(arr.name, v2)
        assert els is not None, f"{arr.name} is neither a 2.0 variable nor a wheel or curve array"
        assert arr.shape == (len(els),), arr.name
        e = [v2[n] for n in els]
        assert TYPE3[e[0].type] == arr.type
        for f in ["causality", "variability", "initial", "unit", "min", "max"]:
            assert all(getattr(x, f) == getattr(arr, f) for x in e), f"{arr.name}.{f}"
        starts = [x.start for x in e]
        assert arr.start == (None if starts[0] is None else " ".join(starts)), arr.name
    if model == "FullCar":
        assert {"road.z", "wheel.z", "tire.force", "wheel.f_z"} <= {v.name for v in extra}


def _structure(unknowns, drop=()):
    return [(u.variable.name, None if u.dependencies is None
             else {d.name for d in u.dependencies} - set(drop)) for u in unknowns]


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_model_structure_is_the_2_0_one(model):
    """Outputs, state derivatives (in the same order: it is the order of the continuous states)
    and initial unknowns with the same dependencies as the 2.0 file, named by value reference;
    an array unknown depends on the union of its elements' dependencies, and a dependency on an
    input that is an array element also names the array."""
    md2, md3 = read(model, 2), read(model, 3)
    scalars = {v.name for v in md2.modelVariables}
    arrays = {v.name: array_elements(v.name, scalars) for v in md3.modelVariables if v.dimensions}
    for l2, l3 in [(md2.outputs, md3.outputs), (md2.derivatives, md3.derivatives),
                   (md2.initialUnknowns, md3.initialUnknowns)]:
        s3 = [u for u in l3 if u.variable.name not in arrays]
        assert _structure(s3, drop=arrays) == _structure(l2)
        by_name = dict(_structure(l2))
        for u in l3:
            if u.variable.name in arrays:
                deps = [by_name[e] for e in arrays[u.variable.name]]
                want = None if any(d is None for d in deps) else set().union(*deps)
                got = None if u.dependencies is None else {d.name for d in u.dependencies} - set(arrays)
                assert got == want, u.variable.name
            for d in u.dependencies or []:
                for a, els in arrays.items():
                    if d.name in els:
                        assert a in {x.name for x in u.dependencies}, (u.variable.name, d.name, a)
    assert md3.numberOfContinuousStates == md2.numberOfContinuousStates


def _attrs(model, version, element):
    e = etree.parse(str(committed(model, version))).getroot().find(element)
    return None if e is None else dict(e.attrib)


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_capabilities_follow_the_2_0_ones(model):
    """The FMI 3.0 flags are the 2.0 ones under their 3.0 names (read from the XML: fmpy 0.3.32
    reads providesDirectionalDerivatives under its 2.0 name and misses it); no event mode,
    intermediate update or early return; adjoint derivatives exactly with directional ones."""
    cs2, cs3 = _attrs(model, 2, "CoSimulation"), _attrs(model, 3, "CoSimulation")
    for f2, f3 in [("canHandleVariableCommunicationStepSize",) * 2, ("maxOutputDerivativeOrder",) * 2,
                   ("canGetAndSetFMUstate", "canGetAndSetFMUState"),
                   ("canSerializeFMUstate", "canSerializeFMUState"),
                   ("providesDirectionalDerivative", "providesDirectionalDerivatives"),
                   ("providesDirectionalDerivative", "providesAdjointDerivatives")]:
        assert cs2[f2] == cs3[f3], f3
    for f in ["hasEventMode", "providesIntermediateUpdate", "mightReturnEarlyFromDoStep",
              "canReturnEarlyAfterIntermediateUpdate", "providesEvaluateDiscreteStates"]:
        assert cs3[f] == "false", f
    assert "canInterpolateInputs" not in cs3
    me2, me3 = _attrs(model, 2, "ModelExchange"), _attrs(model, 3, "ModelExchange")
    assert (me2 is None) == (me3 is None)
    if me3 is not None:
        assert me3["needsCompletedIntegratorStep"] == \
            {"true": "false", "false": "true"}[me2["completedIntegratorStepNotNeeded"]]
        for f2, f3 in [("canGetAndSetFMUstate", "canGetAndSetFMUState"),
                       ("canSerializeFMUstate", "canSerializeFMUState"),
                       ("providesDirectionalDerivative", "providesDirectionalDerivatives"),
                       ("providesDirectionalDerivative", "providesAdjointDerivatives")]:
            assert me2[f2] == me3[f3], f3
    root2 = etree.parse(str(committed(model, 2))).getroot()
    root3 = etree.parse(str(committed(model, 3))).getroot()
    assert root3.get("instantiationToken") != root2.get("guid")
    assert root3.get("numberOfEventIndicators") is None


# ---------------------------------------------------------------------------------------------
# Simulation: 3.0 against 2.0


def _outputs(model):
    return [v.name for v in read(model, 2).modelVariables if v.causality == "output"]


def _identical(r2, r3, names):
    assert len(r2) == len(r3) and len(r2) > 10
    assert np.array_equal(r2["time"], r3["time"])
    for n in names:
        a, b = np.asarray(r2[n]), np.asarray(r3[n])
        assert np.array_equal(a, b), f"{n}: max |diff| {np.max(np.abs(a - b)):.3e}"


def _signals(t, **columns):
    dt = [("time", np.float64)] + [(n, np.float64) for n in columns]
    return np.array(list(zip(t, *columns.values())), dtype=dt)


def _both(model, **kw):
    return (simulate_fmu(fmu2_archive(model), fmi_type="CoSimulation", **kw),
            simulate_fmu(fmu3_archive(model), fmi_type="CoSimulation", **kw))


def test_fullcar_cs_defaults_are_bit_identical():
    """The paper's defaults (class E built-in road, 10 m/s) over the default experiment."""
    names = _outputs("FullCar")
    r2, r3 = _both("FullCar", output=names)
    _identical(r2, r3, names)
    assert np.std(r3["seat.a"]) > 0.1


def test_fullcar_cs_external_road_and_parameters_are_bit_identical():
    """An external road (road.source = 0) given as input, a changed wheelbase and the
    Newmark solver's neighbour (central differences): same outputs to the bit."""
    names = _outputs("FullCar")
    t = np.arange(0.0, 3.0 + 1e-9, 0.01)
    zf = 0.01 * np.sin(2 * np.pi * 1.5 * t) + 0.002 * np.sin(2 * np.pi * 7.0 * t)
    zr = np.where(t > 0.35, 0.01 * np.sin(2 * np.pi * 1.5 * (t - 0.35)), 0.0)
    sig = _signals(t, **{"road.z_fr": zf, "road.z_fl": 0.8 * zf, "road.z_rr": zr, "road.z_rl": 0.8 * zr})
    kw = dict(output=names, stop_time=3.0, output_interval=0.01, input=sig,
              start_values={"road.source": 0, "geometry.lf": 1.5, "solver": 2})
    r2, r3 = _both("FullCar", **kw)
    _identical(r2, r3, names)
    assert np.max(np.abs(r3["wheel_fr.road_z"])) > 0.005  # the road was applied


@pytest.mark.parametrize("model,kw", [
    ("Seat", dict(stop_time=2.0, inputs={"base.z": lambda t: 0.01 * np.sin(2 * np.pi * 2 * t),
                                         "base.v_z": lambda t: 0.04 * np.pi * np.cos(2 * np.pi * 2 * t)})),
    ("Tire", dict(stop_time=2.0, start_values={"tire.k": 150000.0},
                  inputs={"road.z": lambda t: 0.08 * np.sin(2 * np.pi * 3 * t)})),
    ("Comfort", dict(stop_time=2.0, inputs={"acceleration": lambda t: np.sin(2 * np.pi * 5 * t)})),
])
def test_companion_cs_is_bit_identical(model, kw):
    """Seat, Tire (with lift-off on a 8 cm road at 3 Hz) and Comfort driven by an input signal."""
    names = _outputs(model)
    t = np.arange(0.0, kw["stop_time"] + 1e-9, 1e-3)
    sig = _signals(t, **{n: f(t) for n, f in kw["inputs"].items()})
    r2, r3 = _both(model, output=names, stop_time=kw["stop_time"], output_interval=1e-3, input=sig,
                   start_values=kw.get("start_values", {}))
    _identical(r2, r3, names)
    assert max(np.max(np.abs(r3[n])) for n in names) > 0
    if model == "Tire":
        assert r3["tire.lift_off_count"][-1] > 0  # the lift-off branch ran in both


def test_fullcar_me_cvode_equals_the_2_0_model_exchange():
    """fmpy's CVODE on FullCar under FMI 3.0 and 2.0 Model Exchange, same tolerance and grid."""
    names = ["seat.a", "body.z", "tire_fr.force", "comfort.aw"]
    kw = dict(fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8, stop_time=2.0,
              output_interval=1e-3, output=names)
    r2 = simulate_fmu(fmu2_archive("FullCar"), **kw)
    r3 = simulate_fmu(fmu3_archive("FullCar"), **kw)
    assert np.array_equal(r2["time"], r3["time"])
    worst = max(float(np.max(np.abs(r3[n] - r2[n]) / (np.max(np.abs(r2[n])) + 1e-300))) for n in names)
    print(f"FMI 3.0 vs 2.0 Model Exchange (CVODE): largest difference {worst:.3e} of the signal's peak")
    for n in names:
        assert np.array_equal(r2[n], r3[n]), f"{n}: {worst:.3e}"


# ---------------------------------------------------------------------------------------------
# The FMI 3.0 additions through FMU3Slave


class Host3:
    """One FullCar instance through fmpy's FMU3Slave, with a recording logger."""

    def __init__(self, md3, unzipdir3, name="car3"):
        self.messages = []

        def log(env, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        self.vr = {v.name: v.valueReference for v in md3.modelVariables}
        self.fmu = FMU3Slave(guid=md3.guid, unzipDirectory=unzipdir3,
                             modelIdentifier=md3.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(loggingOn=True, logMessage=log)
        self.t = 0.0

    def init(self, floats=None, ints=None):
        if floats:
            self.fmu.setFloat64([self.vr[n] for n in floats], list(floats.values()))
        if ints:
            self.fmu.setInt32([self.vr[n] for n in ints], list(ints.values()))
        self.fmu.enterInitializationMode(startTime=0.0)
        self.fmu.exitInitializationMode()

    def step(self, h, n=1):
        for _ in range(n):
            self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
            self.t += h

    def get(self, *names):
        return self.fmu.getFloat64([self.vr[n] for n in names])

    def errors(self):
        return [m for s, c, m in self.messages if s == 3]


@pytest.fixture
def host3(md3, unzipdir3):
    made = []

    def make(name="car3"):
        h = Host3(md3, unzipdir3, name)
        made.append(h)
        return h

    yield make
    for h in made:
        try:
            h.fmu.freeInstance()
        except Exception:
            pass


def test_array_views_are_their_scalars(host3):
    """getFloat64 of `wheel.z` (nValues = 4) is the four wheel_*.z; setFloat64 of `road.z` sets
    the four road inputs; `time` reads the current time."""
    h = host3()
    h.init(ints={"road.source": 0})
    road = [0.01, -0.02, 0.03, -0.04]
    h.fmu.setFloat64([h.vr["road.z"]], road)
    assert h.get("road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl") == road
    h.step(0.01, 50)
    scalars = h.get(*[f"wheel_{w}.z" for w in WHEELS])
    assert h.fmu.getFloat64([h.vr["wheel.z"]], nValues=4) == scalars
    assert len(set(scalars)) == 4  # four different wheels, not one value four times
    # The road the model applies is the one set through the array.
    assert h.fmu.getFloat64([h.vr["wheel.road_z"]], nValues=4) == pytest.approx(road, abs=0)
    # An array among scalars: values in order, the array's four in place.
    mixed = h.fmu.getFloat64([h.vr["body.z"], h.vr["tire.force"], h.vr["seat.a"]], nValues=6)
    assert mixed[1:5] == h.get(*[f"tire_{w}.force" for w in WHEELS])
    assert [mixed[0], mixed[5]] == h.get("body.z", "seat.a")
    assert h.fmu.getFloat64([0])[0] == pytest.approx(0.5, abs=1e-12)
    assert h.errors() == []


def test_time_cannot_be_set(host3):
    h = host3()
    h.init()
    with pytest.raises(FMICallException):
        h.fmu.setFloat64([0], [1.0])
    assert any("time" in m for m in h.errors()), h.messages


@pytest.mark.parametrize("name,value,shown", [
    ("geometry.lf", -1.0, "-1"),
    ("speed", 300.0, "300"),
])
def test_bad_values_are_refused_with_variable_value_and_range(host3, md3, name, value, shown):
    """A value outside the declared range through fmi3SetFloat64: fmi3Error, and the log names
    the variable, the value and the range (read from the model description)."""
    h = host3()
    v = next(x for x in md3.modelVariables if x.name == name)
    if v.causality == "parameter":
        with pytest.raises(FMICallException):
            h.fmu.setFloat64([v.valueReference], [value])
    else:
        h.init()
        with pytest.raises(FMICallException):
            h.fmu.setFloat64([v.valueReference], [value])
    errors = h.errors()
    assert errors, h.messages
    text = " ".join(errors)
    assert name in text and shown in text, text
    assert (v.min or "") in text and (v.max or "") in text, text


# ---------------------------------------------------------------------------------------------
# Seat and Tire Model Exchange: event indicators are FMI 3.0 variables


def _seat_base_step():
    """base.z steps from 0 to 2 cm at t = 0.1 s (an input event)."""
    t, z = [0.0, 0.1, 0.1, 2.0], [0.0, 0.0, 0.02, 0.02]
    return np.array([(a, b, 0.0, 0.0) for a, b in zip(t, z)],
                    dtype=[("time", float), ("base.z", float), ("base.v_z", float),
                           ("base.a_z", float)])


def _tire_triangle():
    """hub.z rises to 2 F0 / k at t = 1 s and back at 2 s: off the road for 1 s."""
    md = read_model_description(fmu2_archive("Tire"))
    s = {v.name: float(v.start) for v in md.modelVariables if v.name in ("tire.k", "tire.preload")}
    top = 2 * s["tire.preload"] / s["tire.k"]
    return np.array([(0.0, 0.0, 0.0, 0.0, 0.0), (1.0, top, 0.0, 0.0, 0.0),
                     (2.0, 0.0, 0.0, 0.0, 0.0), (3.0, 0.0, 0.0, 0.0, 0.0)],
                    dtype=[("time", float), ("hub.z", float), ("hub.v_z", float),
                           ("road.z", float), ("road.v_z", float)])


@pytest.mark.parametrize("model, kw, outputs", [
    ("Seat", dict(stop_time=1.0, input=_seat_base_step(),
                  start_values={"seat.stop_gap": 0.005, "seat.stop_k": 20 * 98935.0}),
     ["seat.z", "seat.deflection", "base.f_z", "comfort.aw"]),
    ("Tire", dict(stop_time=3.0, input=_tire_triangle()),
     ["hub.f_z", "tire.lift_off_count", "tire.lift_off_time"]),
])
def test_companion_me_with_events_equals_the_2_0_model_exchange(model, kw, outputs):
    """The 3.0 file names each event indicator as a variable in <EventIndicator>; fmpy's CVODE
    with event detection then stops at the same contacts (seat end stops, tire lift-off and
    touch-down) through either version, and the results are bit-identical."""
    md3 = read(model, 3)
    assert md3.numberOfEventIndicators == read(model, 2).numberOfEventIndicators > 0
    run = dict(fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
               output_interval=1e-3, output=outputs, record_events=True, **kw)
    r2 = simulate_fmu(fmu2_archive(model), **run)
    r3 = simulate_fmu(fmu3_archive(model), **run)
    events = np.flatnonzero(np.diff(r3["time"]) == 0)
    assert len(events) >= 2, r3["time"][events]
    assert np.array_equal(r2["time"], r3["time"])
    for n in outputs:
        assert np.array_equal(r2[n], r3[n]), n


def test_event_indicator_variables_read_in_both_interfaces(tmp_path):
    """fmi3GetFloat64 of event.stop_upper / event.stop_lower is deflection -/+ gap under Model
    Exchange and under Co-Simulation (the same functions; strict hosts read every variable);
    setting one is refused."""
    from fmpy.fmi3 import FMU3Model
    path = fmu3_archive("Seat")
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzip = extract(path, unzipdir=str(tmp_path / "seat3"))
    messages = []

    def log(env, status, category, message):
        messages.append((status, message.decode()))

    me = FMU3Model(guid=md.guid, unzipDirectory=unzip,
                   modelIdentifier=md.modelExchange.modelIdentifier, instanceName="seat3")
    me.instantiate(loggingOn=True, logMessage=log)
    me.setFloat64([vr["seat.stop_gap"]], [0.005])
    me.enterInitializationMode(startTime=0.0)
    me.setFloat64([vr["base.z"]], [0.003])
    me.exitInitializationMode()
    me.enterContinuousTimeMode()
    up, low, e = me.getFloat64([vr["event.stop_upper"], vr["event.stop_lower"], vr["seat.deflection"]])
    assert (up, low) == (e - 0.005, e + 0.005), (up, low, e)
    with pytest.raises(FMICallException):
        me.setFloat64([vr["event.stop_upper"]], [0.0])
    assert "event indicator" in messages[-1][1], messages[-1]
    me.terminate()
    me.freeInstance()
    cs = FMU3Slave(guid=md.guid, unzipDirectory=unzip,
                   modelIdentifier=md.coSimulation.modelIdentifier, instanceName="seat3cs")
    cs.instantiate(loggingOn=True, logMessage=log)
    cs.setFloat64([vr["seat.stop_gap"]], [0.005])
    cs.enterInitializationMode(startTime=0.0)
    cs.exitInitializationMode()
    cs.setFloat64([vr["base.z"]], [0.003])
    up, low, e = cs.getFloat64([vr["event.stop_upper"], vr["event.stop_lower"], vr["seat.deflection"]])
    assert (up, low) == (e - 0.005, e + 0.005), (up, low, e)
    cs.terminate()
    cs.freeInstance()
