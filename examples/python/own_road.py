"""Driving FullCar.fmu on your own road: road.source = 0 and the four road.z_* inputs given to
fmpy.simulate_fmu as a time table (`input=`); fmpy interpolates it linearly and sets the values at
every communication point.

The road here is a 5 cm, 2 m long cosine bump under the right track at 10 m, crossed at 10 m/s:
the rear wheels see it wheelbase / speed later. Replace `road_height` with your measurement.
The table gives every FullCar input (fmpy warns about each one it lacks): the speed and the four
road heights; the others at their start values: road.v_* (0: the road rates of Model Exchange,
ignored under Co-Simulation) and the coupling ports seat_mount.f_z and wheel_*.f_z (unused with
the built-in seat and tires).

    python examples/python/own_road.py [--duration 8] [--out DIR]

Writes own_road.csv (and own_road.png with matplotlib: road, seat acceleration and body roll on
their own axes) and says which files it wrote.
"""

import numpy as np
from fmpy import read_model_description, simulate_fmu

from common import arguments, output, plot_panels, write_csv

args = arguments(__doc__.splitlines()[0], duration=8.0)
fmu = str(args.fmu_dir / "FullCar.fmu")
variables = read_model_description(fmu).modelVariables
start = {v.name: float(v.start) for v in variables
         if v.causality == "parameter" and v.type == "Real"}
inputs = {v.name: float(v.start or 0.0) for v in variables if v.causality == "input"}
wheelbase = start["geometry.lf"] + start["geometry.lr"]
speed = 10.0


def road_height(x):
    """Right-track height (m) at distance x (m): a cosine bump of 5 cm over 10-12 m."""
    inside = (x >= 10.0) & (x <= 12.0)
    return np.where(inside, 0.025 * (1.0 - np.cos(np.pi * (x - 10.0))), 0.0)


t = np.arange(0.0, args.duration + 1e-9, 1e-3)
x = speed * t
# Front axle at x, rear axle a wheelbase behind; FR and RR on the bumpy right track.
table = np.zeros(len(t), dtype=[("time", "f8")] + [(name, "f8") for name in inputs])
table["time"] = t
for name, value in inputs.items():
    table[name] = value
table["speed"] = speed
table["road.z_fr"] = road_height(x)
table["road.z_rr"] = road_height(x - wheelbase)
r = simulate_fmu(fmu, stop_time=args.duration, output_interval=1e-3, input=table,
                 start_values={"road.source": 0, "speed": speed},
                 output=["wheel_fr.road_z", "wheel_rr.road_z", "seat.a", "body.roll"])
names = ["wheel_fr.road_z", "wheel_rr.road_z", "seat.a", "body.roll"]
csv_path = write_csv(output(args, "own_road.csv"), {"time": r["time"], **{n: r[n] for n in names}})
png = plot_panels(output(args, "own_road.png"), r["time"], [
    ("road height (m)", {"front right": r["wheel_fr.road_z"], "rear right": r["wheel_rr.road_z"]}),
    ("seat.a (m/s2)", {"seat acceleration": r["seat.a"]}),
    ("body.roll (rad)", {"body roll": r["body.roll"]}),
], "time (s)", "5 cm bump under the right track at 10 m/s")
print(f"peak |seat.a| = {np.max(np.abs(r['seat.a'])):.3f} m/s2, "
      f"peak |body.roll| = {np.max(np.abs(r['body.roll'])):.2e} rad")
if csv_path and not png:
    print("no PNG: matplotlib is not installed")
