"""Right answers one step off the paper's path, through fmpy: comfort metrics at coarse internal
steps, held road inputs in all three solvers, a standing or reversing car, and the left/right
coherence model of the built-in road."""

import json
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT, Host, rms

FULLCAR = ROOT / "target" / "release" / "fullcar"
COMFORT = ["comfort.a_w", "comfort.aw", "comfort.mtvv", "comfort.vdv", "comfort.crest_factor",
           "comfort.A8", "comfort.aren", "comfort.vdvr"]
ROAD = ["road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"]


def run(unzipdir, md, stop, interval, start_values, output=None, inputs=None):
    return simulate_fmu(unzipdir, model_description=md, stop_time=stop, output_interval=interval,
                        start_values=start_values, output=output, input=inputs)


# --- comfort metrics at every solver.step ---------------------------------------------------------

# Largest |aw(h) / aw(1 ms) - 1| on 20 s of the paper's road (class E, 10 m/s): the meter runs at
# >= 1 kHz at any h, between grid points from each solver's own interpolant. What is left is the
# integrator's own error (Newmark's period elongation, central differences' lead) and, for the
# exact state-space form, the first-order hold of the road samples (content up to 28 Hz).
COARSE = [
    (1, 0.005, 0.015), (1, 0.01, 0.04),
    (2, 0.005, 0.015), (2, 0.01, 0.03),
    (3, 0.005, 0.004), (3, 0.01, 0.012), (3, 0.02, 0.04),
]


@pytest.fixture(scope="module")
def fine_aw(unzipdir, md):
    return {s: run(unzipdir, md, 20.0, 0.5, {"solver": s}, output=COMFORT) for s in (1, 2, 3)}


@pytest.mark.parametrize("solver,h,tol", COARSE)
def test_comfort_metrics_hold_at_coarse_internal_steps(unzipdir, md, fine_aw, solver, h, tol):
    r = run(unzipdir, md, 20.0, 0.5, {"solver": solver, "solver.step": h}, output=COMFORT)
    ref = fine_aw[solver]
    for name in COMFORT[1:]:
        assert np.all(np.isfinite(r[name])) and r[name][-1] > 0, name
    err = r["comfort.aw"][-1] / ref["comfort.aw"][-1] - 1
    print(f"solver {solver} h = {h}: aw {r['comfort.aw'][-1]:.4f} vs {ref['comfort.aw'][-1]:.4f} ({err:+.2%})")
    assert abs(err) < tol
    for name in ("comfort.mtvv", "comfort.vdv", "comfort.aren"):
        assert abs(r[name][-1] / ref[name][-1] - 1) < 2 * tol, name


def test_the_papers_step_gives_comfort_and_a_warning(md, unzipdir):
    h = Host(md, unzipdir, "paper-step")
    try:
        h.init(reals={"solver.step": 0.08825})
        warnings = [m for s, c, m in h.messages if s == 1]
        assert any("solver.step = 0.08825" in m and "too coarse" in m for m in warnings), h.messages
        h.step(0.1, 50)
        aw = h.get("comfort.aw", "comfort.aren")
        assert all(np.isfinite(aw)) and min(aw) > 0, aw
    finally:
        h.close()
    fine = Host(md, unzipdir, "fine-step")
    try:
        fine.init()
        assert not [m for s, c, m in fine.messages if s >= 1], fine.messages
    finally:
        fine.close()


# --- held road inputs: one semantics for all three solvers -----------------------------------------

FREQS = [1.0, 5.0, 9.0, 15.0, 20.0]


@pytest.fixture(scope="module")
def eq6_seat_accelerance(tmp_path_factory):
    """|seat q''| per metre of road under each wheel, from the library's frequency response of
    eq. 6 (k_tire = 200 kN/m, c_tire = 615 N s/m, Table 1), via `fullcar frf --json`."""
    out = tmp_path_factory.mktemp("frf")
    gains = {}
    for f in FREQS:
        p = subprocess.run([str(FULLCAR), "frf", "--json", "--fmin", str(f), "--fmax", str(2 * f),
                            "--points", "2", "--out", str(out)], capture_output=True, text=True, check=True)
        c = json.loads(p.stdout)["curves"]
        assert abs(c["f_hz"][0] / f - 1) < 1e-12
        for w in ("fr", "fl", "rr", "rl"):
            gains[(f, w)] = 10 ** (c["seat_acceleration_db"][w][0] / 20)
    return gains


def steady_amplitude(t, y, f, t_from):
    keep = t >= t_from
    t, y = t[keep], y[keep]
    w = 2 * np.pi * f
    basis = np.column_stack([np.cos(w * t), np.sin(w * t), np.ones_like(t)])
    c, *_ = np.linalg.lstsq(basis, y, rcond=None)
    return float(np.hypot(c[0], c[1]))


def held_sine_error(unzipdir, md, gains, solver, wheel, f, h, H=1e-3, amp=1e-3):
    """Relative error of the steady seat acceleration amplitude under amp sin(2 pi f t) at one wheel,
    the road set as values only at every communication point H (fmpy's input=...), against eq. 6."""
    stop = 12.0 if f < 2 else 6.0
    t = np.arange(0.0, stop + H / 2, H)
    sig = np.zeros(len(t), dtype=[("time", np.float64)] + [(n, np.float64) for n in ROAD])
    sig["time"] = t
    # A smooth 2 s onset; the fit starts 2 s before the end (6 s later at 1 Hz): transient gone.
    onset = np.where(t < 2.0, np.sin(np.pi * t / 4.0) ** 2, 1.0)
    sig[ROAD[wheel]] = amp * onset * np.sin(2 * np.pi * f * t)
    r = run(unzipdir, md, stop, H, {"road.source": 0, "solver": solver, "solver.step": h},
            output=["seat.a"], inputs=sig)
    got = steady_amplitude(r["time"], r["seat.a"], f, stop - 2.0) / amp
    return got / gains[(f, ROAD[wheel][-2:])] - 1


@pytest.mark.parametrize("solver", [1, 2, 3])
@pytest.mark.parametrize("wheel", range(4))
def test_held_road_inputs_follow_eq_6_in_every_solver(unzipdir, md, eq6_seat_accelerance, solver, wheel):
    """Held inputs at H = 1 ms, internal step h = 0.5 ms: the steady seat acceleration is within
    0.5 % of eq. 6's transfer function at 1-20 Hz in every solver (the tire damping acts on the
    held input's steps in all three; before, Newmark and central differences lost it: -1.5 % at
    9 Hz). At h = 1 ms the same holds except Newmark at 20 Hz (-0.57 %), whose own frequency
    warping, tan(w h / 2), is -0.4 % there on this steep curve; see the convergence test below."""
    errors = [held_sine_error(unzipdir, md, eq6_seat_accelerance, solver, wheel, f, 5e-4) for f in FREQS]
    print(f"solver {solver} {ROAD[wheel]}: " + ", ".join(f"{f:g} Hz {e:+.3%}" for f, e in zip(FREQS, errors)))
    assert max(abs(e) for e in errors) < 0.005, errors


def test_held_road_inputs_converge_with_the_internal_step(unzipdir, md, eq6_seat_accelerance):
    """The three solvers converge to the same answer, eq. 6's, as h shrinks (9 and 20 Hz, FL)."""
    for f in (9.0, 20.0):
        err = {h: [held_sine_error(unzipdir, md, eq6_seat_accelerance, s, 1, f, h) for s in (1, 2, 3)]
               for h in (1e-3, 2.5e-4)}
        print(f, err)
        for s in range(3):
            assert abs(err[2.5e-4][s]) < 0.002
            assert abs(err[2.5e-4][s]) < abs(err[1e-3][s]) or abs(err[1e-3][s]) < 0.001
        assert max(err[1e-3]) - min(err[1e-3]) < 0.01


def test_inputs_with_derivatives_are_used_as_given(md, unzipdir):
    """A ramp given with its exact rate (fmi2SetRealInputDerivatives) is the same road for Newmark
    whether set at every step or once: the rate is used as given, not re-estimated."""
    seat = []
    for every in (True, False):
        h = Host(md, unzipdir, f"ramp-{every}")
        try:
            h.init(ints={"road.source": 0, "solver": 1})
            rate = 0.01
            for k in range(200):
                if every or k == 0:
                    h.fmu.setReal([h.vr["road.z_fr"]], [rate * h.t])
                    h.fmu.setRealInputDerivatives([h.vr["road.z_fr"]], [1], [rate])
                h.step(0.01)
            seat.append(h.get("seat.a", "wheel_fr.road_v"))
        finally:
            h.close()
    np.testing.assert_allclose(seat[0], seat[1], rtol=1e-9, atol=1e-12)
    assert abs(seat[0][1] - 0.01) < 1e-12


# --- speed 0, sign changes, driving backwards -----------------------------------------------------

def test_a_standing_car_does_not_move(unzipdir, md):
    """speed = 0 on the built-in road from the start: the car stands in static equilibrium, exactly
    (every output constant, accelerations 0), and its comfort metrics are 0: no vibration."""
    r = run(unzipdir, md, 5.0, 0.01, {"speed": 0.0, "solver": 1})
    names = [v.name for v in md.modelVariables if v.causality == "output"]
    for n in names:
        assert np.all(r[n] == r[n][0]), n
    for n in ("seat.v", "seat.a", "body.a", "body.pitch_acc", "body.roll_acc") + tuple(COMFORT):
        assert np.all(r[n] == 0.0), n
    assert abs(r["body.z"][0]) > 1e-3  # standing on a road that is not flat at x = 0


@pytest.mark.parametrize("solver", [1, 2, 3])
def test_speed_crossing_zero_and_reversing_stays_physical(unzipdir, md, solver):
    """Speed 10 -> 0 -> -10 m/s during a run: the car decelerates to a stop (the motion decays), then
    reverses along the road it came on; seat acceleration stays of the forward drive's order."""
    t = np.arange(0.0, 12.0 + 1e-9, 0.01)
    speed = np.where(t < 4, 10.0, np.where(t < 8, 0.0, -10.0))
    sig = np.zeros(len(t), dtype=[("time", np.float64), ("speed", np.float64)])
    sig["time"], sig["speed"] = t, speed
    r = run(unzipdir, md, 12.0, 0.01, {"solver": solver}, output=["seat.a", "comfort.aw"], inputs=sig)
    a, tt = r["seat.a"], r["time"]
    assert np.all(np.isfinite(a))
    fwd = rms(a[(tt > 1) & (tt < 4)])
    stopped_late = rms(a[(tt > 7) & (tt < 8)])
    back = rms(a[(tt > 9)])
    assert stopped_late < 0.05 * fwd, (fwd, stopped_late)
    assert 0.3 * fwd < back < 3 * fwd, (fwd, back)
    assert 0 < r["comfort.aw"][-1] < 2 * fwd


def test_driving_backwards_the_rear_wheels_lead(unzipdir, md):
    """At a negative speed the car drives back along the road (x decreases): after the time the
    car takes to cover its wheelbase L, the front wheels are where the rear ones started."""
    start = {v.name: float(v.start) for v in md.modelVariables if v.name in ("geometry.lf", "geometry.lr")}
    wheelbase = start["geometry.lf"] + start["geometry.lr"]
    out = ["wheel_fr.road_z", "wheel_fl.road_z", "wheel_rr.road_z", "wheel_rl.road_z", "seat.a"]
    r = run(unzipdir, md, 1.0, 0.5, {"speed": -wheelbase / 0.5, "solver": 3}, output=out)
    assert abs(r["wheel_fr.road_z"][1] - r["wheel_rr.road_z"][0]) < 1e-9
    assert abs(r["wheel_fl.road_z"][1] - r["wheel_rl.road_z"][0]) < 1e-9
    assert abs(r["wheel_fr.road_z"][1] - r["wheel_fr.road_z"][0]) > 1e-4
    assert np.all(np.isfinite(r["seat.a"])) and np.any(r["seat.a"] != 0)


def test_negative_speed_out_of_range_is_refused(md, unzipdir):
    h = Host(md, unzipdir, "too-fast")
    try:
        h.init()
        with pytest.raises(Exception):
            h.fmu.setReal([h.vr["speed"]], [-300.0])
        assert any("speed" in m and "-300" in m for m in h.errors()), h.messages
    finally:
        h.close()


# --- road.coherence_model --------------------------------------------------------------------------

def test_coherence_model_changes_aw(unzipdir, md):
    """gamma read as the squared coherence makes the tracks more alike: less roll, lower aw
    (about 4.7 -> 4.15 m/s² on the paper's case); the default stays the ordinary coherence."""
    out = ["comfort.aw", "body.roll"]
    d = run(unzipdir, md, 60.0, 1.0, {"solver": 3}, output=out)
    o = run(unzipdir, md, 60.0, 1.0, {"solver": 3, "road.coherence_model": 0}, output=out)
    s = run(unzipdir, md, 60.0, 1.0, {"solver": 3, "road.coherence_model": 1}, output=out)
    assert d["comfort.aw"][-1] == o["comfort.aw"][-1]
    ratio = s["comfort.aw"][-1] / o["comfort.aw"][-1]
    print(f"aw ordinary {o['comfort.aw'][-1]:.3f}, squared {s['comfort.aw'][-1]:.3f} ({ratio - 1:+.1%})")
    assert 0.82 < ratio < 0.94
