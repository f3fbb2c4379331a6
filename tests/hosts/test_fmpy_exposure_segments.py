"""FullCar's daily values over a run whose speed changes (fmu/README-fmu.md, "Daily values over a
run whose conditions change"): the meter runs on through the change, the energy and the dose add
over the segments, and A(8), aren, VDVR read the run as a day in which each segment lasts its
share of exposure.duration (partial exposures, Directive 2002/44/EC Annex A, NHO-09)."""

import math

import pytest

T = 4 * 3600.0  # exposure.duration: the paper's four periods of 1 h


def test_the_daily_values_accumulate_over_a_speed_change(host):
    h = host()
    h.init(reals={"speed": 12.0, "exposure.duration": T}, ints={"solver": 3})
    h.step(1.0, 10)
    aw1, mtvv1, vdv1 = h.get("comfort.aw", "comfort.mtvv", "comfort.vdv")
    # A much milder second segment: a meter restarted at the change would report less MTVV and
    # less VDV than the first segment alone.
    h.fmu.setReal([h.vr["speed"]], [1.0])
    h.step(1.0, 10)
    aw, mtvv, vdv, a8, aren, vdvr = h.get("comfort.aw", "comfort.mtvv", "comfort.vdv",
                                          "comfort.A8", "comfort.aren", "comfort.vdvr")
    assert mtvv == mtvv1 > 0
    assert vdv > vdv1 > 0
    e1, e2 = aw1 ** 2 * 10.0, aw ** 2 * 20.0 - aw1 ** 2 * 10.0
    d1, d2 = vdv1 ** 4, vdv ** 4 - vdv1 ** 4
    assert 0 < e2 < e1 and 0 < d2 < d1
    # Segment i lasts T_i = T t_i / t of the day: aren = sqrt(sum aw_i^2 T_i / 8 h),
    # VDVR = (sum VDV_i,exp^4)^(1/4) with VDV_i,exp = VDV_i (T_i / t_i)^(1/4).
    t = 20.0
    aw_seg = [math.sqrt(e1 / 10.0), math.sqrt(e2 / 10.0)]
    ti = [T * 10.0 / t, T * 10.0 / t]
    want_aren = math.sqrt(sum(a * a * x for a, x in zip(aw_seg, ti)) / 28800.0)
    want_vdvr = sum(d * (x / 10.0) for d, x in zip([d1, d2], ti)) ** 0.25
    assert aren == pytest.approx(want_aren, rel=1e-9)
    assert a8 == pytest.approx(want_aren, rel=1e-9)
    assert vdvr == pytest.approx(want_vdvr, rel=1e-9)
