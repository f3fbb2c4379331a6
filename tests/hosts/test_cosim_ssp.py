"""The coupled systems as SSP 1.0 archives (written by `fullcar fmu`: FullCarSeat.ssp,
FullCarTires.ssp, FullCarTiresLiftOff.ssp) run by libcosim (libcosimpy), ecos (ecospy) and fmpy.ssp.

libcosim and ecos exchange in parallel after every step (Jacobi) and pass values only (no input
derivatives: zero-order hold of the forces in the FullCar; the Tire extrapolates hub and road
with their velocities). Their results converge to the monolithic FullCar as H shrinks and equal,
to round-off, those of the fmpy master of test_cosim_coupled.py run the same way.

fmpy.ssp 0.3.32 loads and runs the files (the SSD passes fmpy's schema validation) but applies no
ParameterBinding of the SSD (the test passes them as its `parameter_set`) and does no initial
exchange: every connector starts at 0.0 and is first exchanged after the first step, so the Seat
starts on a base at 0 that then jumps to the car's initial seat_mount.z: an xfail with that
reason.
"""

import math
import pathlib

import numpy as np
import pytest

from test_cosim_coupled import T_END, monolithic, rel, seat_system, tire_system

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMUS = ROOT / "target" / "fmu"
STEPS = [4e-3, 2e-3, 1e-3]
WHEELS = ["fr", "fl", "rr", "rl"]
# (ssp, observed instance, observed variable)
SYSTEMS = {"seat": ("FullCarSeat", "Seat1", "seat.a"), "tires": ("FullCarTires", "car", "seat.a")}
# Instance names of the Tires (not tire_fr..: FullCar has tire_fr.force, and OMSimulator strips a
# leading segment equal to the instance name).
TIRE = {w: f"Tire{w.upper()}" for w in WHEELS}


def ssp(name):
    path = FMUS / f"{name}.ssp"
    if not path.exists():
        pytest.fail(f"{path} missing: run `cargo build --release && cargo run --release -- fmu`")
    return str(path)


def run_libcosim(path, H, observe):
    """observe: [(instance, variable)]; returns one array per pair, the values after each step."""
    pytest.importorskip("libcosimpy")
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(path, step_size=int(round(H * 1e9)))  # nanoseconds
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    idx = []
    for inst, var in observe:
        i = ex.slave_index_from_instance_name(inst)
        vr = [v.reference for v in ex.slave_variables(i) if v.name.decode() == var]
        assert len(vr) == 1, (inst, var)
        idx.append((i, vr[0]))
    out = [[] for _ in observe]
    for _ in range(round(T_END / H)):
        assert ex.step()
        for k, (i, vr) in enumerate(idx):
            out[k].append(obs.last_real_values(i, [vr])[0])
    return [np.array(o) for o in out]


def run_ecos(path, H, observe):
    pytest.importorskip("ecospy")
    from ecospy import EcosSimulation

    out = [[] for _ in observe]
    with EcosSimulation(ssp_path=path, step_size=H) as sim:
        sim.init(parameter_set="initialValues")  # the name of the SSD's parameter sets
        for _ in range(round(T_END / H)):
            sim.step()
            for k, (inst, var) in enumerate(observe):
                out[k].append(sim.get_real(f"{inst}::{var}"))
        sim.terminate()
    return [np.array(o) for o in out]


def fmpy_parameter_set(path):
    """fmpy.ssp applies only the parameter_set it is given, with instance-prefixed names: the
    SSD's inline bindings, merged."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

    ssd = read_ssd(path)  # validates against the SSP 1.0 schema
    return ParameterSet(name="initialValues", parameters=[
        Parameter(name=f"{c.name}.{p.name}", type=p.type, value=p.value)
        for c in ssd.system.elements for b in c.parameterBindings
        for s in b.parameterValues for p in s.parameters])


def run_fmpy(path, H, observe):
    from fmpy.ssp.simulation import simulate_ssp

    r = simulate_ssp(path, stop_time=T_END, step_size=H, parameter_set=fmpy_parameter_set(path))
    n = round(T_END / H)
    return [r[f"{inst}.{var}"][:n] for inst, var in observe]


HOSTS = {"libcosim": run_libcosim, "ecos": run_ecos}


def fmpy_master(system, H):
    """The fmpy master exchanging as libcosim and ecos do: Jacobi, values only."""
    if system == "seat":
        return seat_system(H, "jacobi", hold=0, car_extrapolation=1)
    return tire_system(H, "jacobi", hold=0, extrapolation=1, accelerations=False,
                       car_extrapolation=1)[0]


@pytest.mark.parametrize("system", list(SYSTEMS))
@pytest.mark.parametrize("host", list(HOSTS))
def test_host_runs_ssp_and_converges_to_monolithic(host, system):
    name, inst, var = SYSTEMS[system]
    errs, agree = [], []
    for H in STEPS:
        got = HOSTS[host](ssp(name), H, [(inst, var)])[0]
        assert got.shape == (round(T_END / H),) and np.isfinite(got).all()
        errs.append(rel(got, monolithic(H)))
        agree.append(rel(got, fmpy_master(system, H)))
    orders = [math.log2(errs[i] / errs[i + 1]) for i in range(len(errs) - 1)]
    print(f"\n{host} {name}.ssp: " + ", ".join(f"H={H*1e3:g} ms err={e:.3e}" for H, e in zip(STEPS, errs))
          + " orders " + ", ".join(f"{p:.2f}" for p in orders)
          + "; vs fmpy master " + ", ".join(f"{a:.1e}" for a in agree))
    assert all(errs[i + 1] < errs[i] for i in range(len(errs) - 1)), errs
    assert orders[-1] > 0.7, orders
    # Values only, with the FullCar's first-order hold of the port forces (coupling.extrapolation
    # = 1 in the SSD): within 1 % at H = 1 ms (held forces: 0.44 % seat, 1.23 % tires).
    assert errs[-1] < 0.01, errs
    # Same exchange, same FMUs: the hosts reproduce the fmpy master to round-off, except the
    # seat.a that ecos reports: ecos reads after the exchange, and seat.a has direct feedthrough
    # from base.z and base.v_z, so it is re-evaluated on the car's new mount state; the master
    # and libcosim read it before, on the Seat's extrapolated base. The states agree (below);
    # the readings differ by 3e-3 of the r.m.s. at H = 4 ms, shrinking at order 2.
    if (host, system) == ("ecos", "seat"):
        assert agree[0] < 3e-3 and all(agree[i] > 3.0 * agree[i + 1] for i in range(2)), agree
    else:
        assert max(agree) < 1e-9, agree


@pytest.mark.parametrize("host", list(HOSTS))
def test_host_tires_within_one_percent_at_half_a_millisecond(host):
    H = 5e-4
    got = HOSTS[host](ssp("FullCarTires"), H, [("car", "seat.a")])[0]
    err = rel(got, monolithic(H))
    print(f"\n{host} FullCarTires.ssp: H=0.5 ms err={err:.3e}")
    assert err < 0.01, err


def test_libcosim_and_ecos_agree():
    """The motion and the exchanged values agree to round-off. The hosts read values at different moments of the exchange:
    libcosim's observer right after the step (the car's force input is the one it just used, the
    Tire's hub.f_z its extrapolated end-of-step force, the value then exchanged), ecos after the
    exchange (the car's input is that value, the Tire's force is re-evaluated on the new hub state);
    so libcosim's hub.f_z equals ecos' wheel_*.f_z."""
    H = 1e-3
    obs = ([("car", "seat.a")] + [("car", f"wheel_{w}.z") for w in WHEELS]
           + [("car", f"wheel_{w}.f_z") for w in WHEELS] + [(TIRE[w], "hub.f_z") for w in WHEELS])
    a = dict(zip(obs, run_libcosim(ssp("FullCarTires"), H, obs)))
    b = dict(zip(obs, run_ecos(ssp("FullCarTires"), H, obs)))

    def close(x, y, what):
        d = float(np.max(np.abs(x - y)) / np.sqrt(np.mean(y ** 2)))
        print(f"{what}: max |libcosim - ecos| / rms = {d:.1e}")
        assert d < 1e-9, (what, d)

    for key in obs[:5]:
        close(a[key], b[key], ".".join(key))
    for w in WHEELS:
        close(a[(TIRE[w], "hub.f_z")], b[("car", f"wheel_{w}.f_z")], f"{TIRE[w]}.hub.f_z exchanged")
    # The seat system: same states; libcosim's base.f_z is the force ecos' car then holds.
    obs = [("Seat1", "seat.z"), ("Seat1", "seat.v"), ("car", "seat_mount.z"), ("Seat1", "base.f_z"),
           ("car", "seat_mount.f_z")]
    a = dict(zip(obs, run_libcosim(ssp("FullCarSeat"), H, obs)))
    b = dict(zip(obs, run_ecos(ssp("FullCarSeat"), H, obs)))
    for key in obs[:3]:
        close(a[key], b[key], ".".join(key))
    close(a[("Seat1", "base.f_z")], b[("car", "seat_mount.f_z")], "Seat1.base.f_z exchanged")


@pytest.mark.parametrize("host", list(HOSTS))
def test_lift_off_ssp_never_pulls(host):
    """Class E at 20 m/s: the linear model's tire forces go negative (README-cosim); the lift-off
    tires' never do, and the wheels leave the road."""
    H = 1e-3
    obs = ([(TIRE[w], "hub.f_z") for w in WHEELS]
           + [(TIRE[w], "tire.lift_off_count") for w in WHEELS])
    out = HOSTS[host](ssp("FullCarTiresLiftOff"), H, obs)
    lin = HOSTS[host](ssp("FullCarTires"), H, obs[:4])
    forces, counts = np.array(out[:4]), [int(o[-1]) for o in out[4:]]
    print(f"\n{host}: lift-off episodes per wheel {counts}, min linear force {np.min(lin):.0f} N")
    assert (forces >= 0.0).all()
    assert (np.array(lin) < 0.0).any()
    assert sum(counts) > 0


def test_fmpy_ssp_loads_and_runs():
    for name, inst, var in SYSTEMS.values():
        got = run_fmpy(ssp(name), 1e-3, [(inst, var)])[0]
        assert got.shape == (round(T_END / 1e-3),) and np.isfinite(got).all()
    # Why it does not converge (below): no initial exchange. The Seat starts at 0 on a base that
    # fmpy sets to the car's seat_mount.z = z0 after the first step, so the seat spring then pulls
    # with k1 z0 (~1.6 kN for the road's initial height): seat.a ~ k1 z0 / m1, not ~1e-3 m/s2.
    a, z = run_fmpy(ssp("FullCarSeat"), 1e-3, [("Seat1", "seat.a"), ("car", "seat_mount.z")])
    jump = 98935.0 * z[0] / 100.0
    print(f"\nfmpy.ssp: seat.a after step 2 = {a[1]:.3f} m/s2, k1 z0 / m1 = {jump:.3f} m/s2")
    assert abs(z[0]) > 1e-3
    assert abs(a[1] - jump) < 0.05 * abs(jump)


@pytest.mark.xfail(strict=True, reason="fmpy.ssp 0.3.32 simulate_ssp does no initial exchange: "
                   "every connector is 0.0 until after the first step, so the Seat starts in "
                   "equilibrium on a base at 0 that then jumps to the car's initial seat_mount.z, "
                   "and the FullCar gets zero wheel forces over the first step")
def test_fmpy_ssp_converges_to_monolithic():
    H = 1e-3
    errs = {}
    for system, (name, inst, var) in SYSTEMS.items():
        errs[system] = rel(run_fmpy(ssp(name), H, [(inst, var)])[0], monolithic(H))
    print(f"\nfmpy.ssp at H = 1 ms: {errs}")
    assert max(errs.values()) < 0.015, errs
