"""ModelStructure/InitialUnknowns declare what each output depends on at initialization, and the
FMUs keep to it: perturbing an input in Initialization Mode changes only the outputs that declare
it (for every configuration of road.source, seat.coupling and tire.coupling). Without these
declarations (no `dependencies`: "depends on every known") OMSimulator sees an algebraic loop
FullCar wheel_*.z/v_z/road_* -> Tire hub.f_z -> FullCar wheel_*.f_z at initialization."""

import itertools
import pathlib

import numpy as np
import pytest
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMUS = ROOT / "target" / "fmu"
WHEELS = ["fr", "fl", "rr", "rl"]


def load(name):
    path = FMUS / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} missing: run `cargo build --release && cargo run --release -- fmu`")
    md = read_model_description(str(path))
    return md, extract(str(path))


def declared(md):
    """output name -> set of input names it depends on at initialization (None: every known)."""
    out = {}
    for u in md.initialUnknowns:
        if u.variable.causality != "output":
            continue
        out[u.variable.name] = (None if u.dependencies is None
                                else {d.name for d in u.dependencies if d.causality == "input"})
    return out


_slaves = {}
MESSAGES = []


def _log(env, instance, status, category, message):
    MESSAGES.append((status, message.decode()))


# Own callbacks, alive for the whole module (the FMU calls the logger at initialization). With
# fmpy 0.3.32's default callbacks (its C logger proxy) the interpreter crashed in that call when
# libcosim, ecos and fmpy.ssp had run earlier in the same process; it ran clean in isolation.
CALLBACKS = fmi2CallbackFunctions()
CALLBACKS.logger = fmi2CallbackLoggerTYPE(_log)
CALLBACKS.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
CALLBACKS.freeMemory = fmi2CallbackFreeMemoryTYPE(free)


def slave(md, unz):
    """One loaded library per model, instances created and freed on it (fmpy's freeInstance would
    unload and reload the library for each of the hundreds of instances)."""
    if md.guid not in _slaves:
        _slaves[md.guid] = FMU2Slave(guid=md.guid, unzipDirectory=unz,
                                     modelIdentifier=md.coSimulation.modelIdentifier,
                                     instanceName="deps")
    return _slaves[md.guid]


def initial_outputs(md, unz, ints, reals, inputs):
    vr = {v.name: v for v in md.modelVariables}
    s = slave(md, unz)
    s.instantiate(callbacks=CALLBACKS, loggingOn=True)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for k, v in ints.items():
        s.setInteger([vr[k].valueReference], [v])
    for k, v in {**reals, **inputs}.items():
        s.setReal([vr[k].valueReference], [v])
    MESSAGES.clear()
    outs = [v for v in md.modelVariables if v.causality == "output"]
    vals = {}
    for v in outs:
        get = s.getReal if v.type == "Real" else s.getInteger
        vals[v.name] = get([v.valueReference])[0]
    s.exitInitializationMode()
    # With an external seat FullCar says at initialization that its comfort outputs are 0: a note
    # at OK (a lawful configuration is not a warning), shown because logging is on.
    external_seat = [m for st, m in MESSAGES if st == 0 and "seat.coupling = 1" in m]
    assert len(external_seat) == int(ints.get("seat.coupling", 0) == 1), MESSAGES
    assert not [m for st, m in MESSAGES if st != 0], MESSAGES
    vals_after = {v.name: (s.getReal if v.type == "Real" else s.getInteger)([v.valueReference])[0]
                  for v in outs}
    s.terminate()
    s.fmi2FreeInstance(s.component)  # keeps the library loaded (freeInstance would unload it)
    assert vals == vals_after  # Initialization Mode shows what the run starts from
    return vals


def check_model(name, configs, inputs, perturb):
    md, unz = load(name)
    deps = declared(md)
    found = {}
    for ints, reals in configs:
        base = initial_outputs(md, unz, ints, reals, inputs)
        for u in inputs:
            moved = initial_outputs(md, unz, ints, reals, {**inputs, u: inputs[u] + perturb[u]})
            for o, x in base.items():
                if moved[o] != x:
                    found.setdefault(o, set()).add(u)
                    assert deps[o] is None or u in deps[o], (
                        f"{name} {ints}: {o} changes with {u} at initialization, declared {deps[o]}")
    return deps, found


def test_fullcar_outputs_depend_at_initialization_only_on_the_inputs_they_declare():
    ints = [dict(zip(["road.source", "seat.coupling", "tire.coupling"], c))
            for c in itertools.product([0, 1], repeat=3)]
    configs = [(i, {"speed": 20.0}) for i in ints]
    inputs = {"speed": 20.0, "seat_mount.f_z": 10.0,
              **{f"road.z_{w}": 0.01 * (k + 1) for k, w in enumerate(WHEELS)},
              **{f"wheel_{w}.f_z": 9000.0 + 100 * k for k, w in enumerate(WHEELS)}}
    perturb = {u: (1.0 if u == "speed" else 1e-3 if u.startswith("road") else 50.0) for u in inputs}
    deps, found = check_model("FullCar", configs, inputs, perturb)
    # A few outputs by name: the tire forces follow their own wheel's force input only, the hub
    # kinematics and the road under the wheels (the Tires' inputs) no port force.
    for w in WHEELS:
        assert f"wheel_{w}.f_z" in deps[f"tire_{w}.force"]
        assert not {f"wheel_{o}.f_z" for o in WHEELS if o != w} & deps[f"tire_{w}.force"]
        assert f"wheel_{w}.f_z" in found[f"tire_{w}.force"]  # the declaration is needed
        for o in [f"wheel_{w}.z", f"wheel_{w}.v_z", f"wheel_{w}.road_z", f"wheel_{w}.road_v"]:
            assert not any(d.endswith(".f_z") for d in deps[o]), (o, deps[o])
        assert deps[f"wheel_{w}.v_z"] == set()
    assert deps["seat_mount.z"] == {f"road.z_{w}" for w in WHEELS}
    assert deps["comfort.aw"] == set() and deps["seat.v"] == set()
    assert "speed" in found["wheel_fr.road_v"] and "seat_mount.f_z" in found["body.a"]
    assert all(d is not None for d in deps.values())


def test_seat_and_comfort_outputs_at_initialization():
    # The Seat starts in equilibrium on its base: force, acceleration, deflection are 0 there.
    deps, found = check_model(
        "Seat", [({}, {})], {"base.z": 0.01, "base.v_z": 0.1, "base.a_z": 1.0},
        {"base.z": 1e-3, "base.v_z": 1e-2, "base.a_z": 1.0})
    assert deps["base.f_z"] == set() and deps["seat.z"] == {"base.z"}
    assert found["seat.z"] == {"base.z"} and "base.f_z" not in found
    deps, found = check_model("Comfort", [({}, {})], {"acceleration": 1.0}, {"acceleration": 1.0})
    assert all(d == set() for d in deps.values()) and not found
