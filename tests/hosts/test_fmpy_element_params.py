"""The nonlinear elements' parameters through fmpy: FMI 2.0 scalars, FMI 3.0 arrays over the
curves' points (one storage with the scalars), and a curve refused as a whole at
exitInitializationMode with the point at fault named, in both versions."""

import pytest
from fmpy.fmi1 import FMICallException

from test_fmi3_fmpy import Host3, host3  # noqa: F401  (the FMU3Slave host and its fixture)

# A progressive rear spring (force over the static load against the elongation, tension
# positive) and an asymmetric front damper curve.
SPRING_X = [-0.1, -0.05, 0.0, 0.05, 0.1]
SPRING_F = [-4000.0, -2200.0, 0.0, 3000.0, 8000.0]


def test_fmi3_curve_arrays_are_the_scalars(host3):
    h = host3()
    vr = h.vr
    h.fmu.enterInitializationMode(startTime=0.0)
    x = SPRING_X + [0.0] * 5
    h.fmu.setFloat64([vr["rear.spring_x"]], x)
    h.fmu.setFloat64([vr["rear.spring_f"]], SPRING_F + [0.0] * 5)
    assert h.get(*[f"rear.spring_x{i}" for i in range(1, 11)]) == x
    assert h.fmu.getFloat64([vr["rear.spring_f"]], nValues=10)[:5] == SPRING_F
    # A scalar set is seen through the array.
    h.fmu.setFloat64([vr["rear.spring_f5"]], [9000.0])
    assert h.fmu.getFloat64([vr["rear.spring_f"]], nValues=10)[4] == 9000.0
    # Every element is checked against the row's range: the whole set is refused, nothing
    # changes.
    with pytest.raises(FMICallException):
        h.fmu.setFloat64([vr["rear.spring_x"]], [0.0] * 9 + [2.0])
    assert any("rear.spring_x10" in m and "2" in m for m in h.errors()), h.messages
    assert h.get("rear.spring_x1", "rear.spring_x10") == [-0.1, 0.0]


def test_fmi3_a_curve_that_does_not_increase_is_refused_at_initialization(host3):
    h = host3()
    h.fmu.setInt32([h.vr["rear.spring_points"]], [3])
    h.fmu.setFloat64([h.vr["rear.spring_x"]], [-0.1, 0.1, 0.05] + [0.0] * 7)
    h.fmu.enterInitializationMode(startTime=0.0)
    with pytest.raises(FMICallException):
        h.fmu.exitInitializationMode()
    assert any("rear.spring_x3 = 0.05" in m and "must increase" in m and "rear.spring_x2 = 0.1" in m
               for m in h.errors()), h.messages


def test_fmi2_element_rows_are_checked_at_set_and_as_a_whole(host):
    h = host()
    with pytest.raises(FMICallException):
        h.fmu.setReal([h.vr["front.rebound_ratio"]], [0.0])
    assert any("front.rebound_ratio" in m and "[0.1, 10]" in m for m in h.errors()), h.messages
    with pytest.raises(FMICallException):
        h.fmu.setInteger([h.vr["seat.damper_points"]], [11])
    # A damper curve that gives force at rest: refused when the configuration is built.
    h.fmu.setInteger([h.vr["seat.damper_points"]], [2])
    h.fmu.setReal([h.vr["seat.damper_v1"], h.vr["seat.damper_v2"],
                   h.vr["seat.damper_f1"], h.vr["seat.damper_f2"]], [-1.0, 1.0, -100.0, 300.0])
    h.fmu.setupExperiment(startTime=0.0)
    h.fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        h.fmu.exitInitializationMode()
    assert any("seat.damper_f1" in m and "must give 0 there" in m for m in h.errors()), h.messages
