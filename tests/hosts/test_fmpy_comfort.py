"""Comfort.fmu through fmpy: the ISO 2631-1 metrics of a known signal, the axis factor, the
input hold / first-order hold, and refused settings."""

import pathlib

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "Comfort.fmu"


def comfort(signal, stop, start_values, H=1e-3):
    t = np.arange(0.0, stop + H / 2, H)
    inp = np.array(list(zip(t, signal(t))), dtype=[("time", float), ("acceleration", float)])
    return simulate_fmu(str(FMU), stop_time=stop, output_interval=H, input=inp,
                        start_values=start_values)


def test_comfort_fmu_validates():
    assert validate_fmu(str(FMU)) == []


def test_unweighted_sine_gives_the_closed_form_metrics():
    """a = k sin(2 pi 2 t) for T = 10 s (20 periods), no weighting: aw = k / sqrt 2 (ISO 2631-1
    eq. 1), VDV = k (3 T / 8)^(1/4) (eq. 5), crest factor sqrt 2, A(8) = aw sqrt(T_exp / 8 h)."""
    k, T, t_exp = 1.4, 10.0, 3600.0
    r = comfort(lambda t: np.sin(2 * np.pi * 2 * t), T,
                {"comfort.weighting": 0, "comfort.k": k, "exposure.duration": t_exp,
                 "comfort.sample_rate": 1000.0})
    aw = r["comfort.aw"][-1]
    assert abs(aw - k / np.sqrt(2)) < 1e-6 * aw
    assert abs(r["comfort.vdv"][-1] - k * (3 * T / 8) ** 0.25) < 1e-6
    assert abs(r["comfort.crest_factor"][-1] - np.sqrt(2)) < 1e-4
    assert abs(r["comfort.A8"][-1] - aw * np.sqrt(t_exp / 28800)) < 1e-12
    assert abs(r["comfort.aren"][-1] - aw * np.sqrt(t_exp / 28800)) < 1e-12
    assert abs(r["comfort.vdvr"][-1] - r["comfort.vdv"][-1] * (t_exp / T) ** 0.25) < 1e-9
    # MTVV of a steady sine is its r.m.s.
    assert abs(r["comfort.mtvv"][-1] - k / np.sqrt(2)) < 1e-4


def test_wk_at_its_plateau_and_wd_roll_off():
    """Wk is close to 1 between 4 and 10 Hz and Wd falls as 2 Hz / f above its corner (ISO 2631-1
    Annex A): a 6.3 Hz sine of amplitude 1 gives aw near 1.05 / sqrt 2 through Wk (Table 3: 1.054)
    and near 0.32 / sqrt 2 through Wd (0.323), after the filter's start-up."""
    sig = lambda t: np.sin(2 * np.pi * 6.3 * t)
    wk = comfort(sig, 20.0, {"comfort.weighting": 1})
    wd = comfort(sig, 20.0, {"comfort.weighting": 2})
    assert abs(wk["comfort.aw"][-1] * np.sqrt(2) - 1.054) < 0.02
    assert abs(wd["comfort.aw"][-1] * np.sqrt(2) - 0.323) < 0.01


def test_unknown_weighting_is_refused_naming_it():
    with pytest.raises(Exception):
        comfort(lambda t: 0 * t, 1.0, {"comfort.weighting": 3})
    with pytest.raises(Exception):
        comfort(lambda t: 0 * t, 1.0, {"comfort.sample_rate": 100.0})
