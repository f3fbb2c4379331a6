"""One run on a worker: FullCar.fmu through fmpy, one FMU instance per drive (a duty cycle's
period is one drive) started with the values `fullcar sweep --plan` lists, communication steps
of 1 s, the metrics read from the comfort outputs at the end (the client combines them with
`fullcar sweep --combine`). The FMU arrives as bytes (no shared file system): it is unpacked
once per worker process into a temporary directory, keyed by its SHA-256."""

from __future__ import annotations

import hashlib
import math
import os
import sys
import tempfile

_UNPACKED: dict[str, tuple] = {}
_CALLBACKS = None

_STATUS = ["OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING"]


def _log_to_stderr(component, instance, status, category, message):
    """The FMU's log messages on stderr (fmpy's default logger prints them on stdout, between
    the results)."""
    label = _STATUS[status] if 0 <= status < len(_STATUS) else str(status)
    text = message.decode("utf-8", "replace") if isinstance(message, bytes) else str(message)
    print(f"[{label}] {text}", file=sys.stderr, flush=True)


def _callbacks():
    """fmi2 callbacks with the stderr logger (kept alive for the process: the FMU holds them)."""
    global _CALLBACKS
    if _CALLBACKS is None:
        from ctypes import byref

        from fmpy import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(_log_to_stderr)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        try:  # fmpy's C proxy formats the variadic message before it reaches Python
            from fmpy.logging import addLoggerProxy

            addLoggerProxy(byref(cb))
        except Exception:  # noqa: BLE001 - the unformatted message is still printed
            pass
        _CALLBACKS = cb
    return _CALLBACKS


def _unpack(fmu_bytes: bytes):
    from fmpy import extract, read_model_description

    key = hashlib.sha256(fmu_bytes).hexdigest()
    if key not in _UNPACKED:
        tmp = tempfile.mkdtemp(prefix=f"fullcar-{key[:12]}-")
        path = os.path.join(tmp, "FullCar.fmu")
        with open(path, "wb") as f:
            f.write(fmu_bytes)
        unzip = extract(path, unzipdir=os.path.join(tmp, "unzip"))
        md = read_model_description(path)
        _UNPACKED[key] = (unzip, md, {v.name: v for v in md.modelVariables})
    return _UNPACKED[key]


def _value(var, text: str):
    if var.type == "Real":
        return float(text)
    if var.type == "Integer":
        return int(text)
    if var.type == "Boolean":
        if text not in ("true", "false"):
            raise ValueError(f"{var.name}: '{text}' is not true or false")
        return text == "true"
    return text


def run_drive(fmu_bytes: bytes, drive: dict) -> dict:
    """Simulates one drive in a fresh FMU instance: aw, MTVV, VDV, crest factor and lift-off
    count from the FMU's outputs."""
    from fmpy.fmi2 import FMU2Slave

    unzip, md, vars_ = _unpack(fmu_bytes)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="run")
    fmu.instantiate(callbacks=_callbacks())
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        if drive["road_file"] is not None:
            raise ValueError(f"a measured road ({drive['road_file']}) is fed to the FMU at every "
                             "step (road.source = 0); the Dask runner drives the built-in road "
                             "only: use `fullcar sweep` for measured roads")
        starts = {}
        for name, text in drive["starts"]:
            if name not in vars_:
                raise ValueError(f"unknown parameter '{name}'")
            starts[name] = _value(vars_[name], text)
        for name, value in starts.items():
            v = vars_[name]
            if v.type == "Real":
                fmu.setReal([v.valueReference], [float(value)])
            elif v.type in ("Integer", "Enumeration"):
                fmu.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                fmu.setBoolean([v.valueReference], [bool(value)])
        fmu.exitInitializationMode()
        # 1 s communication steps ending on whole seconds, then the rest: the slices of the
        # command line's progress loop, so both take the same internal steps.
        d = drive["measure_s"]
        whole = math.floor(d)
        for s in range(whole):
            fmu.doStep(currentCommunicationPoint=float(s), communicationStepSize=1.0)
        if d > whole:
            fmu.doStep(currentCommunicationPoint=float(whole),
                       communicationStepSize=d - float(whole))
        real = [vars_[n].valueReference for n in
                ("comfort.aw", "comfort.mtvv", "comfort.vdv", "comfort.crest_factor")]
        aw, mtvv, vdv, crest = fmu.getReal(real)
        (lift,) = fmu.getInteger([vars_["tire.lift_off_count"].valueReference])
        axes = None
        if starts.get("seat.axes") == 1:  # a sweep with three_axis = true: x and y too
            names = ("comfort_x.aw", "comfort_x.vdv", "comfort_y.aw", "comfort_y.vdv")
            values = fmu.getReal([vars_[n].valueReference for n in names])
            axes = dict(zip(("aw_x", "vdv_x", "aw_y", "vdv_y"), values))
        fmu.terminate()
    finally:
        fmu.freeInstance()
    out = {"aw": aw, "mtvv": mtvv, "vdv": vdv, "crest_factor": crest, "lift_off_count": int(lift)}
    if axes is not None:
        out["axes"] = axes
    return out


def run_task(fmu_bytes: bytes, task: dict) -> tuple[int, list[dict]]:
    """A whole run: its drives in order, each drive's FMU metrics."""
    return task["run"], [run_drive(fmu_bytes, d) for d in task["drives"]]
