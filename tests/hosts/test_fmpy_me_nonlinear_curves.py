"""The elements test_fmpy_me_nonlinear's drive leaves out, through the same check: FullCar.fmu
under Model Exchange (FMI 2.0, CVode rtol 1e-10, its event indicators) against the independent
Python integration (nonlinear_reference, DOP853 rtol 1e-10) on the same kerb drive, with a
tabulated rear damper (digressive: 4000 N.s/m up to 0.1 m/s in rebound, 1000 beyond; 1500 and
500 in bump), rear rebound stops 1 cm from the static position (2e5 N/m) and a tabulated,
progressive front spring (Table 1's 96861 N/m within 2 cm of the static position, twice that
beyond in compression)."""

import numpy as np

from test_fmpy_me_nonlinear import COLUMNS, assert_matches, me_run, reference

K2 = 96861.0
CURVES = {
    "road.source": 0,
    "rear.damper_points": 5,
    "rear.damper_v1": -1.0, "rear.damper_v2": -0.1, "rear.damper_v3": 0.0,
    "rear.damper_v4": 0.1, "rear.damper_v5": 1.0,
    "rear.damper_f1": -150.0 - 0.9 * 500.0, "rear.damper_f2": -150.0, "rear.damper_f3": 0.0,
    "rear.damper_f4": 400.0, "rear.damper_f5": 400.0 + 0.9 * 1000.0,
    "rear.rebound_stop_gap": 0.01, "rear.rebound_stop_k": 2e5,
    "front.spring_points": 3,
    "front.spring_x1": -0.1, "front.spring_x2": -0.02, "front.spring_x3": 0.1,
    "front.spring_f1": -0.02 * K2 - 0.08 * 2 * K2, "front.spring_f2": -0.02 * K2,
    "front.spring_f3": 0.1 * K2,
}


def test_tabulated_curves_and_a_rebound_stop_match_the_independent_integration():
    car, ref, _ = reference(CURVES)
    assert [c[0] for c in COLUMNS][:2] == ["seat.a", "body.a"]
    assert_matches(me_run(2, CURVES), ref)
    # Every element acts: the rear damper runs on both sides of its knees, the rear rebound
    # stops close, the front springs pass their breakpoint.
    s, v = (np.array([car.rows @ x for x in ref[k]]) for k in ("q", "qd"))
    assert v[:, 3].max() > 0.1 and v[:, 3].min() < -0.1, "rear damper past both knees"
    assert max(s[:, 3].max(), s[:, 4].max()) > 0.01, "a rear rebound stop closed"
    assert min(s[:, 1].min(), s[:, 2].min()) < -0.02, "a front spring past its breakpoint"
