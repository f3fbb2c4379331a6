"""FMU state, several instances and reset through fmpy."""

import numpy as np

H = 0.01


def test_rollback_is_bit_exact(host):
    h = host()
    h.init()
    h.step(H, 30)
    s = h.fmu.getFMUstate()
    t = h.t
    first = h.step(H, 40)
    h.fmu.setFMUstate(s)
    h.t = t
    again = h.step(H, 40)
    assert np.array_equal(first, again)
    h.fmu.freeFMUstate(s)


def test_serialized_state_loads_into_another_instance(host):
    a, b = host("a"), host("b")
    a.init(ints={"road.seed": 3})
    b.init()
    a.step(H, 25)
    blob = a.fmu.serializeFMUstate(a.fmu.getFMUstate())
    s = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(s)
    b.t = a.t
    assert np.array_equal(a.step(H, 30), b.step(H, 30))


def test_two_instances_in_one_process_are_independent(host):
    solo = host("solo")
    solo.init()
    ref = solo.step(H, 50)
    a, b = host("a"), host("b")
    a.init()
    b.init(reals={"geometry.lf": 1.5, "seat.m": 80.0})
    rows = []
    for _ in range(50):
        rows.append(a.step(H)[0])
        b.step(H)
    assert np.array_equal(np.array(rows), ref)
    assert a.get("modal.f2") != b.get("modal.f2")


def test_reset_restores_start_values(host):
    fresh = host("fresh")
    fresh.init()
    ref = fresh.step(H, 20)
    h = host("reset")
    h.init(reals={"seat.k": 50000.0})
    h.step(H, 10)
    h.fmu.reset()
    h.init()
    assert h.get("seat.k") == [98935.0]
    assert np.array_equal(h.step(H, 20), ref)
