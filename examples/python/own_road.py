"""Driving FullCar.fmu on your own road: road.source = 0 and the four road.z_* inputs given to
fmpy.simulate_fmu as a time table (`input=`); fmpy interpolates it linearly and sets the values at
every communication point.

The road here is a 5 cm, 2 m long cosine bump under the right track at 10 m, crossed at 10 m/s:
the rear wheels see it wheelbase / speed later. Replace `road_height` with your measurement.
(fmpy warns once per FullCar input the table does not give, the coupling ports seat_mount.f_z
and wheel_*.f_z; they are unused with the built-in seat and tires.)

    python examples/python/own_road.py [--duration 8] [--out DIR]

Writes own_road.csv (and own_road.png with matplotlib).
"""

import numpy as np
from fmpy import read_model_description, simulate_fmu

from common import arguments, plot, write_csv

args = arguments(__doc__.splitlines()[0], duration=8.0)
fmu = str(args.fmu_dir / "FullCar.fmu")
start = {v.name: float(v.start) for v in read_model_description(fmu).modelVariables
         if v.causality == "parameter" and v.type == "Real"}
wheelbase = start["geometry.lf"] + start["geometry.lr"]
speed = 10.0


def road_height(x):
    """Right-track height (m) at distance x (m): a cosine bump of 5 cm over 10-12 m."""
    inside = (x >= 10.0) & (x <= 12.0)
    return np.where(inside, 0.025 * (1.0 - np.cos(np.pi * (x - 10.0))), 0.0)


t = np.arange(0.0, args.duration + 1e-9, 1e-3)
x = speed * t
# Front axle at x, rear axle a wheelbase behind; FR and RR on the bumpy right track.
table = np.zeros(len(t), dtype=[("time", "f8"), ("road.z_fr", "f8"), ("road.z_fl", "f8"),
                                ("road.z_rr", "f8"), ("road.z_rl", "f8")])
table["time"] = t
table["road.z_fr"] = road_height(x)
table["road.z_rr"] = road_height(x - wheelbase)
r = simulate_fmu(fmu, stop_time=args.duration, output_interval=1e-3, input=table,
                 start_values={"road.source": 0, "speed": speed},
                 output=["wheel_fr.road_z", "wheel_rr.road_z", "seat.a", "body.roll"])
names = ["wheel_fr.road_z", "wheel_rr.road_z", "seat.a", "body.roll"]
write_csv(args.out / "own_road.csv", {"time": r["time"], **{n: r[n] for n in names}})
plot(args.out / "own_road.png", r["time"], {"seat.a (m/s2)": r["seat.a"],
                                            "body.roll x 100 (rad)": 100 * r["body.roll"]},
     "time (s)", "", "5 cm bump under the right track at 10 m/s")
print(f"peak |seat.a| = {np.max(np.abs(r['seat.a'])):.3f} m/s2, "
      f"peak |body.roll| = {np.max(np.abs(r['body.roll'])):.2e} rad")
