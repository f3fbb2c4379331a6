"""Wheel lift-off of FullCar's linear tires through fmpy: the total tire force (static load +
dynamic force) below zero is counted (tire.lift_off_count), timed (tire.lift_off_time) and reported
once with fmi2Warning."""

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave


def run(fmu_path, road_class, speed, stop=5.0):
    messages = []

    def logger(component, instance, status, category, message):
        messages.append((status, message.decode()))

    r = simulate_fmu(
        fmu_path,
        stop_time=stop,
        output_interval=1e-3,
        start_values={"road.class": road_class, "speed": speed},
        output=["tire.lift_off_count", "tire.lift_off_time", "tire.min_force"]
        + [f"tire_{w}.force" for w in ("fr", "fl", "rr", "rl")],
        logger=logger,
        debug_logging=False,
    )
    return r, messages


def static_loads(fmu_path):
    md = read_model_description(fmu_path)
    d = extract(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    f = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="FullCar", instanceName="s")
    f.instantiate()
    f.setupExperiment(startTime=0)
    f.enterInitializationMode()
    loads = f.getReal([vr[f"tire_{w}.f_static"] for w in ("fr", "fl", "rr", "rl")])
    f.exitInitializationMode()
    f.terminate()
    f.freeInstance()
    return np.array(loads)


def test_class_h_at_30_m_s_counts_lift_off_and_warns_once(fmu_path):
    r, messages = run(fmu_path, 8, 30.0)
    f0 = static_loads(fmu_path)
    totals = np.column_stack([r[f"tire_{w}.force"] for w in ("fr", "fl", "rr", "rl")]) + f0
    # The host sees the grid values at every 1 ms communication point = every internal step.
    assert totals.min() < 0
    assert r["tire.lift_off_count"][-1] > 0
    assert np.all(np.diff(r["tire.lift_off_count"]) >= 0)
    np.testing.assert_allclose(r["tire.min_force"][-1], totals.min(), rtol=1e-9)
    pulling_steps = np.count_nonzero((totals[1:] < 0).any(axis=1))
    np.testing.assert_allclose(r["tire.lift_off_time"][-1], pulling_steps * 1e-3, rtol=1e-9)
    warnings = [m for s, m in messages if s == 1 and "lift-off" in m]
    assert len(warnings) == 1, warnings
    assert "outside its range on this road/speed" in warnings[0] and "Tire.fmu" in warnings[0]


def test_class_e_at_10_m_s_never_lifts_a_wheel(fmu_path):
    r, messages = run(fmu_path, 5, 10.0, stop=10.0)
    assert r["tire.lift_off_count"][-1] == 0
    assert r["tire.lift_off_time"][-1] == 0.0
    assert r["tire.min_force"][-1] > 0
    assert not [m for s, m in messages if s == 1 and "lift-off" in m]
