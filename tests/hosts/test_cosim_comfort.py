"""The ISO 2631-1 verdict of an external seat: FullCarSeatComfort.ssp (FullCar with seat.coupling
= 1 + Seat + Comfort fed with the Seat's seat.a) run by libcosim and ecos, against the monolithic
FullCar's own comfort outputs (same road, speed and internal step; the meters of Seat and Comfort
sample at FullCar's rate 1 / solver.step = 4 kHz, set in the SSD).

What may differ: the coupling error of the seat acceleration (0.024 % r.m.s. at H = 1 ms for these
hosts, README-cosim), which moves aw by about as much, and for Comfort the hold of its input over
each 1 ms communication step (the hosts pass no input derivatives; the Seat's own meter samples its
exact acceleration instead). Also, FullCar with the external seat logs fmi2Warning at initialization
that its own comfort outputs are 0."""

import numpy as np
import pytest

from test_cosim_coupled import T_END, car
from test_cosim_ssp import run_ecos, run_libcosim, ssp

METRICS = ["comfort.aw", "comfort.mtvv", "comfort.vdv", "comfort.crest_factor", "comfort.A8",
           "comfort.aren", "comfort.vdvr"]
H = 1e-3


def monolithic_comfort():
    c = car(0, 0)
    c.s.exitInitializationMode()
    for i in range(round(T_END / H)):
        c.s.doStep(i * H, H)
    out = dict(zip(METRICS, c.get(*METRICS)))
    c.done()
    return out


HOSTS = {"libcosim": run_libcosim, "ecos": run_ecos}


@pytest.mark.parametrize("host", list(HOSTS))
def test_seat_and_comfort_fmus_give_the_monolithic_verdict(host):
    ref = monolithic_comfort()
    obs = [("Seat1", m) for m in METRICS] + [("Comfort1", m) for m in METRICS] + [("car", "comfort.aw")]
    out = HOSTS[host](ssp("FullCarSeatComfort"), H, obs)
    seat = {m: o[-1] for m, o in zip(METRICS, out[:7])}
    meter = {m: o[-1] for m, o in zip(METRICS, out[7:14])}
    print(f"\n{host}: monolithic {ref}")
    for who, got in [("Seat", seat), ("Comfort", meter)]:
        print(who, {m: f"{got[m] / ref[m] - 1:+.2e}" for m in METRICS})
    assert ref["comfort.aw"] > 1.0  # class E at 20 m/s: well above any limit
    # The Seat's meter samples its own acceleration: the coupling error only.
    for m in METRICS:
        assert abs(seat[m] / ref[m] - 1) < TOL_SEAT[m], (m, seat[m], ref[m])
    for m in METRICS:
        assert abs(meter[m] / ref[m] - 1) < TOL_COMFORT[m], (m, meter[m], ref[m])
    # FullCar itself has no seat: its comfort outputs are 0 (with a warning at initialization).
    assert np.all(out[14] == 0.0)


# Measured at H = 1 ms (both hosts): Seat within 7e-5 of the monolithic metrics (the seat
# acceleration's coupling error, 2.4e-4 r.m.s., is mostly a phase error that leaves aw alone);
# Comfort within 7e-4 (its input held over each 1 ms step: the 4 kHz meter sees a staircase
# delayed by H/2 on average, whose sinc(f H) loss at the 5-13 Hz Wk band is a few 1e-4).
TOL_SEAT = {m: 2.5e-4 for m in METRICS}
TOL_COMFORT = {m: 1.5e-3 for m in METRICS}
