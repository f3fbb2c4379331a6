"""Shared by the examples: where the FMUs are, the command-line options every example takes, and
writing a CSV (with a matplotlib figure beside it when matplotlib is installed)."""

import argparse
import csv
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMUS = ROOT / "target" / "fmu"


def arguments(description, duration):
    """--duration (s), --fmu-dir and --out (directory for the CSV and PNG files). As with the
    `fullcar` commands, nothing is written without --out; each file written is named on stdout."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--duration", type=float, default=duration, help="simulated time (s)")
    ap.add_argument("--fmu-dir", default=str(FMUS),
                    help="directory with FullCar.fmu and Seat.fmu (`cargo run --release -- fmu`)")
    ap.add_argument("--out", default=None,
                    help="directory for the CSV (and PNG) files; without it nothing is written")
    args = ap.parse_args()
    if args.out is None:
        print("no --out: the results are printed, no file is written")
    else:
        args.out = pathlib.Path(args.out)
        args.out.mkdir(parents=True, exist_ok=True)
    args.fmu_dir = pathlib.Path(args.fmu_dir)
    return args


def output(args, name):
    """The path of file `name` in --out, or None without --out (then nothing is written)."""
    return None if args.out is None else args.out / name


def write_csv(path, columns):
    """columns: {name: sequence}, all of the same length; returns the path (None: not written)."""
    if path is None:
        return None
    names = list(columns)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        for row in zip(*(columns[n] for n in names)):
            w.writerow([repr(float(x)) for x in row])
    print(f"wrote {path}")
    return path


def plot(path, x, series, xlabel, ylabel, title):
    """A line plot of {label: y} against x as PNG when matplotlib is installed; returns whether
    it was written (the CSV beside it has the same data)."""
    if path is None:
        return False
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    fig, ax = plt.subplots(figsize=(8, 4))
    for label, y in series.items():
        ax.plot(x, y, label=label, linewidth=0.8)
    ax.set(xlabel=xlabel, ylabel=ylabel, title=title)
    ax.legend(loc="best")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(f"wrote {path}")
    return True


def plot_panels(path, x, panels, xlabel, title):
    """Stacked axes sharing x, one per (ylabel with unit, {label: y}), as PNG when matplotlib is
    installed; returns the path written, or None."""
    if path is None:
        return None
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 2.6 * len(panels)), sharex=True)
    for ax, (ylabel, series) in zip(axes, panels):
        for label, y in series.items():
            ax.plot(x, y, label=label, linewidth=0.8)
        ax.set_ylabel(ylabel)
        ax.legend(loc="best")
        ax.grid(True, alpha=0.3)
    axes[0].set_title(title)
    axes[-1].set_xlabel(xlabel)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(f"wrote {path}")
    return path
