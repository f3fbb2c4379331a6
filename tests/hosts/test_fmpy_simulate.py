"""Simulations through fmpy."""

import io
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import rms

H = 0.01


def test_defaults_reproduce_the_shipped_reference_result(fmu_path, output_names):
    r = simulate_fmu(fmu_path, output_interval=H)
    with zipfile.ZipFile(fmu_path) as z:
        text = z.read("resources/reference.csv").decode()
    header = text.splitlines()[0].split(",")
    data = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1)
    ref = {name: data[:, i] for i, name in enumerate(header)}
    assert len(r) == len(ref["time"]) == 1001
    assert np.allclose(r["time"], ref["time"], atol=1e-9)
    for n in output_names:
        assert np.all(np.isfinite(r[n])), n
        np.testing.assert_allclose(r[n], ref[n], rtol=1e-12, atol=1e-15, err_msg=n)
    assert rms(r["seat.a"]) > 0


@pytest.mark.parametrize("solver", [1, 2, 3])
def test_each_solver_runs(fmu_path, solver):
    r = simulate_fmu(fmu_path, output_interval=H, start_values={"solver": solver})
    assert np.all(np.isfinite(r["seat.a"])) and rms(r["seat.a"]) > 0


def test_the_three_solvers_agree(fmu_path):
    res = {s: simulate_fmu(fmu_path, output_interval=H, stop_time=5.0, start_values={"solver": s}) for s in (1, 2, 3)}
    ref = rms(res[3]["seat.a"])
    for s in (1, 2):
        err = rms(res[s]["seat.a"] - res[3]["seat.a"]) / ref
        print(f"solver {s} vs state space: seat.a r.m.s. difference {err:.2e}")
        assert err < 0.02, s


def test_geometry_lf_gives_paper_table_2_frequency(fmu_path):
    # Paper Table 2 (computed with lf = 1.50 m, see docs/domain.md section 1): f2 = 1.9389 Hz.
    r = simulate_fmu(fmu_path, stop_time=0.02, output_interval=H, start_values={"geometry.lf": 1.5},
                     output=["modal.f2"])
    assert abs(r["modal.f2"][-1] - 1.9389) < 1e-3


def _sine_road(t, v=10.0, wheelbase=1.55 + 1.98):
    """Front tracks: two harmonics; rear tracks: the same profile delayed by wheelbase / v."""
    def z(tt):
        return np.where(tt >= 0, 0.01 * np.sin(2 * np.pi * 1.5 * tt) + 0.002 * np.sin(2 * np.pi * 7.0 * tt), 0.0)
    zf, zr = z(t), z(t - wheelbase / v)
    return zf, zf, zr, zr


ROAD = ["road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"]


def _drive(h, dt, t_end, derivatives):
    """Sets the sine road at every communication point (and its exact derivative, or none so the
    FMU holds it) through fmpy's FMU2Slave; returns time and seat acceleration.
    (fmpy's own simulate_fmu(set_input_derivatives=True) sizes its derivative buffer for exactly 9
    inputs, so the loop is written here.)"""
    h.init(ints={"road.source": 0})
    vr = [h.vr[n] for n in ROAD]
    seat_a = h.vr["seat.a"]
    n = int(round(t_end / dt))
    ts, acc = [], []
    eps = 1e-6
    for k in range(n):
        t = k * dt
        z = [float(x) for x in _sine_road(np.array(t))]
        h.fmu.setReal(vr, z)
        if derivatives:
            zd = [(float(a) - float(b)) / (2 * eps) for a, b in zip(_sine_road(np.array(t + eps)), _sine_road(np.array(t - eps)))]
            h.fmu.setRealInputDerivatives(vr, [1] * 4, zd)
        h.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
        ts.append(t + dt)
        acc.append(h.fmu.getReal([seat_a])[0])
    return np.array(ts), np.array(acc)


def test_external_sine_road_matches_the_analytic_road_within_1_percent(host):
    """The road set from fmpy at H = 10 ms against the same road given at every
    internal step (H = h = 1 ms, from the formula): seat acceleration r.m.s. within 1 %."""
    t_end = 10.0
    _, a_ref = _drive(host("ref"), 0.001, t_end, True)
    _, a_ext = _drive(host("extrapolated"), H, t_end, True)
    _, a_held = _drive(host("held"), H, t_end, False)
    r_ref, r_ext, r_held = rms(a_ref), rms(a_ext), rms(a_held)
    print(f"seat.a rms: analytic road {r_ref:.5f} m/s2; H = 10 ms with input derivatives {r_ext:.5f} "
          f"(rel. diff {abs(r_ext / r_ref - 1):.2e}); H = 10 ms held {r_held:.5f} ({abs(r_held / r_ref - 1):.2e})")
    assert r_ref > 0.1
    assert abs(r_ext / r_ref - 1) < 0.01
