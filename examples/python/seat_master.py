"""A co-simulation master in plain fmpy: FullCar.fmu with the seat switched out
(seat.coupling = 1) and Seat.fmu on its seat_mount port, exchanged every H = 1 ms (Jacobi: both
FMUs step from the same point), the force passed with its rate (first-order hold). The coupled
seat acceleration is compared with the monolithic FullCar (built-in seat) on the same road.

    python examples/python/seat_master.py [--duration 2] [--out DIR]

Writes seat_master.csv (and seat_master.png with matplotlib).
"""

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from common import arguments, output, plot, write_csv

args = arguments(__doc__.splitlines()[0], duration=2.0)
H = 1e-3


class Slave:
    """One FMU instance, variables by name."""

    def __init__(self, name, instance, ints=None):
        path = str(args.fmu_dir / f"{name}.fmu")
        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                             modelIdentifier=md.coSimulation.modelIdentifier,
                             instanceName=instance)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for k, v in (ints or {}).items():
            self.fmu.setInteger([self.vr[k]], [v])

    def set(self, name, value):
        self.fmu.setReal([self.vr[name]], [value])

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def rate(self, name):
        return self.fmu.getRealOutputDerivatives([self.vr[name]], [1])[0]

    def set_rate(self, name, value):
        self.fmu.setRealInputDerivatives([self.vr[name]], [1], [value])

    def done(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


car = Slave("FullCar", "car", {"seat.coupling": 1})
seat = Slave("Seat", "driver_seat")
mono = Slave("FullCar", "reference")


def base_to_seat():
    z, v, a = car.get("seat_mount.z", "seat_mount.v_z", "seat_mount.a_z")
    seat.set("base.z", z)
    seat.set("base.v_z", v)
    seat.set("base.a_z", a)


base_to_seat()
for s in (car, seat, mono):
    s.fmu.exitInitializationMode()
n = round(args.duration / H)
t = np.arange(1, n + 1) * H
coupled, reference = np.empty(n), np.empty(n)
for i in range(n):
    # Jacobi: the seat force and its rate at t go to the car, the car's mount motion to the seat.
    car.set("seat_mount.f_z", seat.get("base.f_z")[0])
    car.set_rate("seat_mount.f_z", seat.rate("base.f_z"))
    base_to_seat()
    for s in (car, seat, mono):
        s.fmu.doStep(i * H, H)
    coupled[i] = seat.get("seat.a")[0]
    reference[i] = mono.get("seat.a")[0]
for s in (car, seat, mono):
    s.done()
err = np.sqrt(np.mean((coupled - reference) ** 2)) / np.sqrt(np.mean(reference ** 2))
write_csv(output(args, "seat_master.csv"),
          {"time": t, "seat.a coupled": coupled, "seat.a monolithic": reference})
plot(output(args, "seat_master.png"), t, {"FullCar + Seat": coupled, "FullCar": reference},
     "time (s)", "seat acceleration (m/s2)", f"Jacobi, H = {H * 1e3:g} ms")
print(f"r.m.s. difference coupled - monolithic: {100 * err:.3f} % of the seat acceleration r.m.s.")
