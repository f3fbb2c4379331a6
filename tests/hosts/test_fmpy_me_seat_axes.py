"""FullCar.fmu's seat axes (seat.axes = 1) under FMI 2.0 Model Exchange: the x, y (Wd, 1.4),
roll and pitch (We) meters are continuous states (filter, then E = int a_w^2 dt and
D = int a_w^4 dt), so fmpy's CVode integrates them with the car.

The reference is the Co-Simulation FMU with the same configuration and the exact first-order-hold
state-space solver (solver = 3) at h = 1 ms, whose meters are the 1 kHz digital filters. Measured
on the default class E road at 10 m/s over 5 s (CVode, rtol 1e-8): every per-axis aw, VDV, MTVV
and rule within 8.4e-5 of Co-Simulation (z's own comfort.aw: 8.1e-5), the digital filters' and
the 1 ms solver's difference; CVode itself moves them by less than 1e-7 from rtol 1e-8 to 1e-10.
"""

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Model

from conftest import euler_steps, fmu2_archive, fmu3_archive

DURATION = 5.0
AXES = {"seat.axes": 1}
PER_AXIS = ["comfort.aw", "comfort_x.aw", "comfort_y.aw", "comfort.aw_roll", "comfort.aw_pitch",
            "comfort_x.vdv", "comfort_y.vdv", "comfort_x.mtvv", "comfort_y.mtvv",
            "comfort_x.crest_factor", "comfort_y.crest_factor", "comfort_x.A8", "comfort_y.A8"]
RULES = ["comfort.vector_sum", "comfort.A8_highest", "comfort.A8_axis", "comfort.vdv_highest",
         "comfort.vdv_axis", "comfort.aren_resultant", "comfort.vdvr_resultant",
         "comfort.point_vibration_total"]
OUT = PER_AXIS + RULES + ["seat.a_x", "seat.a_y"]
# The analogue Wd/We (ISO 2631-1 Annex A) against the 1 kHz digital ones and the 1 ms solver:
# 8.4e-5 measured, so 3e-4.
TOL = 3e-4


def me_run(fmu_path, rtol, start=AXES, logger=None):
    return simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="CVode",
                        relative_tolerance=rtol, stop_time=DURATION, output_interval=1e-3,
                        start_values=start, output=OUT, logger=logger)


@pytest.fixture(scope="module")
def cs(fmu_path):
    return simulate_fmu(fmu_path, stop_time=DURATION, output_interval=1e-3,
                        start_values={"solver": 3, **AXES}, output=OUT)


@pytest.fixture(scope="module")
def me(fmu_path):
    return me_run(fmu_path, 1e-8)


def test_model_exchange_measures_the_axes_as_co_simulation(me, cs):
    for name in PER_AXIS + RULES:
        a, b = me[name][-1], cs[name][-1]
        assert b > 0.5, f"{name} = {b}: the axis is excited"
        assert abs(a / b - 1) < TOL, f"{name}: ME {a} vs CS {b}"
    # The kinematics hs theta'' - g theta, -hs phi'' + g phi over the whole run.
    for name in ["seat.a_x", "seat.a_y"]:
        e = np.sqrt(np.mean((me[name] - cs[name]) ** 2) / np.mean(cs[name] ** 2))
        assert e < 1e-3, f"{name}: {e:.2e} of its r.m.s."


def test_cvode_has_converged_on_the_axis_meters(fmu_path, me):
    tight = me_run(fmu_path, 1e-10)
    for name in PER_AXIS:
        assert abs(tight[name][-1] / me[name][-1] - 1) < 1e-6, name


def test_without_seat_axes_the_axis_outputs_are_zero_and_z_unchanged(fmu_path, me):
    off = me_run(fmu_path, 1e-8, start={})
    for name in ["comfort_x.aw", "comfort.aw_roll", "comfort.vector_sum", "comfort.A8_axis"]:
        assert off[name][-1] == 0.0, name
    assert abs(off["comfort.aw"][-1] / me["comfort.aw"][-1] - 1) < 1e-6


def test_no_warning_in_the_default_and_the_axes_configuration(fmu_path):
    for start in [{}, AXES]:
        seen = []

        def log(component, instance, status, category, message):
            seen.append((status, category, message))

        me_run(fmu_path, 1e-6, start=start, logger=log)
        bad = [m for m in seen if m[0] != 0]
        assert bad == [], bad


def test_fmu_state_carries_the_axis_meters(fmu_path, unzipdir, md, vrs):
    """Get the FMU state mid-run, go on, restore and go on again: the same axis outputs, from
    the serialized state too."""
    fmu = FMU2Model(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="snap")
    fmu.instantiate()
    fmu.setInteger([vrs["seat.axes"]], [1])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    nx = len(md.derivatives)
    outs = [vrs[n] for n in ["comfort_x.aw", "comfort_y.mtvv", "comfort.aw_pitch"]]

    def run(t, n):
        return euler_steps(fmu, nx, t, n), fmu.getReal(outs)

    t, _ = run(0.0, 12000)
    state = fmu.getFMUstate()
    blob = fmu.serializeFMUstate(state)
    _, first = run(t, 3000)
    assert min(first) > 0, first
    fmu.setFMUstate(state)
    _, again = run(t, 3000)
    assert again == first
    fmu.setFMUstate(fmu.deSerializeFMUstate(blob))
    _, third = run(t, 3000)
    assert third == first
    fmu.terminate()
    fmu.freeInstance()


def test_fmi3_model_exchange_equals_fmi2_with_the_axes():
    """The FMI 3.0 archive (same binary, same states) gives the 2.0 run bit for bit."""
    kw = dict(fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8, stop_time=2.0,
              output_interval=1e-3, start_values=AXES, output=OUT)
    r2 = simulate_fmu(fmu2_archive("FullCar"), **kw)
    r3 = simulate_fmu(fmu3_archive("FullCar"), **kw)
    assert r2["comfort_x.aw"][-1] > 0
    for n in OUT:
        assert np.array_equal(r2[n], r3[n]), n
