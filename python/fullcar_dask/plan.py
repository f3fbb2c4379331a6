"""The sweep and duty-cycle files, read as `fullcar sweep` and `fullcar exposure --cycle` read
them (src/cli/sweep.rs, src/cli/cycle.rs): the same defaults, checks, run order and seeds, and
the same text for every number in results.csv."""

from __future__ import annotations

import math
import tomllib
from decimal import Decimal
from pathlib import Path

EIGHT_HOURS_S = 8.0 * 3600.0
K_Z = 1.0
CLASSES = "ABCDEFGH"
FIXED_AXES = ("cycle", "road", "gd_n0", "speed")
HEADER_INPUTS = ["run", "cycle", "road", "gd_n0_m3", "speed_m_s", "seed"]
HEADER_TAIL = ["step_s", "duration_s", "exposure_s", "aw_m_s2", "mtvv_m_s2", "vdv_m_s1_75",
               "crest_factor", "a8_m_s2", "aren_m_s2", "vdvr_m_s1_75", "lift_off_count"]
SWEEP_KEYS = {"duration", "exposure", "step", "measure", "seeds", "mode", "axes", "run"}
CYCLE_KEYS = {"name", "step", "measure", "period"}
PERIOD_KEYS = {"name", "duration", "road", "gd_n0", "road_file", "seed", "speed", "measure", "set"}


class SweepError(ValueError):
    """A file the Rust side would refuse too."""


def rust_float(x: float) -> str:
    """A float as Rust's `f64` Display prints it: the shortest digits that round-trip, written
    without an exponent and without a trailing `.0` (`90000`, `0.00001`)."""
    x = float(x)
    if math.isnan(x):
        return "NaN"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    s = format(Decimal(repr(x)), "f")
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    return s


def value_text(name: str, v) -> str:
    """A TOML value as the `--set NAME=VALUE` text (Rust: cycle::value_text)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return rust_float(v)
    if isinstance(v, str):
        return v
    raise SweepError(f"{name}: a parameter value is a number, true/false or a string")


def seconds(v, key: str) -> float:
    """A duration: seconds, or text `2h`, `30min`, `900s` (Rust: Seconds::seconds)."""
    if isinstance(v, bool):
        raise SweepError(f"{key}: not a duration")
    if isinstance(v, (int, float)):
        s = float(v)
    elif isinstance(v, str):
        t = v.strip()
        n = 1
        if "x" in t:
            c, t = t.split("x", 1)
            n = int(c)
        if n != 1 or "," in t:
            raise SweepError(f"{key} = '{v}': one duration expected")
        t = t.strip()
        for suffix, scale in (("min", 60.0), ("h", 3600.0), ("s", 1.0)):
            if t.endswith(suffix):
                s = float(t[: -len(suffix)].strip()) * scale
                break
        else:
            s = float(t)
    else:
        raise SweepError(f"{key}: not a duration")
    if not (math.isfinite(s) and s > 0):
        raise SweepError(f"{key} = {s}: must be finite and > 0 s")
    return s


def class_gd_n0(letter: str) -> float:
    """ISO 8608 geometric mean Gd(n0) (m3), as crate::road::RoadClass::gd_n0."""
    return 16e-6 * float(4 ** CLASSES.index(letter))


def class_letter(v) -> str:
    if not isinstance(v, str) or len(v.strip()) != 1 or v.strip().upper() not in CLASSES:
        raise SweepError(f"road = '{v}': expected a class letter A-H")
    return v.strip().upper()


def _unknown(d: dict, allowed: set, where: str):
    bad = sorted(set(d) - allowed)
    if bad:
        raise SweepError(f"{where}: unknown field `{bad[0]}`")


def load_cycle(path: Path, measure: float | None):
    """A duty cycle as dicts (Rust: Cycle::load)."""
    f = tomllib.loads(path.read_text())
    _unknown(f, CYCLE_KEYS, str(path))
    periods = f.get("period", [])
    if not periods:
        raise SweepError(f"{path}: no [[period]]: a duty cycle needs at least one period")
    step = float(f.get("step", 1e-3))
    cycle_measure = seconds(f["measure"], "measure") if "measure" in f else None
    out = []
    for i, p in enumerate(periods):
        _unknown(p, PERIOD_KEYS, f"{path}: period {i + 1}")
        name = p.get("name", f"period {i + 1}")
        duration = seconds(p["duration"], "duration")
        if "road_file" in p:
            raise SweepError(f"{path}: period '{name}': road_file: a measured road is fed to the "
                             "FMU at every step (road.source = 0); the Dask runner drives the "
                             "built-in road only: use `fullcar sweep` for measured roads")
        if "road" in p and "gd_n0" in p:
            raise SweepError(f"{path}: period '{name}': give one of road (an ISO 8608 class), "
                             "gd_n0 or road_file")
        letter = class_letter(p["road"]) if "road" in p else "E"
        if measure is not None:
            m = measure
        elif "measure" in p:
            m = seconds(p["measure"], "measure")
        elif cycle_measure is not None:
            m = cycle_measure
        else:
            m = duration
        sets = {k: value_text(k, v) for k, v in p.get("set", {}).items()}
        out.append({
            "name": name, "duration_s": duration,
            "drive": {"road": letter, "gd_n0": float(p["gd_n0"]) if "gd_n0" in p else None,
                      "seed": int(p.get("seed", i + 1)), "speed": float(p["speed"]),
                      "step": step, "measure_s": m, "sets": sets},
        })
    return {"name": f.get("name", path.stem), "periods": out}


class Plan:
    """The runs of a sweep file, in `fullcar sweep`'s order."""

    def __init__(self, path: str | Path):
        path = Path(path)
        f = tomllib.loads(path.read_text())
        _unknown(f, SWEEP_KEYS, str(path))
        self.path = path
        self.duration = seconds(f["duration"], "duration") if "duration" in f else 60.0
        self.exposure = seconds(f["exposure"], "exposure") if "exposure" in f else EIGHT_HOURS_S
        measure = seconds(f["measure"], "measure") if "measure" in f else None
        self.step = float(f.get("step", 1e-3))
        seeds = f.get("seeds", 1)
        if isinstance(seeds, int):
            if seeds == 0:
                raise SweepError("seeds = 0: at least one seed")
            seeds = list(range(1, seeds + 1))
        if not seeds:
            raise SweepError("seeds = []: at least one seed")
        mode = f.get("mode", "factorial")
        conditions = []
        if mode == "factorial":
            if "run" in f:
                raise SweepError('[[run]] tables need mode = "list"')
            axes = f.get("axes", {})
            keys = [k for k in FIXED_AXES if k in axes]
            keys += sorted(k for k in axes if k not in FIXED_AXES)
            conditions = [{"params": {}}]
            for k in keys:
                values = axes[k]
                if not isinstance(values, list):
                    raise SweepError(f"axes.{k}: a list of values")
                if not values:
                    raise SweepError(f"axes.{k}: an empty list gives no runs")
                conditions = [self._assign(dict(c, params=dict(c["params"])), k, v)
                              for c in conditions for v in values]
        elif mode == "list":
            if "axes" in f:
                raise SweepError('[axes] need mode = "factorial"')
            runs = f.get("run", [])
            if not runs:
                raise SweepError('mode = "list" needs [[run]] tables')
            for r in runs:
                c = {"params": {}}
                for k, v in r.items():
                    c = self._assign(c, k, v)
                conditions.append(c)
        else:
            raise SweepError(f"mode = '{mode}': \"factorial\" or \"list\"")
        self.cycles = {}
        params = set()
        for c in conditions:
            if "cycle" in c:
                if any(k in c for k in ("road", "gd_n0", "speed")):
                    raise SweepError(f"cycle '{c['cycle']}' sets its own roads and speeds: no "
                                     "road, gd_n0 or speed with it")
                if c["cycle"] not in self.cycles:
                    self.cycles[c["cycle"]] = load_cycle(path.parent / c["cycle"], measure)
            elif "road" in c and "gd_n0" in c:
                raise SweepError("give road (a class) or gd_n0 for a run, not both")
            params |= set(c["params"])
        self.params = sorted(params)
        self.conditions = conditions
        self.runs = [(ci, s) for ci in range(len(conditions)) for s in seeds]

    @staticmethod
    def _assign(c: dict, key: str, v) -> dict:
        if key == "road":
            c["road"] = class_letter(v)
        elif key in ("gd_n0", "speed"):
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise SweepError(f"{key}: not a number")
            c[key] = float(v)
        elif key == "cycle":
            if not isinstance(v, str):
                raise SweepError("cycle: a file name")
            c["cycle"] = v
        else:
            c["params"][key] = value_text(key, v)
        return c

    def header(self) -> list[str]:
        return HEADER_INPUTS + self.params + HEADER_TAIL

    def inputs(self, i: int) -> list[str]:
        """The defining columns of run i, as `fullcar sweep` writes them."""
        ci, seed = self.runs[i]
        c = self.conditions[ci]
        v = [str(i)]
        params = [c["params"].get(p, "") for p in self.params]
        if "cycle" in c:
            cy = self.cycles[c["cycle"]]
            v += [c["cycle"], "", "", "", str(seed)] + params
            measured = 0.0
            for p in cy["periods"]:
                measured += p["drive"]["measure_s"]
            total = 0.0
            for p in cy["periods"]:
                total += p["duration_s"]
            v += [rust_float(cy["periods"][0]["drive"]["step"]), rust_float(measured),
                  rust_float(total)]
        else:
            letter = c.get("road", "E")
            gd = c.get("gd_n0", class_gd_n0(letter))
            v += ["", letter, rust_float(gd), rust_float(c.get("speed", 10.0)), str(seed)]
            v += params + [rust_float(self.step), rust_float(self.duration),
                           rust_float(self.exposure)]
        return v

    def task(self, i: int) -> dict:
        """What a worker needs for run i: its drives and how to combine them."""
        ci, seed = self.runs[i]
        c = self.conditions[ci]
        if "cycle" in c:
            cy = self.cycles[c["cycle"]]
            n = len(cy["periods"])
            periods = []
            for k, p in enumerate(cy["periods"]):
                d = dict(p["drive"], sets={**p["drive"]["sets"], **c["params"]})
                # Period k (1-based) of P drives seed (s - 1) P + k.
                d["seed"] = (max(seed, 1) - 1) * n + k + 1
                periods.append({"duration_s": p["duration_s"], "drive": d})
            return {"run": i, "cycle": True, "periods": periods}
        drive = {"road": c.get("road", "E"), "gd_n0": c.get("gd_n0"), "seed": seed,
                 "speed": c.get("speed", 10.0), "step": self.step, "measure_s": self.duration,
                 "sets": dict(c["params"])}
        return {"run": i, "cycle": False, "exposure_s": self.exposure,
                "periods": [{"duration_s": self.exposure, "drive": drive}]}


def powi4(x: float) -> float:
    """x^4 as Rust's powi(4) evaluates it (two squarings)."""
    y = x * x
    return y * y


def combine(task: dict, drives: list[dict]) -> list[str]:
    """The metric columns of a run from its drives' comfort outputs (Rust: Plan::simulate, with
    comfort::exposure::assess)."""
    periods = [(K_Z * d["aw"], K_Z * d["vdv"], d["measured_s"], p["duration_s"])
               for d, p in zip(drives, task["periods"])]
    energy = 0.0
    for aw, _, _, t in periods:
        energy += aw * aw * t
    aren = math.sqrt(energy / EIGHT_HOURS_S)
    dose = 0.0
    for _, vdv, m, t in periods:
        dose += powi4(vdv * (t / m) ** 0.25 if m > 0 else 0.0)
    vdvr = dose ** 0.25
    if task["cycle"]:
        total = 0.0
        for p in task["periods"]:
            total += p["duration_s"]
        aw = math.sqrt(energy / total)
        mtvv = 0.0
        crest = 0.0
        vdv4 = 0.0
        for d in drives:
            mtvv = max(mtvv, d["mtvv"])
            crest = max(crest, d["crest_factor"])
            vdv4 += powi4(d["vdv"])
        vdv = vdv4 ** 0.25
    else:
        d = drives[0]
        aw, mtvv, vdv, crest = d["aw"], d["mtvv"], d["vdv"], d["crest_factor"]
    lift = sum(d["lift_off_count"] for d in drives)
    return [rust_float(x) for x in (aw, mtvv, vdv, crest, aren, aren, vdvr)] + [str(lift)]
