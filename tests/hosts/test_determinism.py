"""The same parameters and seed give bit-identical outputs across runs and
across hosts (fmpy, libcosim; ecos: see its test). Bits are compared (float64 viewed as uint64), not values
within a tolerance. The FMU keeps its own step counter, so differently rounded communication
times cannot change the internal grid (the state)."""

import numpy as np
import pytest
from fmpy import simulate_fmu

H = 0.01
T = 5.0
N = int(round(T / H))
START = {"road.seed": 42, "road.class": 6, "seat.m": 85.0}
CHECK = ["seat.a", "body.z", "body.pitch", "wheel_rl.z", "tire_fr.force", "comfort.aw", "comfort.vdv"]


def bits(a):
    return np.ascontiguousarray(np.asarray(a, dtype=np.float64)).view(np.uint64)


def fmpy_run(fmu_path):
    r = simulate_fmu(fmu_path, output_interval=H, stop_time=T, start_values=START)
    return {n: np.asarray(r[n][1:]) for n in CHECK}


@pytest.fixture(scope="module")
def reference(fmu_path):
    return fmpy_run(fmu_path)


def test_fmpy_runs_are_bit_identical(fmu_path, reference):
    again = fmpy_run(fmu_path)
    for n in CHECK:
        assert np.array_equal(bits(again[n]), bits(reference[n])), n
    # A different seed is a different road: the comparison can fail.
    other = simulate_fmu(fmu_path, output_interval=H, stop_time=T, start_values={**START, "road.seed": 43})
    assert not np.array_equal(bits(other["seat.a"][1:]), bits(reference["seat.a"]))


def test_libcosim_is_bit_identical_to_fmpy(fmu_path, md, reference):
    pytest.importorskip("libcosimpy")
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    ex = CosimExecution.from_step_size(step_size=int(H * 1e9))
    slave = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="car"))
    assert ex.real_initial_value(slave, vr["seat.m"], START["seat.m"])
    for n in ("road.seed", "road.class"):
        assert ex.integer_initial_value(slave, vr[n], START[n])
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    out = {n: [] for n in CHECK}
    for _ in range(N):
        assert ex.step()
        for n, v in zip(CHECK, obs.last_real_values(slave, [vr[n] for n in CHECK])):
            out[n].append(v)
    for n in CHECK:
        assert np.array_equal(bits(out[n]), bits(reference[n])), n


def test_ecos_is_bit_identical_to_fmpy(fmu_path, reference):
    pytest.importorskip("ecospy")
    from ecospy import EcosSimulation, EcosSimulationStructure
    from ecospy.EcosParameterSet import EcosParameterSet

    st = EcosSimulationStructure()
    st.add_model("car", fmu_path)
    ps = EcosParameterSet()
    ps.add_real("car::seat.m", START["seat.m"])
    ps.add_int("car::road.seed", START["road.seed"])
    ps.add_int("car::road.class", START["road.class"])
    st.add_parameter_set("start", ps)
    out = {n: [] for n in CHECK}
    with EcosSimulation(structure=st, step_size=H) as sim:
        sim.init(parameter_set="start")
        assert sim.get_integer("car::road.seed") == START["road.seed"]
        for _ in range(N):
            sim.step()
            for n in CHECK:
                out[n].append(sim.get_real(f"car::{n}"))
    # The state and everything computed at grid points is bit-identical. Displacements are
    # interpolated to the host's communication time, and ecos passes t accumulated as t += h where
    # fmpy passes n * h: the last bits of t differ, so those outputs differ by v * dt ~ 1e-16 m
    # (known issue: snapping communication points to the internal grid would remove it).
    for n in ("seat.a", "comfort.aw", "comfort.vdv"):
        assert np.array_equal(bits(out[n]), bits(reference[n])), n
    for n in CHECK:
        diff = np.max(np.abs(np.asarray(out[n]) - reference[n])) / np.sqrt(np.mean(reference[n] ** 2))
        print(f"ecos vs fmpy, {n}: max |diff| / rms = {diff:.1e}")
        assert diff < 1e-12, n
