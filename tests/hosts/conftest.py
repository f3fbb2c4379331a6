"""Shared fixtures for the host suites: the packaged FMU and a small fmpy-based host with a logger
that records every message (status, category, message)."""

import pathlib

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy import calloc, free

import fmpy.simulation as _fmpy_simulation

# fmpy's native logger proxy keeps ONE process-wide pointer to the last logger passed to
# simulate_fmu(logger=...), whose ctypes thunk simulate_fmu creates locally and drops on return.
# Every later FMU using fmpy's default callbacks then logs through a freed thunk and the
# interpreter crashes at the first message (seen with FullCar's initialization warnings after a
# test that passed logger=). Keeping every logger thunk alive for the session avoids that.
_logger_thunks = []
_fmi2_logger_type = _fmpy_simulation.fmi2CallbackLoggerTYPE


def _kept_logger(fn):
    thunk = _fmi2_logger_type(fn)
    _logger_thunks.append(thunk)
    return thunk


_fmpy_simulation.fmi2CallbackLoggerTYPE = _kept_logger

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "FullCar.fmu"
# The FMI 3.0 archives, one per model, beside the 2.0 ones (same modelIdentifier, same binary).
FMU3_DIR = ROOT / "target" / "fmu" / "fmi3"
MODELS = ["FullCar", "Seat", "Tire", "Comfort"]


def fmu2_archive(model):
    """Path of `model`'s FMI 2.0 archive; fails the test when `fullcar fmu` has not run."""
    p = ROOT / "target" / "fmu" / f"{model}.fmu"
    if not p.exists():
        pytest.fail(f"{p} missing: run `cargo build --release && cargo run --release -- fmu` first")
    return str(p)


def fmu3_archive(model):
    """Path of `model`'s FMI 3.0 archive; fails the test when `fullcar fmu` has not run."""
    p = FMU3_DIR / f"{model}.fmu"
    if not p.exists():
        pytest.fail(f"{p} missing: run `cargo build --release && cargo run --release -- fmu` first")
    return str(p)


@pytest.fixture(scope="session")
def fmu_path():
    if not FMU.exists():
        pytest.fail(f"{FMU} missing: run `cargo build --release && cargo run --release -- fmu` first")
    return str(FMU)


@pytest.fixture(scope="session")
def md(fmu_path):
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    return extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("FullCar")))


@pytest.fixture(scope="session")
def fmu3_path():
    """FullCar's FMI 3.0 archive."""
    return fmu3_archive("FullCar")


@pytest.fixture(scope="session")
def md3(fmu3_path):
    return read_model_description(fmu3_path)


@pytest.fixture(scope="session")
def unzipdir3(fmu3_path, tmp_path_factory):
    return extract(fmu3_path, unzipdir=str(tmp_path_factory.mktemp("FullCar3")))


@pytest.fixture(scope="session")
def vrs(md):
    return {v.name: v.valueReference for v in md.modelVariables}


@pytest.fixture(scope="session")
def output_names(md):
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


class Host:
    """One FMU instance driven through fmpy's FMU2Slave, with a recording logger."""

    def __init__(self, md, unzipdir, name="car", guid=None):
        self.messages = []

        def log(env, instance, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.outputs = [
            v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"
        ]
        self.fmu = FMU2Slave(
            guid=guid or md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate(callbacks=self.callbacks)
        self.t = 0.0

    def init(self, reals=None, ints=None, start=0.0):
        reals, ints = reals or {}, ints or {}
        if reals:
            self.fmu.setReal([self.vr[n] for n in reals], list(reals.values()))
        if ints:
            self.fmu.setInteger([self.vr[n] for n in ints], list(ints.values()))
        self.fmu.setupExperiment(startTime=start)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.t = start

    def step(self, h, n=1):
        rows = []
        for _ in range(n):
            self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
            self.t += h
            rows.append(self.fmu.getReal(self.outputs))
        return np.array(rows)

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def errors(self):
        return [m for s, c, m in self.messages if s == 3]

    def close(self):
        self.fmu.freeInstance()


@pytest.fixture
def host(md, unzipdir):
    made = []

    def make(name="car", guid=None):
        h = Host(md, unzipdir, name, guid)
        made.append(h)
        return h

    yield make
    for h in made:
        try:
            h.close()
        except Exception:
            pass


def rms(x):
    return float(np.sqrt(np.mean(np.square(x))))


def euler_steps(fmu, nx, t, n, h=1e-4):
    """n explicit Euler steps of h of a Model Exchange instance in continuous-time mode, each a
    completed integrator step; returns the time reached."""
    from ctypes import c_double
    x, dx = (c_double * nx)(), (c_double * nx)()
    for _ in range(n):
        fmu.getContinuousStates(x, nx)
        fmu.getDerivatives(dx, nx)
        t += h
        fmu.setTime(t)
        fmu.setContinuousStates((c_double * nx)(*(np.array(x) + h * np.array(dx))), nx)
        fmu.completedIntegratorStep()
    return t
