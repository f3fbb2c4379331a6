"""Coupled systems driven by a small fmpy master: FullCar (external seat) + Seat and
FullCar (external tires) + 4 Tire, fixed communication step H, Jacobi and Gauss-Seidel.

With the linear companions the coupled result converges to the monolithic FullCar (same internal
step) as H shrinks; the lift-off tire on an ISO 8608 class G road at 20 m/s never pulls.

Techniques compared (fmu/README-cosim.md has the table): zero- or first-order hold of the force in
the FullCar (foh: the companion's fmi2GetRealOutputDerivatives passed on with
fmi2SetRealInputDerivatives) and, for the Tire, held or extrapolated inputs (tire.extrapolation;
the hub acceleration is the FullCar's output derivative of wheel_*.v_z).
"""

import math
import pathlib

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMUS = ROOT / "target" / "fmu"
T_END = 2.0
SPEED = 20.0
H_INTERNAL = 2.5e-4
WHEELS = ["fr", "fl", "rr", "rl"]
_cache = {}


def load(name):
    if name not in _cache:
        path = FMUS / f"{name}.fmu"
        if not path.exists():
            pytest.fail(f"{path} missing: run `cargo build --release && cargo run --release -- fmu`")
        md = read_model_description(str(path))
        _cache[name] = (md, extract(str(path)), {v.name: v for v in md.modelVariables})
    return _cache[name]


class Slave:
    def __init__(self, name, inst, reals=None, ints=None):
        md, unz, self.vars = load(name)
        self.s = FMU2Slave(guid=md.guid, unzipDirectory=unz,
                           modelIdentifier=md.coSimulation.modelIdentifier, instanceName=inst)
        self.s.instantiate()
        self.s.setupExperiment(startTime=0.0)
        self.s.enterInitializationMode()
        for k, v in (reals or {}).items():
            self.set(k, v)
        for k, v in (ints or {}).items():
            self.s.setInteger([self.vars[k].valueReference], [v])

    def set(self, name, value):
        self.s.setReal([self.vars[name].valueReference], [value])

    def get(self, *names):
        return self.s.getReal([self.vars[n].valueReference for n in names])

    def done(self):
        self.s.terminate()
        self.s.freeInstance()


def car(seat, tires, cls=5, extrapolation=0):
    """extrapolation = 1: coupling.extrapolation, the FullCar continues port forces given without
    a rate with the slope of the last two values set."""
    return Slave("FullCar", f"car{seat}{tires}",
                 {"solver.step": H_INTERNAL, "speed": SPEED},
                 {"seat.coupling": seat, "tire.coupling": tires, "road.class": cls, "road.seed": 3,
                  "coupling.extrapolation": extrapolation})


_mono = {}


def monolithic(H, cls=5):
    if (H, cls) in _mono:
        return _mono[(H, cls)]
    c = car(0, 0, cls)
    c.s.exitInitializationMode()
    n = round(T_END / H)
    out = []
    for i in range(n):
        c.s.doStep(i * H, H)
        out.append(c.get("seat.a")[0])
    c.done()
    _mono[(H, cls)] = np.array(out)
    return _mono[(H, cls)]


def out_deriv(slave, name):
    """First time derivative of an output (fmi2GetRealOutputDerivatives, order 1)."""
    return slave.s.getRealOutputDerivatives([slave.vars[name].valueReference], [1])[0]


def set_deriv(slave, name, d):
    """Input derivative (fmi2SetRealInputDerivatives, order 1): the slave ramps the input."""
    slave.s.setRealInputDerivatives([slave.vars[name].valueReference], [1], [d])


def seat_system(H, scheme, hold=0, car_extrapolation=0):
    """hold = 1: the FullCar gets the seat force with its rate (the Seat's output derivative),
    a first-order hold over the step instead of a zero-order hold; car_extrapolation = 1: the
    FullCar estimates that rate itself from the last two values (coupling.extrapolation)."""
    c = car(1, 0, extrapolation=car_extrapolation)
    s = Slave("Seat", "seat")

    def base_to_seat(shift=0.0):
        # Gauss-Seidel: the car has already stepped; its state is Taylor-shifted back by `shift`
        # to the step start (the Seat extrapolates its base from the step start).
        z, v, a = c.get("seat_mount.z", "seat_mount.v_z", "seat_mount.a_z")
        s.set("base.z", z - v * shift + 0.5 * a * shift * shift)
        s.set("base.v_z", v - a * shift)
        s.set("base.a_z", a)

    def seat_to_car():
        c.set("seat_mount.f_z", s.get("base.f_z")[0])
        if hold:
            set_deriv(c, "seat_mount.f_z", out_deriv(s, "base.f_z"))

    base_to_seat()
    c.s.exitInitializationMode()
    s.s.exitInitializationMode()
    out = []
    for i in range(round(T_END / H)):
        t = i * H
        seat_to_car()  # the Seat's outputs refer to its extrapolated base at t
        if scheme == "jacobi":
            base_to_seat()
            c.s.doStep(t, H)
            s.s.doStep(t, H)
        else:
            c.s.doStep(t, H)
            base_to_seat(shift=H)
            s.s.doStep(t, H)
        out.append(s.get("seat.a")[0])
    c.done()
    s.done()
    return np.array(out)


def tire_system(H, scheme, cls=5, lift_off=0, hold=0, extrapolation=1, accelerations=True,
                car_extrapolation=0):
    """hold = 1: first-order hold of the forces in the FullCar from the Tire's output derivative
    dF/dt; extrapolation = 1: the Tire advances its inputs over the step (hub.z with hub.v_z,
    hub.v_z and road.v_z with their input derivatives, the FullCar's output derivatives of
    wheel_*.v_z and wheel_*.road_v (hub and road accelerations), unless
    accelerations is False: then no input derivative is set, as in libcosim and ecos);
    car_extrapolation = 1: coupling.extrapolation in the FullCar (values-only first-order hold)."""
    c = car(0, 1, cls, extrapolation=car_extrapolation)
    f0 = c.get(*[f"tire_{w}.f_static" for w in WHEELS])
    tires = []
    for w, f in zip(WHEELS, f0):
        k, d = (200000.0, 615.0)
        tires.append(Slave("Tire", f"tire_{w}", {"tire.k": k, "tire.c": d, "tire.preload": f},
                           {"tire.lift_off": lift_off, "tire.extrapolation": extrapolation}))

    def hub_to_tires(initialized=True):
        for w, t in zip(WHEELS, tires):
            for a, b in [(f"wheel_{w}.z", "hub.z"), (f"wheel_{w}.v_z", "hub.v_z"),
                         (f"wheel_{w}.road_z", "road.z"), (f"wheel_{w}.road_v", "road.v_z")]:
                t.set(b, c.get(a)[0])
            if initialized and accelerations:
                set_deriv(t, "hub.v_z", out_deriv(c, f"wheel_{w}.v_z"))
                set_deriv(t, "road.v_z", out_deriv(c, f"wheel_{w}.road_v"))

    def tires_to_car(initialized=True):
        for w, t in zip(WHEELS, tires):
            c.set(f"wheel_{w}.f_z", t.get("hub.f_z")[0])
            if hold and initialized:
                set_deriv(c, f"wheel_{w}.f_z", out_deriv(t, "hub.f_z"))

    hub_to_tires(initialized=False)
    tires_to_car(initialized=False)
    c.s.exitInitializationMode()
    for t in tires:
        t.s.exitInitializationMode()
    out, forces = [], []
    for i in range(round(T_END / H)):
        tt = i * H
        if scheme == "jacobi":
            tires_to_car()  # the Tires' outputs at t, before they see the car's state at t
            hub_to_tires()
        else:  # Gauss-Seidel: tires evaluated on the car's current state, then the car
            hub_to_tires()
            tires_to_car()
        forces.append([t.get("hub.f_z")[0] for t in tires])
        c.s.doStep(tt, H)
        for t in tires:
            t.s.doStep(tt, H)
        out.append(c.get("seat.a")[0])
    stats = [(t.get("tire.lift_off_count")[0], t.get("tire.lift_off_time")[0]) for t in tires]
    c.done()
    for t in tires:
        t.done()
    return np.array(out), np.array(forces), stats


def rel(a, b):
    return float(np.sqrt(np.mean((a - b) ** 2)) / np.sqrt(np.mean(b ** 2)))


STEPS = [4e-3, 2e-3, 1e-3]

# (system, scheme, options, whether < 1 % at H = 1 ms is claimed). "hold" rows: the Tire keeps
# its inputs as set (tire.extrapolation = 0), so in Jacobi its force lags a whole step.
CASES = [
    ("seat", "jacobi", {"hold": 0}, True),
    ("seat", "jacobi", {"hold": 1}, True),
    ("seat", "gauss-seidel", {"hold": 0}, True),
    ("seat", "gauss-seidel", {"hold": 1}, True),
    ("tires", "jacobi", {"hold": 0, "extrapolation": 0}, False),
    ("tires", "jacobi", {"hold": 1, "extrapolation": 0}, False),
    ("tires", "jacobi", {"hold": 0, "extrapolation": 1}, False),
    ("tires", "jacobi", {"hold": 1, "extrapolation": 1}, True),
    ("tires", "gauss-seidel", {"hold": 0, "extrapolation": 1}, False),
    ("tires", "gauss-seidel", {"hold": 1, "extrapolation": 1}, True),
    # Values only, as libcosim and ecos exchange, with the FullCar's own first-order hold.
    ("seat", "jacobi", {"hold": 0, "car_extrapolation": 1}, True),
    ("tires", "jacobi", {"hold": 0, "extrapolation": 1, "accelerations": False,
                         "car_extrapolation": 1}, True),
]


def case_id(case):
    system, scheme, opts, _ = case
    hold = "carfoh" if opts.get("car_extrapolation") else "foh" if opts["hold"] else "zoh"
    return "-".join([system, scheme, hold]
                    + ([] if system == "seat" else ["extrap" if opts["extrapolation"] else "held"])
                    + ([] if opts.get("accelerations", True) else ["noacc"]))


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_coupled_converges_to_monolithic(case):
    system, scheme, opts, claimed = case
    errs = []
    for H in STEPS:
        ref = monolithic(H)
        if system == "seat":
            got = seat_system(H, scheme, **opts)
        else:
            got = tire_system(H, scheme, **opts)[0]
        errs.append(rel(got, ref))
    orders = [math.log2(errs[i] / errs[i + 1]) for i in range(len(errs) - 1)]
    print(f"\n{case_id(case)}: " + ", ".join(f"H={H*1e3:g} ms err={e:.3e}" for H, e in zip(STEPS, errs))
          + " orders " + ", ".join(f"{p:.2f}" for p in orders))
    # < 1 % at H = 1 ms where claimed (fmu/README-cosim.md has the table); every scheme converges.
    if claimed:
        assert errs[-1] < 0.01, errs
    assert all(errs[i + 1] < errs[i] for i in range(len(errs) - 1)), errs
    assert orders[-1] > 0.7, orders


def test_lift_off_tires_on_class_g():
    H = 1e-3
    a_lin, f_lin, _ = tire_system(H, "gauss-seidel", cls=7, lift_off=0)
    a_nl, f_nl, stats = tire_system(H, "gauss-seidel", cls=7, lift_off=1)
    count = sum(s[0] for s in stats)
    airborne = sum(s[1] for s in stats)
    print(f"\nclass G, 20 m/s, {T_END} s: {count:.0f} lift-off episodes, {airborne:.3f} s airborne "
          f"(per wheel {[(int(c), round(d, 3)) for c, d in stats]})")
    assert (f_nl >= 0.0).all()
    assert count > 0
    assert (f_lin < 0.0).any()
    first = int(np.argmax((f_lin <= 0.0).any(axis=1)))
    assert first > 0
    np.testing.assert_array_equal(a_lin[:first], a_nl[:first])
