"""FullCar's seat designer's trade-offs (seat.trade_offs = 1, seat.end_stop_gap) through fmpy on a
strict host: equal to `fullcar exposure --trade-offs --json` for the same drive in FMI 2.0 and 3.0
Co-Simulation; off by default (0 with trade_offs.valid = 0, the other outputs unchanged); the gap
refused outside [1 mm, 0.5 m] with its range; Model Exchange refuses seat.trade_offs = 1."""

import json
import pathlib
import subprocess

import pytest
from fmpy import extract

from strict_host import Instance, NotOk

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = ROOT / "target" / "release" / "fullcar"
ARCHIVES = {"2": ROOT / "target" / "fmu" / "FullCar.fmu",
            "3": ROOT / "target" / "fmu" / "fmi3" / "FullCar.fmu"}
CORNERS = ["fr", "fl", "rr", "rl"]
DURATION, SPEED, SEED, GAP, SEAT_K = 4.0, 15.0, 3, 0.005, 60000.0


@pytest.fixture(scope="module")
def unzipped(tmp_path_factory):
    return {v: extract(str(p), str(tmp_path_factory.mktemp(f"fullcar{v}")))
            for v, p in ARCHIVES.items()}


def cli():
    """The CLI's trade-offs as the FMU names them."""
    out = subprocess.run([str(BIN), "exposure", "--trade-offs", "--json", "--duration",
                          str(DURATION), "--speed", str(SPEED), "--seed", str(SEED),
                          "--road", "D", "--end-stop-gap", str(GAP), "--set", f"seat.k={SEAT_K}"],
                         check=True, capture_output=True, text=True).stdout
    t = json.loads(out)["run"]["trade_offs"]
    want = {"trade_offs.seat_value": t["seat_value_pct"],
            "trade_offs.aw_seat": t["aw_seat_m_s2"],
            "trade_offs.aw_floor": t["aw_floor_m_s2"],
            "trade_offs.seat_travel_rms": t["seat_travel_rms_m"],
            "trade_offs.seat_travel_peak": t["seat_travel_peak_m"],
            "trade_offs.beyond_end_stop": t["beyond_end_stop_share"]}
    for w, c in enumerate(CORNERS):
        want[f"suspension_{c}.deflection_rms"] = t["suspension_rms_m"][w]
        want[f"suspension_{c}.deflection_peak"] = t["suspension_peak_m"][w]
        want[f"tire_{c}.dynamic_load_ratio"] = t["dynamic_tire_load_ratio"][w]
    return want


def drive(version, interface, unzipped, name, **extra):
    """The CLI's drive (state-space solver, 1 ms, class D, seed, speed, seat.k) with `extra`
    parameters, stepped to DURATION in 0.1 s communication steps."""
    inst = Instance(str(ARCHIVES[version]), interface, unzipped[version], name)
    starts = {"solver": 3, "solver.step": 1e-3, "road.class": 4, "road.seed": SEED, "speed": SPEED,
              "seat.k": SEAT_K, **extra}
    for k, x in starts.items():
        inst.set(k, x)
    inst.enter_init()
    inst.exit_init()
    return inst


def step_to_end(inst):
    for _ in range(round(DURATION / 0.1)):
        inst.do_step(0.1)
    return inst.read_all()


@pytest.mark.parametrize("version", ["2", "3"])
def test_cosimulation_trade_offs_equal_the_cli(version, unzipped):
    """The same library meter on the same drive: the figures equal the CLI's to 1e-12 (the FMU
    reads them at its last grid point, as the CLI does after its run); before the first step
    they read 0 with trade_offs.valid = 0."""
    want = cli()
    inst = drive(version, "CS", unzipped, f"trade{version}", **{"seat.trade_offs": 1,
                                                                   "seat.end_stop_gap": GAP})
    first = inst.read_all()
    assert first["trade_offs.valid"] == 0.0
    assert all(first[n] == 0.0 for n in want)
    got = step_to_end(inst)
    assert got["trade_offs.valid"] == 1.0
    for n, x in want.items():
        assert abs(got[n] - x) <= 1e-12 * abs(x), (n, got[n], x)
    # The gap is the one set: a share strictly between none and all of the samples.
    assert 0.0 < got["trade_offs.beyond_end_stop"] < 1.0
    inst.close()


@pytest.mark.parametrize("version", ["2", "3"])
def test_off_by_default_zero_and_invalid_the_rest_unchanged(version, unzipped):
    """Without seat.trade_offs the outputs read 0 with trade_offs.valid = 0, and every other
    output is what the run with the trade-offs gives (the meter only watches)."""
    on = step_to_end(drive(version, "CS", unzipped, f"on{version}", **{"seat.trade_offs": 1}))
    off = step_to_end(drive(version, "CS", unzipped, f"off{version}"))
    trade = set(cli()) | {"trade_offs.valid"}
    assert off["trade_offs.valid"] == 0.0 and on["trade_offs.valid"] == 1.0
    for n in trade:
        assert off[n] == 0.0, n
    for n, x in off.items():
        if n not in trade and n not in ("seat.trade_offs", "seat.end_stop_gap"):
            assert on[n] == x, n


@pytest.mark.parametrize("version", ["2", "3"])
@pytest.mark.parametrize("gap", [0.0009, 0.51, -0.01])
def test_gap_out_of_range_is_refused_with_the_range(version, gap, unzipped):
    inst = Instance(str(ARCHIVES[version]), "CS", unzipped[version], f"gap{version}")
    with pytest.raises(NotOk):
        inst.set("seat.end_stop_gap", gap)
    text = " ".join(m[-1] for m in inst.messages)
    assert "seat.end_stop_gap" in text and "0.001" in text and "0.5" in text, text


@pytest.mark.parametrize("version", ["2", "3"])
def test_model_exchange_refuses_the_trade_offs_by_name(version, unzipped):
    inst = Instance(str(ARCHIVES[version]), "ME", unzipped[version], f"me{version}")
    inst.set("seat.trade_offs", 1)
    with pytest.raises(NotOk):
        inst.enter_init()
        inst.exit_init()
    text = " ".join(m[-1] for m in inst.messages)
    assert "seat.trade_offs = 1 is Co-Simulation only" in text, text
