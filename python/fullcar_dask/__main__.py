"""fullcar-dask SWEEP.toml --out DIR --fmu FullCar.fmu [--scheduler tcp://HOST:PORT]"""

import argparse
import sys

from .cluster import run_sweep
from .plan import SweepError


def main(argv=None):
    p = argparse.ArgumentParser(prog="fullcar-dask", description=__doc__)
    p.add_argument("file", help="sweep file (TOML), as `fullcar sweep` takes it")
    p.add_argument("--out", required=True, help="output directory (results.csv)")
    p.add_argument("--fmu", default="target/fmu/FullCar.fmu", help="FullCar.fmu to ship")
    p.add_argument("--scheduler", help="tcp://HOST:PORT of a running Dask scheduler; default: "
                   "a LocalCluster on this machine")
    p.add_argument("--workers", type=int, help="LocalCluster worker processes (default: cores)")
    p.add_argument("--quiet", "-q", action="store_true", help="no progress on stderr")
    a = p.parse_args(argv)

    def progress(done, total):
        if not a.quiet and sys.stderr.isatty():
            print(f"\r{done}/{total} runs", end="", file=sys.stderr, flush=True)

    # Every error is one line, as the CLI's: the sweep's own, Ctrl-C, and whatever a worker or the
    # FMU raised (its type and message, no traceback).
    try:
        runs, resumed = run_sweep(a.file, a.out, a.fmu, a.scheduler, a.workers, progress)
    except SweepError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"error: interrupted (Ctrl-C): the complete rows are in {a.out}/results.csv; the "
              "same command resumes the sweep", file=sys.stderr)
        return 130
    except Exception as e:  # noqa: BLE001 - reported in one line, not as a traceback
        msg = " ".join(str(e).split()) or "no message"
        print(f"error: {type(e).__name__}: {msg}", file=sys.stderr)
        return 1
    if not a.quiet and sys.stderr.isatty():
        print(file=sys.stderr)
    print(f"sweep {a.file}: {runs} runs ({resumed} from an earlier run of it) -> {a.out}/results.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
