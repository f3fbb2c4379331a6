"""A small parameter sweep with fmpy: the seat stiffness seat.k from half to twice its Table 1
value, each run on the same class E road (same seed), reporting the seat's ISO 2631-1 weighted
r.m.s. aw and the seat acceleration r.m.s.

    python examples/python/parameter_sweep.py [--duration 20] [--out DIR]

Writes parameter_sweep.csv (and parameter_sweep.png with matplotlib).
"""

import numpy as np
from fmpy import read_model_description, simulate_fmu

from common import arguments, output, plot, write_csv

args = arguments(__doc__.splitlines()[0], duration=20.0)
fmu = str(args.fmu_dir / "FullCar.fmu")
k0 = float(next(v.start for v in read_model_description(fmu).modelVariables
                if v.name == "seat.k"))
factors = [0.5, 0.71, 1.0, 1.41, 2.0]
aw, rms = [], []
for f in factors:
    r = simulate_fmu(fmu, stop_time=args.duration, output_interval=0.01,
                     start_values={"seat.k": f * k0}, output=["comfort.aw", "seat.a"])
    aw.append(r["comfort.aw"][-1])
    rms.append(float(np.sqrt(np.mean(r["seat.a"] ** 2))))
    print(f"seat.k = {f * k0:9.1f} N/m: aw = {aw[-1]:.3f} m/s2, seat.a rms = {rms[-1]:.3f} m/s2")
ks = [f * k0 for f in factors]
write_csv(output(args, "parameter_sweep.csv"), {"seat.k": ks, "comfort.aw": aw, "seat.a_rms": rms})
plot(output(args, "parameter_sweep.png"), ks, {"aw (Wk weighted)": aw, "seat.a r.m.s.": rms},
     "seat.k (N/m)", "m/s2", "Seat stiffness sweep, class E road, 10 m/s")
