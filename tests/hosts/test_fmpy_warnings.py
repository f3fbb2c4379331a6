"""Inputs that have no effect are not silently ignored: a road height set while the built-in road
drives the wheels (road.source = 1) gets fmi2Warning with the reason, once per instance."""

import contextlib
import io

import numpy as np
from fmpy import simulate_fmu

FMI2_WARNING = 1


def warnings(h):
    return [m for s, c, m in h.messages if s == FMI2_WARNING]


def test_a_road_input_under_the_builtin_road_warns_once(host):
    h = host()
    h.init()
    h.fmu.setReal([h.vr["road.z_fr"]], [0.01])
    h.step(0.01)
    h.fmu.setReal([h.vr["road.z_fl"]], [0.02])
    w = warnings(h)
    assert len(w) == 1, w
    assert "road.z_fr" in w[0] and "road.source = 0" in w[0], w


def test_no_warning_when_the_road_inputs_are_used_or_zero(host):
    h = host("external")
    h.init(ints={"road.source": 0})
    h.fmu.setReal([h.vr["road.z_fr"]], [0.01])
    h.step(0.01)
    g = host("zero")
    g.init()
    g.fmu.setReal([g.vr["road.z_fr"]], [0.0])
    assert warnings(h) == [] and warnings(g) == []


def test_simulate_fmu_with_a_forgotten_road_source_logs_the_warning(fmu_path, capsys):
    t = np.linspace(0, 1, 101)
    sig = np.array(list(zip(t, 0.01 * np.sin(2 * np.pi * t))),
                   dtype=[("time", float), ("road.z_fr", float)])
    logged = []
    out = io.StringIO()
    # The README-fmu way to silence fmpy's "missing input" lines for the ports not in `input`.
    with contextlib.redirect_stdout(out):
        simulate_fmu(fmu_path, stop_time=1, output_interval=0.01, input=sig,
                     logger=lambda *a: logged.append(a))
    # fmpy names each input the signal lacks; the redirect kept them off the terminal.
    assert 'missing input for variable "seat_mount.f_z"' in out.getvalue()
    assert "missing input" not in capsys.readouterr().out
    text = [a[-1].decode() if isinstance(a[-1], bytes) else str(a[-1]) for a in logged]
    assert sum("is ignored: road.source = 1" in m for m in text) == 1, text
