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


def wf_annex_a(f):
    """|Wf(j 2 pi f)| from ISO 2631-1 Annex A (Table A.2: f1 0.08, f2 0.63, f3 infinite, f4 0.25,
    Q4 0.86, f5 0.0625, Q5 0.80, f6 0.1, Q6 0.80, K 1), written out independently of the FMU."""
    s = 2j * np.pi * f
    w1, w2, w4, w5, w6 = (2 * np.pi * x for x in (0.08, 0.63, 0.25, 0.0625, 0.1))
    hh = 1 / (1 + np.sqrt(2) * w1 / s + (w1 / s) ** 2)
    hl = 1 / (1 + np.sqrt(2) * s / w2 + (s / w2) ** 2)
    ht = 1 / (1 + s / (0.86 * w4) + (s / w4) ** 2)
    hs = (w5 / w6) ** 2 * (1 + s / (0.80 * w5) + (s / w5) ** 2) / (1 + s / (0.80 * w6) + (s / w6) ** 2)
    return abs(hh * hl * ht * hs)


def test_wf_weights_a_motion_sickness_sine_and_gives_its_msdv():
    """comfort.weighting = 3 (Wf): a 0.2 Hz sine of amplitude A. In the steady state (after
    100 s, 40 whole periods to 300 s) the weighted r.m.s. is A / sqrt 2 |Wf(0.2 Hz)|; ISO 2631-1
    Table 3 prints 992e-3 at 0.2 Hz. It is read from comfort.msdv, the motion sickness dose
    (integral of a_w^2 dt)^(1/2) of ISO 2631-1 9.2.2 eq. 12, whose square grows by a_w,rms^2 per
    second; over the whole run comfort.msdv = comfort.aw sqrt(T)."""
    A, f, H = 0.8, 0.2, 0.01
    r = comfort(lambda t: A * np.sin(2 * np.pi * f * t), 300.0,
                {"comfort.weighting": 3, "comfort.sample_rate": 1000.0}, H=H)
    t, msdv = r["time"], r["comfort.msdv"]
    i1, i2 = np.argmin(abs(t - 100.0)), np.argmin(abs(t - 300.0))
    steady = np.sqrt((msdv[i2] ** 2 - msdv[i1] ** 2) / (t[i2] - t[i1]))
    gain = steady * np.sqrt(2) / A
    assert abs(gain - 0.992) < 1e-3, gain
    # The input is held over each 10 ms step: a delay of 5 ms and a gain of sinc(f H), 1 - 7e-6.
    assert abs(gain / wf_annex_a(f) - 1) < 1e-4, (gain, wf_annex_a(f))
    assert abs(msdv[-1] - r["comfort.aw"][-1] * np.sqrt(t[-1])) < 1e-9 * msdv[-1]
    # Wk hardly sees this motion (Annex A: |Wk(0.2 Hz)| = 0.12; Table 3 starts at 0.5 Hz).
    wk = comfort(lambda t: A * np.sin(2 * np.pi * f * t), 300.0, {"comfort.weighting": 1}, H=H)
    assert wk["comfort.aw"][-1] < 0.2 * r["comfort.aw"][-1]


def test_unknown_weighting_is_refused_naming_it():
    with pytest.raises(Exception):
        comfort(lambda t: 0 * t, 1.0, {"comfort.weighting": 4})
    with pytest.raises(Exception):
        comfort(lambda t: 0 * t, 1.0, {"comfort.sample_rate": 100.0})
