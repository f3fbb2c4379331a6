"""Runs `fullcar sweep` files on Dask: the same TOML, the same runs in the same order with the
same seeds, each run simulated by FullCar.fmu through fmpy on a worker, and the same
results.csv (see README "Sweeps on a cluster: Dask")."""

from .plan import Plan, SweepError  # noqa: F401
from .cluster import run_sweep  # noqa: F401

__version__ = "0.1.0"
