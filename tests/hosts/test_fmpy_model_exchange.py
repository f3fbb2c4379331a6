"""FullCar.fmu under FMI 2.0 Model Exchange: fmpy integrates the states with its own solvers.

The reference is the Co-Simulation FMU with the exact first-order-hold state-space solver
(paper eq. 10, solver = 3) at h = 1 ms on the same built-in class E road at 10 m/s. Runs are 5 s
(CVODE) and 1 s (Euler) to keep CI short.
"""

from ctypes import c_double

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.validation import validate_fmu

from conftest import euler_steps

DURATION = 5.0
# Continuous states: 27, then the seat axes' meters (32; their derivatives 0 unless seat.axes = 1).
NX = 59
OUT = ["seat.a", "comfort.aw", "comfort.vdv", "comfort.mtvv", "tire_fr.force", "body.z"]


@pytest.fixture(scope="module")
def cs_reference(fmu_path):
    return simulate_fmu(fmu_path, stop_time=DURATION, output_interval=1e-3,
                        start_values={"solver": 3}, output=OUT)


@pytest.fixture(scope="module")
def me_cvode(fmu_path):
    return simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="CVode",
                        relative_tolerance=1e-8, stop_time=DURATION, output_interval=1e-3,
                        output=OUT)


def rel_rms(a, b):
    return np.sqrt(np.mean((a - b) ** 2)) / np.sqrt(np.mean(b ** 2))


def test_cvode_follows_the_state_space_solver(me_cvode, cs_reference):
    """seat.a within 0.1 % r.m.s. of Co-Simulation's state space at h = 1 ms, comfort.aw within
    0.5 % (the analogue Wk of ISO 2631-1 Annex A against the 1 kHz digital one)."""
    assert len(me_cvode) == len(cs_reference)
    np.testing.assert_allclose(me_cvode["time"], cs_reference["time"], atol=1e-12)
    for name, tol in [("seat.a", 1e-3), ("body.z", 1e-3), ("tire_fr.force", 1e-3)]:
        e = rel_rms(me_cvode[name], cs_reference[name])
        assert e < tol, f"{name}: {e:.2e} of its r.m.s."
    for name in ["comfort.aw", "comfort.vdv", "comfort.mtvv"]:
        me, cs = me_cvode[name][-1], cs_reference[name][-1]
        assert cs > 1.0 and abs(me / cs - 1) < 5e-3, f"{name}: {me} vs {cs}"


def test_euler_runs_and_converges_at_first_order(fmu_path, cs_reference):
    """fmpy's fixed-step Euler (its step is the output interval) runs the model; its error
    falls about linearly with the step, as a first-order method's must."""
    errors = []
    for h in [1e-3, 2.5e-4]:
        r = simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="Euler", step_size=h,
                         stop_time=1.0, output_interval=h, output=["seat.a", "comfort.aw"])
        assert np.all(np.isfinite(r["seat.a"])) and r["comfort.aw"][-1] > 0
        ref = np.interp(r["time"], cs_reference["time"], cs_reference["seat.a"])
        errors.append(rel_rms(r["seat.a"], ref))
    assert errors[1] < 0.05, errors
    assert 2.5 < errors[0] / errors[1] < 6, errors


def test_fmpy_validation_and_the_model_structure(fmu_path, md):
    assert validate_fmu(fmu_path) == []
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.providesDirectionalDerivative
    assert len(md.derivatives) == NX
    states = [d.variable.derivative.name for d in md.derivatives]
    assert states[0] == "state.seat.z" and "state.distance" in states
    # True dependencies: the seat's velocity rate does not see the wheels or the road.
    seat_v = next(d for d in md.derivatives if d.variable.name == "der(state.seat.v)")
    names = {v.name for v in seat_v.dependencies}
    assert "state.body.z" in names and "state.wheel_fr.z" not in names and "speed" not in names


def get(f, n):
    """fmpy's low-level getters fill a C array of n doubles."""
    a = (c_double * n)()
    f(a, n)
    return np.array(a)


def set_states(fmu, x):
    fmu.setContinuousStates((c_double * len(x))(*x), len(x))


def instantiate_me(fmu_path, unzipdir, md, name="me"):
    fmu = FMU2Model(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName=name)
    fmu.instantiate()
    return fmu


def initialized(fmu):
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()


@pytest.mark.parametrize("axes", [0, 1])
def test_directional_derivatives_equal_finite_differences(fmu_path, unzipdir, md, vrs, axes):
    """fmi2GetDirectionalDerivative (exact, from A, B of eq. 10 and the Wk, Wd, We state
    spaces) against central differences of fmi2GetDerivatives in every state, to 1e-6 of the
    column's largest entry, without and with the seat axes' meters."""
    fmu = instantiate_me(fmu_path, unzipdir, md)
    fmu.setInteger([vrs["seat.axes"]], [axes])
    initialized(fmu)
    nx = NX
    # Move off the equilibrium: half a second of explicit steps at 0.1 ms.
    euler_steps(fmu, nx, 0.0, 5000)
    x0 = get(fmu.getContinuousStates, nx)
    nominal = get(fmu.getNominalsOfContinuousStates, nx)
    ders = [d.variable.valueReference for d in md.derivatives]
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    for j in range(nx):
        jv = np.array(fmu.getDirectionalDerivative(ders, [states[j]], [1.0]))
        eps = 1e-6 * nominal[j]
        cols = []
        for s in (eps, -eps):
            x = x0.copy()
            x[j] += s
            set_states(fmu, x)
            cols.append(get(fmu.getDerivatives, nx))
        set_states(fmu, x0)
        fd = (cols[0] - cols[1]) / (2 * eps)
        scale = max(np.max(np.abs(jv)), 1e-300)
        assert np.all(np.abs(fd - jv) <= 1e-6 * np.maximum(scale, np.abs(fd))), (j, jv, fd)
    # The speed: der(state.distance) = speed.
    d = fmu.getDirectionalDerivative(ders, [vrs["speed"]], [1.0])
    assert d[16] == 1.0 and sum(abs(v) for v in d) == 1.0
    fmu.terminate()
    fmu.freeInstance()


def test_the_model_exchange_state_machine_refuses_calls_out_of_order(fmu_path, unzipdir, md, vrs):
    fmu = instantiate_me(fmu_path, unzipdir, md, "order")
    with pytest.raises(FMICallException):
        get(fmu.getDerivatives, NX)  # Instantiated
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        set_states(fmu, [0.0] * NX)  # InitializationMode
    fmu.exitInitializationMode()
    with pytest.raises(FMICallException):
        set_states(fmu, [0.0] * NX)  # EventMode
    with pytest.raises(FMICallException):
        fmu.completedIntegratorStep()  # EventMode
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    with pytest.raises(FMICallException):
        fmu.newDiscreteStates()  # ContinuousTimeMode
    with pytest.raises(FMICallException):
        set_states(fmu, [0.0] * (NX - 1))  # wrong nx
    with pytest.raises(FMICallException):
        set_states(fmu, [float("nan")] + [0.0] * (NX - 1))
    with pytest.raises(FMICallException):
        fmu.setReal([vrs["seat.m"]], [90.0])  # a fixed parameter after initialization
    fmu.setReal([vrs["speed"]], [12.0])  # an input: allowed
    fmu.terminate()
    assert np.all(np.isfinite(get(fmu.getContinuousStates, NX)))  # Terminated: readable
    with pytest.raises(FMICallException):
        fmu.setTime(1.0)  # Terminated
    fmu.freeInstance()


def test_coupled_configurations_are_refused_under_model_exchange(fmu_path, unzipdir, md, vrs):
    fmu = instantiate_me(fmu_path, unzipdir, md, "coupled")
    fmu.setupExperiment(startTime=0.0)
    fmu.setInteger([vrs["tire.coupling"]], [1])
    fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        fmu.exitInitializationMode()
    fmu.freeInstance()


def test_external_road_rates_drive_the_tire_damping(fmu_path, md):
    """road.source = 0, a 2 Hz sine under the left wheels with its rate in road.v_*: the tire
    force is kt (zr - zw) + ct (road.v - zw') with the rate given (Model Exchange has no input
    derivatives), and the ride follows the Co-Simulation driven by the same road with input
    derivatives. fmpy holds Model Exchange inputs over each output interval (it sets them at
    communication points only), a 0.5 ms lag at 1 ms: hence 2 % on seat.a."""
    t = np.arange(0.0, 2.0 + 1e-9, 1e-3)
    a, w = 0.01, 2 * np.pi * 2.0
    z, v = a * np.sin(w * t), a * w * np.cos(w * t)
    names = ["road.z_fl", "road.z_rl", "road.v_fl", "road.v_rl"]
    sig = np.array(list(zip(t, z, z, v, v)),
                   dtype=[("time", float)] + [(n, float) for n in names])
    out = ["seat.a", "tire_fl.force", "wheel_fl.road_v", "wheel_fl.road_z", "wheel_fl.z",
           "wheel_fl.v_z"]
    me = simulate_fmu(fmu_path, fmi_type="ModelExchange", relative_tolerance=1e-8, stop_time=2.0,
                      output_interval=1e-3, start_values={"road.source": 0}, input=sig,
                      output=out)
    np.testing.assert_allclose(me["wheel_fl.road_v"], v, atol=1e-12)
    kt, ct = 200000.0, 615.0
    f = kt * (me["wheel_fl.road_z"] - me["wheel_fl.z"]) + ct * (v - me["wheel_fl.v_z"])
    np.testing.assert_allclose(me["tire_fl.force"], f, rtol=1e-9, atol=1e-9 * np.max(np.abs(f)))
    # The reference: the CS state space with the rates as input derivatives at every step.
    slave = FMU2Slave_from(fmu_path)
    ref = []
    vr = {vv.name: vv.valueReference for vv in slave.md.modelVariables}
    s = slave.fmu
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setInteger([vr["road.source"], vr["solver"]], [0, 3])
    s.exitInitializationMode()
    ref.append(s.getReal([vr["seat.a"]])[0])
    for k in range(1, len(t)):
        s.setReal([vr["road.z_fl"], vr["road.z_rl"]], [z[k - 1]] * 2)
        s.setRealInputDerivatives([vr["road.z_fl"], vr["road.z_rl"]], [1, 1], [v[k - 1]] * 2)
        s.doStep(t[k - 1], 1e-3)
        ref.append(s.getReal([vr["seat.a"]])[0])
    s.terminate()
    s.freeInstance()
    e = rel_rms(me["seat.a"], np.array(ref))
    assert e < 0.02, e


class FMU2Slave_from:
    def __init__(self, fmu_path):
        from fmpy import extract, read_model_description
        self.md = read_model_description(fmu_path)
        d = extract(fmu_path)
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=d,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName="ref")
        self.fmu.instantiate()


def test_fmu_state_get_set_restores_the_states_and_the_sampled_meter(fmu_path, unzipdir, md, vrs):
    """canGetAndSetFMUstate under Model Exchange: a restored state continues bit for bit, and
    so does its serialized form deserialized into the same instance (canSerializeFMUstate)."""
    fmu = instantiate_me(fmu_path, unzipdir, md, "state")
    initialized(fmu)
    nx, t = NX, 0.0

    def run(t, n):
        return euler_steps(fmu, nx, t, n)

    t = run(t, 2000)
    saved = fmu.getFMUState()
    t1 = run(t, 2000)
    first = get(fmu.getContinuousStates, nx), fmu.getReal([vrs["comfort.mtvv"]])[0]
    fmu.setFMUState(saved)
    fmu.setTime(t)
    assert run(t, 2000) == t1
    again = get(fmu.getContinuousStates, nx), fmu.getReal([vrs["comfort.mtvv"]])[0]
    assert np.array_equal(first[0], again[0]) and first[1] == again[1] > 0
    blob = fmu.serializeFMUState(saved)
    fmu.setFMUState(fmu.deserializeFMUState(blob))
    fmu.setTime(t)
    assert run(t, 2000) == t1
    third = get(fmu.getContinuousStates, nx), fmu.getReal([vrs["comfort.mtvv"]])[0]
    assert np.array_equal(first[0], third[0]) and first[1] == third[1]
    fmu.freeFMUState(saved)
    fmu.terminate()
    fmu.freeInstance()


def test_default_experiment_runs_under_model_exchange(fmu_path, cs_reference):
    """fmpy's defaults (CVODE, the DefaultExperiment's 10 s and 10 ms output interval): the
    comfort verdict agrees with the Co-Simulation's over the first 5 s to 0.5 %."""
    r = simulate_fmu(fmu_path, fmi_type="ModelExchange", stop_time=DURATION,
                     output=["comfort.aw", "comfort.mtvv"])
    assert abs(r["comfort.aw"][-1] / cs_reference["comfort.aw"][-1] - 1) < 5e-3
    assert abs(r["comfort.mtvv"][-1] / cs_reference["comfort.mtvv"][-1] - 1) < 5e-3
