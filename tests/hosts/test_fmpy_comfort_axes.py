"""Comfort.fmu's three translational inputs through fmpy: Wd on acceleration_x / acceleration_y at
ISO 2631-1 Table 3's centres, and the three axes' rules (Directive 2002/44/EC highest axis,
NHO-09 resultant) against the formulas written out here."""

import pathlib

import numpy as np
from fmpy import simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "Comfort.fmu"
H = 1e-3
K_XY = 1.4  # ISO 2631-1 7.2.3, health, seated: kx = ky = 1.4

# ISO 2631-1:1997 Table 3, Wd column (factor x 1000) at nominal 1/3-octave centres, with one unit
# of its last printed digit.
WD_TABLE3 = [(0.5, 853.0, 1.0), (1.0, 1011.0, 1.0), (2.0, 890.0, 1.0), (4.0, 512.0, 1.0),
             (6.3, 323.0, 1.0), (8.0, 253.0, 1.0), (16.0, 125.0, 1.0), (31.5, 63.2, 0.1),
             (63.0, 29.5, 0.1), (80.0, 21.1, 0.1)]
# The digital Wd at the 1 kHz default sample rate follows Annex A within 2 % from 0.5 to 80 Hz
# (docs/domain.md section 3; tests/comfort_weighting.rs holds the filter to it).
DIGITAL = 0.02


def run(stop, signals, start_values=None):
    t = np.arange(0.0, stop + H / 2, H)
    names = list(signals)
    inp = np.array(list(zip(t, *(signals[n](t) for n in names))),
                   dtype=[("time", float)] + [(n, float) for n in names])
    return simulate_fmu(str(FMU), stop_time=stop, output_interval=H, input=inp,
                        start_values=start_values or {})


def steady_rms(r, name, t1, t2):
    """r.m.s. between t1 and t2 from the running r.m.s. since 0: aw(t)^2 t is the integral."""
    t, aw = r["time"], r[name]
    i1, i2 = np.argmin(abs(t - t1)), np.argmin(abs(t - t2))
    return np.sqrt((aw[i2] ** 2 * t[i2] - aw[i1] ** 2 * t[i1]) / (t[i2] - t[i1]))


def test_wd_on_x_and_y_at_table3_centres():
    """A unit sine on x at one centre and on y at another: after 5 s of settling, 10 s of whole
    periods give 1.4 |Wd(f)| / sqrt 2, so the ratio to the Table 3 factor is 1 within the digital
    filter's bound and the table's printed digit."""
    pairs = list(zip(WD_TABLE3[0::2], WD_TABLE3[1::2]))
    for (fx, gx, ux), (fy, gy, uy) in pairs:
        r = run(15.0, {"acceleration_x": lambda t, f=fx: np.sin(2 * np.pi * f * t),
                       "acceleration_y": lambda t, f=fy: np.sin(2 * np.pi * f * t)})
        for axis, f, g, unit in (("x", fx, gx, ux), ("y", fy, gy, uy)):
            gain = steady_rms(r, f"comfort_{axis}.aw", 5.0, 15.0) * np.sqrt(2) / K_XY
            tol = DIGITAL * g / 1000 + unit / 1000
            assert abs(gain - g / 1000) <= tol, (axis, f, gain, g)
        # Nothing on z: its meter reads 0 and the highest axis is never z.
        assert r["comfort.aw"][-1] == 0.0
        assert r["comfort.A8_axis"][-1] in (1.0, 2.0)


def test_three_axis_rules_by_hand():
    """x, y and z sines at 6.3 Hz (z unweighted, comfort.weighting = 0, k = 1: awz = Az / sqrt 2
    exactly) for a day of T = 7200 s, so A(8) = aw sqrt(7200 / 28800) = aw / 2 on each axis.
    The Directive takes the highest axis's A(8) and VDV, NHO-09 the resultant
    sqrt(ax^2 + ay^2 + az^2) and the fourth-power resultant of the doses."""
    T_exp, stop, f = 7200.0, 10.0, 6.3
    amp = {"acceleration": 0.5, "acceleration_x": 1.2, "acceleration_y": 2.5}
    r = run(stop, {n: (lambda t, a=a: a * np.sin(2 * np.pi * f * t)) for n, a in amp.items()},
            {"comfort.weighting": 0, "comfort.k": 1.0, "exposure.duration": T_exp})
    last = {k: r[k][-1] for k in r.dtype.names}
    awz = last["comfort.aw"]
    assert abs(awz - 0.5 / np.sqrt(2)) < 1e-6
    awx, awy = last["comfort_x.aw"], last["comfort_y.aw"]
    # y: 1.4 x 2.5 x 0.323 / sqrt 2 = 0.80 m/s2 through Wd, x 0.38, z 0.354.
    assert awy > awx > awz > 0
    a8 = [aw / 2 for aw in (awx, awy, awz)]
    assert abs(last["comfort_x.A8"] - a8[0]) < 1e-12 and abs(last["comfort_y.A8"] - a8[1]) < 1e-12
    assert abs(last["comfort.A8_highest"] - max(a8)) < 1e-12
    assert last["comfort.A8_axis"] == 2.0
    assert abs(last["comfort.aren_resultant"] - np.sqrt(sum(a * a for a in a8))) < 1e-12
    assert abs(last["comfort.vector_sum"] - np.sqrt(awx ** 2 + awy ** 2 + awz ** 2)) < 1e-12
    # VDV extrapolated to the day: VDV (T_exp / T)^(1/4) per axis.
    ext = (T_exp / stop) ** 0.25
    vdv = [last["comfort_x.vdv"] * ext, last["comfort_y.vdv"] * ext, last["comfort.vdv"] * ext]
    assert abs(last["comfort.vdvr"] - vdv[2]) < 1e-9
    assert abs(last["comfort.vdv_highest"] - max(vdv)) < 1e-9
    assert last["comfort.vdv_axis"] == 2.0
    assert abs(last["comfort.vdvr_resultant"] - sum(v ** 4 for v in vdv) ** 0.25) < 1e-9
    # z alone made large: the Directive's axis moves to z.
    amp["acceleration"] = 5.0
    r = run(2.0, {n: (lambda t, a=a: a * np.sin(2 * np.pi * f * t)) for n, a in amp.items()},
            {"comfort.weighting": 0})
    assert r["comfort.A8_axis"][-1] == 3.0
    assert r["comfort.A8_highest"][-1] == r["comfort.A8"][-1]


def test_z_only_system_is_unchanged():
    """A system that sets only acceleration (the one input before x and y): x and y read 0, the
    Directive's value is z's own A(8) and the resultant equals it."""
    r = run(3.0, {"acceleration": lambda t: np.sin(2 * np.pi * 4.0 * t)})
    assert r["comfort_x.aw"][-1] == 0.0 and r["comfort_y.aw"][-1] == 0.0
    assert r["comfort.A8_highest"][-1] == r["comfort.A8"][-1] > 0
    assert r["comfort.A8_axis"][-1] == 3.0
    assert abs(r["comfort.aren_resultant"][-1] - r["comfort.aren"][-1]) < 1e-15
