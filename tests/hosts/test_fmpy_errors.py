"""Error paths: an error status and a logged message, never a crash."""

import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException


def test_bad_parameter_is_refused_with_its_name_and_value(host):
    h = host()
    with pytest.raises(FMICallException):
        h.fmu.setReal([h.vr["seat.m"]], [-100.0])
    assert any("seat.m" in m and "-100" in m for m in h.errors()), h.messages
    with pytest.raises(FMICallException):
        h.fmu.setInteger([h.vr["solver"]], [4])
    assert any("solver" in m for m in h.errors())
    h.init()
    assert h.get("seat.m") == [100.0]


def test_bad_parameter_through_simulate_fmu_fails_cleanly(fmu_path):
    with pytest.raises(Exception):
        simulate_fmu(fmu_path, start_values={"road.class": 12}, validate=False)


def test_illegal_call_order(host):
    h = host()
    with pytest.raises(FMICallException):
        h.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    assert any("not allowed" in m for m in h.errors()), h.messages
    h.init()
    with pytest.raises(FMICallException):
        h.fmu.enterInitializationMode()
    h.step(0.01)
    with pytest.raises(FMICallException):
        h.fmu.doStep(currentCommunicationPoint=5.0, communicationStepSize=0.01)
    h.step(0.01)  # still usable


def test_wrong_guid_is_refused(host):
    with pytest.raises(Exception):
        host(guid="{01234567-89ab-cdef-0123-456789abcdef}")
