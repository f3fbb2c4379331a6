"""FullCar.fmu with its defaults (Table 1 car, ISO 8608 class E road at 10 m/s) through
fmpy.simulate_fmu: seat and body acceleration and the running ISO 2631-1 weighted r.m.s.

    python examples/python/run_defaults.py [--duration 10] [--out DIR]

Writes run_defaults.csv (and run_defaults.png with matplotlib).
"""

from fmpy import simulate_fmu

from common import arguments, output, plot, write_csv

args = arguments(__doc__.splitlines()[0], duration=10.0)
signals = ["seat.a", "body.a", "comfort.a_w", "comfort.aw"]
r = simulate_fmu(str(args.fmu_dir / "FullCar.fmu"), stop_time=args.duration,
                 output_interval=0.01, output=signals)
write_csv(output(args, "run_defaults.csv"), {"time": r["time"], **{s: r[s] for s in signals}})
plot(output(args, "run_defaults.png"), r["time"], {s: r[s] for s in signals[:2]},
     "time (s)", "acceleration (m/s2)", "FullCar defaults: class E road, 10 m/s")
print(f"aw = {r['comfort.aw'][-1]:.3f} m/s2 after {r['time'][-1]:g} s")
