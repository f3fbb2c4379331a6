"""Strict hosts (strict_host.py: every call must return OK, every declared variable is read after
initialization and every step, as Reference-FMUs' fmusim does): every archive, 4 models x FMI
2.0 and 3.0 x Co-Simulation and Model Exchange, with inputs set before each derivative
evaluation and without, and every SSP system `fullcar fmu` writes, run through its coupling as
libcosim and ecos run it. Any warning fails the test (OMSimulator and fmucontainer stop on
fmi2Warning from fmi2ExitInitializationMode or fmi2DoStep)."""

import math

import pytest
from fmpy import extract

from conftest import FMU3_DIR, MODELS, ROOT
from strict_host import run, run_ssp

FMUS = ROOT / "target" / "fmu"
H = 1e-3
STEPS = 200


def archive(model, version):
    p = (FMUS if version == 2 else FMU3_DIR) / f"{model}.fmu"
    if not p.exists():
        pytest.fail(f"{p} missing: run `cargo build --release && cargo run --release -- fmu` first")
    return str(p)


def seat_base(t):
    """A 2 Hz base motion of 1 cm that reaches the 5 mm end stop (events under ME)."""
    w = 2 * math.pi * 2.0
    return {"base.z": 0.02 * math.sin(w * t), "base.v_z": 0.02 * w * math.cos(w * t),
            "base.a_z": -0.02 * w * w * math.sin(w * t)}


def tire_road(t):
    """A 3 Hz road of 12 cm under a hub at rest (the preload is used up at 8.6 cm): the tire
    lifts off and lands (events under ME)."""
    w = 2 * math.pi * 3.0
    return {"road.z": -0.12 * math.sin(w * t), "road.v_z": -0.12 * w * math.cos(w * t)}


def comfort_input(t):
    return {"acceleration": math.sin(2 * math.pi * 5.0 * t)}


def fullcar_speed(t):
    return {"speed": 10.0 + t}


CASES = {
    "FullCar": ({}, fullcar_speed),
    "Seat": ({"seat.stop_gap": 0.005}, seat_base),
    "Tire": ({"tire.lift_off": 1}, tire_road),
    "Comfort": ({}, comfort_input),
}

# The variables that must move from their start in a run of each model (no variable reads 0
# with OK where the model has a value): states and derivatives of each kind.
MOVING = {
    "FullCar": ["state.body.z", "der(state.body.z)", "state.wheel_fr.v_shifted",
                "der(state.wheel_fr.v_shifted)", "state.wk[1]", "der(state.wk[8])",
                "state.aw2_integral", "der(state.aw4_integral)", "state.distance"],
    "Seat": ["state.seat.z", "der(state.seat.v)", "state.wk[3]", "der(state.wk[8])",
             "state.aw2_integral", "der(state.aw2_integral)"],
    "Tire": ["state.airborne_time"],
    "Comfort": [],
}


@pytest.fixture(scope="module")
def unzipped(tmp_path_factory):
    cache = {}

    def get(model, version):
        if (model, version) not in cache:
            cache[(model, version)] = extract(
                archive(model, version),
                unzipdir=str(tmp_path_factory.mktemp(f"{model}{version}")))
        return cache[(model, version)]

    return get


def _interfaces(model):
    return ["CS", "ME"] if model != "Comfort" else ["CS"]


@pytest.mark.parametrize("set_inputs", [True, False], ids=["inputs-each-eval", "inputs-once"])
@pytest.mark.parametrize("interface", ["CS", "ME"])
@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("model", MODELS)
def test_every_call_returns_ok(model, version, interface, set_inputs, unzipped):
    if interface not in _interfaces(model):
        pytest.skip(f"{model} has no Model Exchange interface")
    params, inputs = CASES[model]
    rows = run(archive(model, version), interface, unzipped(model, version), STEPS, H,
               params=params, inputs=inputs, set_inputs=set_inputs)
    assert len(rows) == STEPS + 1
    names = [n for n in MOVING[model] if n in rows[0]]
    # FMI 3.0 writes the states under the same names.
    assert len(names) == len(MOVING[model]), (set(MOVING[model]) - set(rows[0]))
    if not set_inputs and interface == "ME" and model != "FullCar":
        return  # inputs held at their t = 0 values: the companions may stay at rest
    for n in names:
        values = [r[n] for r in rows]
        assert any(v != values[0] for v in values), f"{model} {interface}: {n} never moves"


@pytest.mark.parametrize("model", ["FullCar", "Seat", "Tire"])
@pytest.mark.parametrize("version", [2, 3])
def test_co_simulation_states_are_the_model_exchange_ones(model, version, unzipped):
    """The Co-Simulation's state.* follow the Model Exchange ones run on the same inputs (forward
    Euler at 0.1 ms there): the same physical quantities, to the solvers' difference (measured:
    at most 3.6 % of the largest value for FullCar, 4.0 % for the Seat, 0.9 % for the Tire; the
    Wk states differ by the prewarped filter's error, README-fmu.md)."""
    params, inputs = CASES[model]
    cs = run(archive(model, version), "CS", unzipped(model, version), 100, 1e-3,
             params=params, inputs=inputs)
    me = run(archive(model, version), "ME", unzipped(model, version), 1000, 1e-4,
             params=params, inputs=inputs)[::10]
    states = [n for n in cs[0] if n.startswith("state.")]
    assert states
    for n in states:
        a = [r[n] for r in cs]
        b = [r[n] for r in me]
        scale = max(max(abs(x) for x in b), 1e-12)
        err = max(abs(x - y) for x, y in zip(a, b))
        assert err <= 0.05 * scale, f"{model}: {n} differs by {err} of {scale}"


SYSTEMS = ["FullCarSeat", "FullCarSeatComfort", "FullCarTires", "FullCarTiresLiftOff"]


@pytest.mark.parametrize("system", SYSTEMS)
def test_ssp_system_runs_strictly(system, tmp_path):
    path = FMUS / f"{system}.ssp"
    if not path.exists():
        pytest.fail(f"{path} missing: run `cargo run --release -- fmu` first")
    out, h, _ = run_ssp(str(path), tmp_path, 0.2, observe=[("car", "seat.z")])
    assert len(out[("car", "seat.z")]) == round(0.2 / h)


WHEELS = ["fr", "fl", "rr", "rl"]


@pytest.mark.parametrize("system", ["FullCarTires", "FullCarTiresLiftOff"])
def test_external_tire_forces_are_the_partners(system, tmp_path):
    """With external tires the forces on the car are the Tires': at every communication point
    FullCar's dynamic tire_X.force plus its static load tire_X.f_static is the total hub.f_z
    TireX gave the exchange;
    FullCar's lift-off statistics describe those forces (with tire.lift_off = 1 they never go below
    zero: tire.min_force >= 0, no FullCar lift-off event, although the Tires do lift off)."""
    path = FMUS / f"{system}.ssp"
    obs = ([("car", f"tire_{w}.force") for w in WHEELS]
           + [("car", f"tire_{w}.f_static") for w in WHEELS]
           + [(f"Tire{w.upper()}", "hub.f_z") for w in WHEELS]
           + [(f"Tire{w.upper()}", "tire.lift_off_time") for w in WHEELS]
           + [("car", "tire.min_force"), ("car", "tire.lift_off_count")])
    out, h, sent = run_ssp(str(path), tmp_path, 1.0, observe=obs)
    for w in WHEELS:
        car = [f + s for f, s in zip(out[("car", f"tire_{w}.force")], out[("car", f"tire_{w}.f_static")])]
        tire = sent[(f"Tire{w.upper()}", "hub.f_z")]
        err = max(abs(a - b) for a, b in zip(car, tire))
        assert err <= 1e-9 * max(abs(x) for x in tire), (w, err)
    lifted = sum(out[(f"Tire{w.upper()}", "tire.lift_off_time")][-1] for w in WHEELS)
    if system == "FullCarTiresLiftOff":
        assert lifted > 0, "the lift-off system must lift a wheel off within 1 s"
        assert min(out[("car", "tire.min_force")]) >= 0.0
        assert out[("car", "tire.lift_off_count")][-1] == 0


def test_libcosim_lift_off_system_never_pulls_a_wheel():
    """libcosim (values only, FullCar extrapolating the forces, coupling.extrapolation = 1) at
    H = 0.25 ms on FullCarTiresLiftOff.ssp: where a Tire is airborne at 0 N, FullCar's
    extrapolated total force stops at 0 instead of pulling (it reached -248 N before)."""
    from test_cosim_ssp import run_libcosim, ssp

    obs = [("car", "tire.min_force"), ("car", "tire.lift_off_time")]
    obs += [(f"Tire{w.upper()}", "tire.lift_off_time") for w in WHEELS]
    mins, car_time, *tire_times = run_libcosim(ssp("FullCarTiresLiftOff"), 2.5e-4, obs)
    assert max(t[-1] for t in tire_times) > 0
    assert mins.min() >= 0.0, mins.min()
    assert car_time[-1] == 0.0
