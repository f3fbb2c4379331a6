"""The runs of a sweep file and their combination into results.csv rows, both from the Rust side:
`fullcar sweep FILE --plan` lists the runs (their results.csv inputs and each drive's FullCar FMU
start values), `fullcar sweep FILE --combine -` turns the FMU metrics of a run's drives into its
row. Nothing of the sweep file, the duty cycles, the meter or the day's assessment is written
again here, so the rows are `fullcar sweep`'s bit for bit."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path


class SweepError(ValueError):
    """A file the Rust side refuses (its message), or a `fullcar` that cannot be run."""


def fullcar_binary() -> str:
    """The `fullcar` command: $FULLCAR_BIN, else this repository's target/release/fullcar, else
    `fullcar` on the PATH."""
    env = os.environ.get("FULLCAR_BIN")
    if env:
        return env
    local = Path(__file__).resolve().parents[2] / "target" / "release" / "fullcar"
    if local.is_file():
        return str(local)
    found = shutil.which("fullcar")
    if found:
        return found
    raise SweepError("no `fullcar` command: build it (cargo build --release), put it on the "
                     "PATH or set FULLCAR_BIN")


def _fullcar(args: list[str], stdin: str | None = None) -> str:
    r = subprocess.run([fullcar_binary(), *args], input=stdin, capture_output=True, text=True)
    if r.returncode != 0:
        msg = r.stderr.strip().splitlines()
        text = msg[-1] if msg else f"fullcar exited with {r.returncode}"
        raise SweepError(text.removeprefix("error: "))
    return r.stdout


class Plan:
    """The runs of a sweep file, in `fullcar sweep`'s order (from `fullcar sweep --plan`)."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        doc = json.loads(_fullcar(["sweep", str(self.path), "--plan"]))
        self._header = doc["header"]
        self._runs = doc["runs"]
        self.runs = list(range(len(self._runs)))
        for run in self._runs:
            for d in run["drives"]:
                if d["road_file"] is not None:
                    raise SweepError(f"run {run['run']}: drive '{d['name']}': road_file: a "
                                     "measured road is fed to the FMU at every step (road.source "
                                     "= 0); the Dask runner drives the built-in road only: use "
                                     "`fullcar sweep` for measured roads")

    def header(self) -> list[str]:
        return list(self._header)

    def inputs(self, i: int) -> list[str]:
        """The defining columns of run i, as `fullcar sweep` writes them."""
        return list(self._runs[i]["inputs"])

    def task(self, i: int) -> dict:
        """What a worker needs for run i: its drives' FMU start values and durations."""
        return {"run": i, "drives": self._runs[i]["drives"]}

    def rows(self, results: list[tuple[int, list[dict]]]) -> dict[int, str]:
        """The results.csv lines of runs from their drives' FMU metrics (`fullcar sweep
        --combine`)."""
        # The numbers as text (repr: the shortest digits that round-trip), read exactly.
        def exact(k, v):
            if k == "lift_off_count":
                return v
            if k == "axes":  # the seat's x and y (three_axis = true)
                return {a: repr(float(x)) for a, x in v.items()}
            return repr(float(v))

        runs = [{"run": i, "drives": [{k: exact(k, v) for k, v in d.items()} for d in drives]}
                for i, drives in results]
        text = _fullcar(["sweep", str(self.path), "--combine", "-"], json.dumps(runs))
        lines = text.splitlines()
        return {i: line for (i, _), line in zip(results, lines)}
