"""A strict FMI host on fmpy's low-level API, behaving as Reference-FMUs' `fmusim` does: every
call must return OK (a warning stops the run, as it stops fmusim, OMSimulator and fmucontainer),
and every declared variable is read after initialization and after every step.

Model Exchange runs fmusim's loop: forward Euler at the step size, event indicators checked after
each step, an event iteration where one changes sign, fmi2CompletedIntegratorStep after every
step. `set_inputs` chooses whether the inputs are set before each derivative evaluation (a host
interpolating its inputs) or only once before initialization (fmusim's and fmpy's loops, which do
not set inputs before every fmi2GetDerivatives).

Coupled systems (SSP files) run as libcosim and ecos run them: each component with the
parameters of its ParameterBinding, an initial exchange in initialization mode, then Jacobi:
every component steps, then every connection passes its value (values only)."""

import math
import zipfile
import xml.etree.ElementTree as ET
from ctypes import c_double, c_int

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave


class NotOk(AssertionError):
    """A call returned a status other than OK."""


def _strict(fmu, messages):
    """Wraps every FMI call of `fmu` so that any status but OK raises NotOk with the logged
    messages (fmpy raises only above Warning)."""
    call = fmu._call

    def checked(fname, *args):
        try:
            res = call(fname, *args)
        except Exception as e:
            raise NotOk(f"{fname} failed ({e}); log: {messages[-5:]}") from None
        if fmu._functions[fname].restype == c_int and res != 0:
            raise NotOk(f"{fname} returned status {res}; log: {messages[-5:]}")
        return res

    fmu._call = checked


def _size(v, md):
    """Number of elements of variable `v` (1 for a scalar; an FMI 3.0 array's dimensions)."""
    n = 1
    for d in getattr(v, "dimensions", None) or []:
        if d.start is not None:
            n *= int(d.start)
        else:
            n *= int(next(p.start for p in md.modelVariables if p.valueReference == d.valueReference))
    return n


class Instance:
    """One instance of one archive, strict, in CS or ME, FMI 2.0 or 3.0."""

    def __init__(self, path, interface, unzipdir, name):
        self.md = md = read_model_description(path)
        self.v3 = md.fmiVersion.startswith("3")
        self.me = interface == "ME"
        self.messages = []
        self.name = name
        ident = (md.modelExchange if self.me else md.coSimulation).modelIdentifier
        cls = {(False, False): FMU2Slave, (False, True): FMU2Model,
               (True, False): FMU3Slave, (True, True): FMU3Model}[(self.v3, self.me)]
        self.fmu = cls(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=ident,
                       instanceName=name)
        if self.v3:
            def log(env, status, category, message):
                self.messages.append((status, category.decode(), message.decode()))
            self.fmu.instantiate(loggingOn=True, logMessage=log)
        else:
            from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                                   fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
            from fmpy import calloc, free

            def log(env, instance, status, category, message):
                self.messages.append((status, category.decode(), message.decode()))
            cb = fmi2CallbackFunctions()
            cb.logger = fmi2CallbackLoggerTYPE(log)
            cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
            cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
            self._callbacks = cb
            self.fmu.instantiate(callbacks=cb, loggingOn=True)
        _strict(self.fmu, self.messages)
        self.vars = {v.name: v for v in md.modelVariables}
        self.by_type = {}
        for v in md.modelVariables:
            self.by_type.setdefault(v.type, []).append(v)
        self.t = 0.0
        self.reads = 0

    # -- values -------------------------------------------------------------------------------

    def set(self, name, value):
        v = self.vars[name]
        if self.v3:
            f = {"Float64": self.fmu.setFloat64, "Int32": self.fmu.setInt32,
                 "Boolean": self.fmu.setBoolean, "String": self.fmu.setString}[v.type]
        else:
            f = {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger,
                 "Boolean": self.fmu.setBoolean, "String": self.fmu.setString}[v.type]
        f([v.valueReference], [value])

    def get(self, name):
        v = self.vars[name]
        if self.v3:
            f = {"Float64": self.fmu.getFloat64, "Int32": self.fmu.getInt32}[v.type]
        else:
            f = {"Real": self.fmu.getReal, "Integer": self.fmu.getInteger}[v.type]
        return f([v.valueReference])[0]

    def read_all(self):
        """Reads every declared variable (one call per type, as fmusim's recorder does); returns
        {name: value} and checks that every Real is finite."""
        out = {}
        for ty, vs in self.by_type.items():
            vrs = [v.valueReference for v in vs]
            if self.v3:
                n = sum(_size(v, self.md) for v in vs)
                get = {"Float64": self.fmu.getFloat64, "Int32": self.fmu.getInt32,
                       "Boolean": self.fmu.getBoolean, "String": self.fmu.getString}[ty]
                values = get(vrs, nValues=n)
                it = iter(values)
                for v in vs:
                    k = _size(v, self.md)
                    vals = [next(it) for _ in range(k)]
                    out[v.name] = vals[0] if k == 1 else vals
            else:
                get = {"Real": self.fmu.getReal, "Integer": self.fmu.getInteger,
                       "Boolean": self.fmu.getBoolean, "String": self.fmu.getString}[ty]
                for v, x in zip(vs, get(vrs)):
                    out[v.name] = x
        for k, x in out.items():
            xs = x if isinstance(x, list) else [x]
            for e in xs:
                if isinstance(e, float):
                    assert math.isfinite(e), f"{self.name}: {k} = {e}"
        self.reads += 1
        return out

    # -- life cycle ---------------------------------------------------------------------------

    def enter_init(self, start=0.0):
        if self.v3:
            self.fmu.enterInitializationMode(startTime=start)
        else:
            self.fmu.setupExperiment(startTime=start)
            self.fmu.enterInitializationMode()
        self.t = start

    def exit_init(self):
        self.fmu.exitInitializationMode()
        if self.me:
            self._event_iteration()
            self.fmu.enterContinuousTimeMode()
            self.nx = len(self.md.derivatives)
            self.nz = self.md.numberOfEventIndicators or 0
            self.x = (c_double * self.nx)()
            self.dx = (c_double * self.nx)()
            self.z = (c_double * max(self.nz, 1))()
            self.z_prev = (c_double * max(self.nz, 1))()
            self.fmu.getContinuousStates(self.x, self.nx)
            if self.nz:
                self.fmu.getEventIndicators(self.z_prev, self.nz)

    def _event_iteration(self):
        while True:
            if self.v3:
                more = self.fmu.updateDiscreteStates()[0]
            else:
                more = self.fmu.newDiscreteStates()[0]
            if not more:
                return

    def do_step(self, h, inputs=None):
        """One communication step (CS) or one forward-Euler step (ME); `inputs(t)` gives
        {name: value} set before the step (CS) or before each derivative evaluation (ME)."""
        if not self.me:
            if inputs:
                for k, x in inputs(self.t).items():
                    self.set(k, x)
            self.fmu.doStep(self.t, h)
            self.t += h
            return
        if inputs:
            for k, x in inputs(self.t).items():
                self.set(k, x)
        if self.v3:
            self.fmu.getContinuousStateDerivatives(self.dx, self.nx)
        else:
            self.fmu.getDerivatives(self.dx, self.nx)
        self.t += h
        self.fmu.setTime(self.t)
        for i in range(self.nx):
            self.x[i] += h * self.dx[i]
        self.fmu.setContinuousStates(self.x, self.nx)
        if self.nz:
            self.fmu.getEventIndicators(self.z, self.nz)
            if any((a > 0) != (b > 0) for a, b in zip(self.z_prev[: self.nz], self.z[: self.nz])):
                self.fmu.enterEventMode()
                self._event_iteration()
                self.fmu.enterContinuousTimeMode()
                self.fmu.getContinuousStates(self.x, self.nx)
                self.fmu.getEventIndicators(self.z, self.nz)
            for i in range(self.nz):
                self.z_prev[i] = self.z[i]
        self.fmu.completedIntegratorStep()

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def run(path, interface, unzipdir, steps, h, params=None, inputs=None, set_inputs=True,
        name="strict"):
    """Runs one archive strictly; returns the instance's reads [after init, after each step]."""
    inst = Instance(path, interface, unzipdir, name)
    for k, x in (params or {}).items():
        inst.set(k, x)
    if inputs:
        for k, x in inputs(0.0).items():
            inst.set(k, x)
    inst.enter_init()
    inst.exit_init()
    rows = [inst.read_all()]
    for _ in range(steps):
        inst.do_step(h, inputs if set_inputs else None)
        rows.append(inst.read_all())
    inst.close()
    return rows


# -- SSP systems ------------------------------------------------------------------------------


def _ssd(path):
    with zipfile.ZipFile(path) as z:
        return z.read("SystemStructure.ssd").decode()


def ssp_step(path):
    """The step of the system's default experiment (its FixedStepAlgorithm annotation)."""
    root = ET.fromstring(_ssd(path))
    for e in root.iter():
        for k, v in e.attrib.items():
            if k.split("}")[-1] in ("baseStepSize", "stepSize"):
                return float(v)
    raise AssertionError(f"{path}: no step size in the default experiment")


def run_ssp(path, tmp, t_end, observe=()):
    """Runs the SSP system at `path` strictly (see the module docs); returns {(instance,
    variable): [value after each step and exchange]} for `observe`, the step, and the same
    variables as the exchange read them (after the step, before the exchange)."""
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(path)
    h = ssp_step(path)
    with zipfile.ZipFile(path) as z:
        z.extractall(tmp)
    units = {}
    comps = {}
    for e in ssd.system.elements:
        fmu = str(tmp / e.source)
        if fmu not in units:
            units[fmu] = extract(fmu, unzipdir=str(tmp / ("unzip_" + e.source.replace("/", "_"))))
        inst = Instance(fmu, "CS", units[fmu], e.name)
        for b in e.parameterBindings:
            for s in b.parameterValues:
                for p in s.parameters:
                    value = {"Real": float, "Integer": int, "Boolean": lambda x: x == "true",
                             "String": str}[p.type](p.value)
                    inst.set(p.name, value)
        comps[e.name] = inst
    links = [(c.startElement, c.startConnector, c.endElement, c.endConnector)
             for c in ssd.system.connections]

    def exchange():
        values = [(b, bv, comps[a].get(av)) for a, av, b, bv in links]
        for b, bv, x in values:
            comps[b].set(bv, x)

    for inst in comps.values():
        inst.enter_init()
    # Two rounds: outputs that depend on inputs (the Tire's force on the hub) settle.
    exchange()
    exchange()
    for inst in comps.values():
        inst.exit_init()
    for inst in comps.values():
        inst.read_all()
    out = {k: [] for k in observe}
    sent = {k: [] for k in observe}
    for _ in range(round(t_end / h)):
        for inst in comps.values():
            inst.do_step(h)
        # The values the exchange passes on (an output with direct feedthrough changes once its
        # inputs are set).
        for (n, var) in observe:
            sent[(n, var)].append(comps[n].get(var))
        exchange()
        reads = {n: inst.read_all() for n, inst in comps.items()}
        for (n, var) in observe:
            out[(n, var)].append(reads[n][var])
    for inst in comps.values():
        inst.close()
    return out, h, sent
