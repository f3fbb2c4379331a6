"""FullCar.fmu under Model Exchange with nonlinear elements (an asymmetric front damper, front
bump stops that engage, a tabulated seat spring), integrated by fmpy's CVode with the FMU's event
indicators, against an independent Python integration of the same car (nonlinear_reference:
eq. 6 from Table 1's parameters with each element's whole force law, scipy's DOP853 at rtol
1e-10) on a kerb drive: road.source = 0 with the right wheels stepping up 6 cm and the left 3 cm,
front then rear (fmpy input events; the road is constant between them, so fmpy's inputs are
exact).

Measured (FMI 2.0 and 3.0 alike, CVode rtol 1e-10, 2 s): seat and body accelerations within
3.9e-8 m/s2 of the reference (peaks 11.3 and 3.2 m/s2: 3.4e-9 of the peak), displacements and
angles within 9e-11; the 14 contact and release times of the front bump stops located by the
event indicators within 1.4e-8 s of solve_ivp's events on the same switching function; with the
default (linear) elements seat.a within 5.8e-8 m/s2. The tolerances below are 13 to 35 times
these: both integrators run at rtol 1e-10 with absolute tolerances near 1e-12 in the
displacements, and their global errors are some hundred times their local tolerance.
"""

from ctypes import c_double

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Model, FMU3Slave

from conftest import fmu2_archive, fmu3_archive
from nonlinear_reference import Car, defaults, road_input

T = 2.0
DT = 1e-3
# The kerbs: (time, road height steps FR, FL, RR, RL); the rear wheels meet them 0.7 s later.
STEPS = [(0.2, [0.06, 0, 0, 0]), (0.25, [0, 0.03, 0, 0]), (0.9, [0, 0, 0.06, 0]),
         (0.95, [0, 0, 0, 0.03])]
# Bump stops 1 cm from the static position with a damped contact.
STOPS = {"front.bump_stop_gap": 0.01, "front.bump_stop_k": 3e5, "front.bump_stop_c": 2000.0}
# A seat spring of Table 1's 98935 N/m over 2 mm of compression, 200 kN/m beyond, 60 kN/m in
# extension (breakpoints at -2 mm and 0).
SEAT_SPRING = {"seat.spring_points": 4, "seat.spring_x1": -0.05, "seat.spring_x2": -0.002,
               "seat.spring_x3": 0.0, "seat.spring_x4": 0.05,
               "seat.spring_f1": -0.002 * 98935 - 0.048 * 2e5, "seat.spring_f2": -0.002 * 98935,
               "seat.spring_f3": 0.0, "seat.spring_f4": 0.05 * 60000}
NONLINEAR = {"road.source": 0, "front.rebound_ratio": 3.0, **STOPS, **SEAT_SPRING}
OUT = ["seat.a", "body.a", "seat.z", "body.z", "body.pitch", "body.roll"]
# Reference columns: (output, q'' or q, index).
COLUMNS = [("seat.a", "qdd", 0), ("body.a", "qdd", 1), ("seat.z", "q", 0), ("body.z", "q", 1),
           ("body.pitch", "q", 2), ("body.roll", "q", 3)]
ACC_TOL = 1e-7   # of the peak (7.6e-9 measured, body.a)
DISP_TOL = 3e-9  # m, rad (9e-11 measured)
EVENT_TOL = 3e-7  # s (1.4e-8 measured)
GRID = [round(k * DT, 12) for k in range(1, int(round(T / DT)))]


def archive(version):
    return fmu2_archive("FullCar") if version == 2 else fmu3_archive("FullCar")


def me_run(version, start, step_finished=None):
    return simulate_fmu(archive(version), fmi_type="ModelExchange", solver="CVode",
                        relative_tolerance=1e-10, stop_time=T, output_interval=DT,
                        start_values=start, input=road_input(STEPS, T), output=OUT,
                        step_finished=step_finished)


def reference(start, events=()):
    p = defaults(read_model_description(fmu2_archive("FullCar")))
    p.update({k: float(v) for k, v in start.items()})
    car = Car(p)
    t, q, qd, qdd, crossings = car.run(STEPS, T, GRID, events=[e(car) for e in events])
    return car, {"t": t, "q": q, "qd": qd, "qdd": qdd}, crossings


def state_events(result):
    """The times fmpy recorded off the output grid: the located state events."""
    t = result["time"]
    off = np.abs(t / DT - np.round(t / DT)) > 1e-6
    return np.unique(t[off])


def at_reference_times(result, ref):
    """The FMU's rows at the reference's times (the last row of a time fmpy recorded twice)."""
    index = {round(float(x), 9): i for i, x in enumerate(result["time"])}
    return np.array([index[round(float(x), 9)] for x in ref["t"]])


def assert_matches(result, ref):
    rows = at_reference_times(result, ref)
    for name, kind, i in COLUMNS:
        want, got = ref[kind][:, i], result[name][rows]
        err = np.max(np.abs(got - want))
        tol = ACC_TOL * np.max(np.abs(want)) if kind == "qdd" else DISP_TOL
        assert err < tol, f"{name}: {err:.3e} from the reference (tolerance {tol:.1e})"


def fr_bump(car):
    return lambda t, y: car.bump_switches(y)[0]


def fl_bump(car):
    return lambda t, y: car.bump_switches(y)[1]


@pytest.fixture(scope="module")
def nonlinear_reference():
    return reference(NONLINEAR)


@pytest.mark.parametrize("version", [2, 3])
def test_a_nonlinear_drive_matches_the_independent_integration(version, nonlinear_reference):
    car, ref, _ = nonlinear_reference
    assert_matches(me_run(version, NONLINEAR), ref)
    # Every element acts: the stops close, the front damper works in bump and in rebound, the
    # seat spring passes its breakpoints; the linearised car moves otherwise.
    s, v = (np.array([car.rows @ x for x in ref[k]]) for k in ("q", "qd"))
    assert s[:, 1].min() < -0.01 and s[:, 2].min() < -0.01, "front bump stops engaged"
    assert v[:, 1].min() < -0.1 and v[:, 1].max() > 0.1, "front damper in bump and rebound"
    assert s[:, 0].min() < -0.002 and s[:, 0].max() > 0.0, "seat spring on three segments"


def test_the_elements_change_the_drive(nonlinear_reference):
    _, ref, _ = nonlinear_reference
    linear = me_run(2, {"road.source": 0})
    rows = at_reference_times(linear, ref)
    assert np.max(np.abs(linear["seat.a"][rows] - ref["qdd"][:, 0])) > 0.5


@pytest.mark.parametrize("version", [2, 3])
def test_the_stop_contacts_are_located_at_the_reference_event_times(version):
    start = {"road.source": 0, **STOPS}
    _, ref, (fr, fl) = reference(start, events=[fr_bump, fl_bump])
    want = np.sort(np.concatenate([fr, fl]))
    assert len(want) >= 4, f"the front stops close and open: {want}"
    got = state_events(me_run(version, start))
    # The front bump stops are the only indicators that can change sign here.
    assert len(got) == len(want), f"fmpy {got} vs solve_ivp {want}"
    err = np.max(np.abs(got - want))
    assert err < EVENT_TOL, f"event times differ by {err:.2e} s: {got} vs {want}"


@pytest.mark.parametrize("version", [2, 3])
def test_with_default_elements_no_indicator_moves_and_the_linear_car_is_run(version):
    seen = []

    n = read_model_description(archive(version)).numberOfEventIndicators
    assert n == 90, "five elements of 18 switching slots"

    def indicators(time, recorder):
        fmu = recorder.fmu
        z = (c_double * n)()
        fmu.getEventIndicators(z, n)
        seen.append(list(z))
        return True

    result = me_run(version, {"road.source": 0}, step_finished=indicators)
    assert len(state_events(result)) == 0
    # Every indicator is the constant 1 the FMU documents for an unused slot, at every step.
    assert len(seen) > 100 and np.all(np.array(seen) == 1.0)
    _, ref, _ = reference({"road.source": 0})
    assert_matches(result, ref)


def test_fmi3_reads_the_indicators_in_both_interfaces(tmp_path):
    """fmi3GetFloat64 of event.* is the switching functions of the state under Model Exchange
    (at the start, at rest on a level road: s = s' = 0) and the constant 1 of the unused slots
    under Co-Simulation's linear car; setting one is refused."""
    path = fmu3_archive("FullCar")
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzip = extract(path, unzipdir=str(tmp_path / "fullcar3"))
    names = ["event.suspension_fr.bump_stop", "event.suspension_fr.rebound_stop",
             "event.suspension_fl.damper[1]", "event.suspension_rr.damper[1]",
             "event.seat.spring[1]", "event.seat.spring[2]", "event.seat.spring[3]"]
    me = FMU3Model(guid=md.guid, unzipDirectory=unzip,
                   modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
    me.instantiate()
    for k, v in NONLINEAR.items():
        if isinstance(v, int):
            me.setInt32([vr[k]], [v])
        else:
            me.setFloat64([vr[k]], [v])
    me.enterInitializationMode(startTime=0.0)
    me.exitInitializationMode()
    me.enterContinuousTimeMode()
    got = me.getFloat64([vr[n] for n in names])
    # -s - gap; unused; s' of the 3:1 front damper; the rear damper is symmetric (unused); the
    # seat spring's breakpoints s + 0.002 and s; its third slot is unused (two breakpoints).
    assert got == [-0.01, 1.0, 0.0, 1.0, 0.002, 0.0, 1.0], got
    with pytest.raises(FMICallException):
        me.setFloat64([vr[names[0]]], [0.0])
    me.terminate()
    me.freeInstance()
    cs = FMU3Slave(guid=md.guid, unzipDirectory=unzip,
                   modelIdentifier=md.coSimulation.modelIdentifier, instanceName="cs")
    cs.instantiate()
    cs.enterInitializationMode(startTime=0.0)
    cs.exitInitializationMode()
    cs.doStep(0.0, 0.01)
    indicators = [u.variable.valueReference for u in md.eventIndicators]
    assert len(indicators) == 90
    assert cs.getFloat64(indicators) == [1.0] * 90
    cs.terminate()
    cs.freeInstance()


def test_a_nonlinear_car_has_no_stationary_expectation(tmp_path):
    """expected.* is the stationary method of the linear car: with nonlinear elements on the
    built-in road (which the linear car would have one for) it reads 0 with expected.valid = 0,
    at OK, rather than the linearisation's answer."""
    from fmpy.fmi2 import FMU2Model
    path = fmu2_archive("FullCar")
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzip = extract(path, unzipdir=str(tmp_path / "fullcar"))
    read = ["expected.valid", "expected.aw"]
    for start, valid in [({}, 1.0), ({"front.rebound_ratio": 3.0}, 0.0)]:
        me = FMU2Model(guid=md.guid, unzipDirectory=unzip,
                       modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
        me.instantiate()
        for k, v in start.items():
            me.setReal([vr[k]], [v])
        me.setupExperiment(startTime=0.0)
        me.enterInitializationMode()
        me.exitInitializationMode()
        got = me.getReal([vr[n] for n in read])
        assert got[0] == valid, (start, got)
        assert (got[1] > 0.1) == (valid == 1.0), (start, got)
        me.terminate()
        me.freeInstance()
