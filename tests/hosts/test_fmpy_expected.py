"""FullCar's expected.* calculated parameters (the stationary method's seat aw and 8 h day) through
fmpy on a strict host: equal to `fullcar exposure --method spectral --json --periods 8h` for the
same car and speed, read without stepping in FMI 2.0 and 3.0, Co-Simulation and Model Exchange;
fixed after initialization; 0 with expected.valid = 0 (at OK) where there is no stationary answer."""

import json
import pathlib
import subprocess

import pytest
from fmpy import extract

from strict_host import Instance

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = ROOT / "target" / "release" / "fullcar"
ARCHIVES = {"2": ROOT / "target" / "fmu" / "FullCar.fmu",
            "3": ROOT / "target" / "fmu" / "fmi3" / "FullCar.fmu"}
CASES = [(v, i) for v in ("2", "3") for i in ("CS", "ME")]
NAMES = ["expected.aw", "expected.awx", "expected.awy", "expected.A8_highest",
         "expected.aren_resultant", "expected.aren"]


@pytest.fixture(scope="module")
def unzipped(tmp_path_factory):
    return {v: extract(str(p), str(tmp_path_factory.mktemp(f"fullcar{v}")))
            for v, p in ARCHIVES.items()}


def cli(speed, seat_k):
    out = subprocess.run([str(BIN), "exposure", "--method", "spectral", "--json", "--periods",
                          "8h", "--speed", str(speed), "--set", f"seat.k={seat_k}"],
                         check=True, capture_output=True, text=True).stdout
    d = json.loads(out)
    e, t = d["expected"], d["three_axis"]
    return dict(zip(NAMES, [e["aw_m_s2"], e["awx_m_s2"], e["awy_m_s2"], t["eu_a8"]["value"],
                            t["nho09_aren"]["value"], d["daily"]["nho09_aren"]["value"]]))


def instance(version, interface, unzipped, name):
    return Instance(str(ARCHIVES[version]), interface, unzipped[version], name)


@pytest.mark.parametrize("version,interface", CASES)
def test_expected_equals_the_cli_without_stepping(version, interface, unzipped):
    """Another car (seat.k = 90 kN/m) at 12 m/s: the speed set before initialization ends counts
    (5 m/s read in initialization mode, then 12 m/s), the values equal the CLI's to the last bits
    (the same library call), and a later speed does not move them (calculated, fixed)."""
    want5, want12 = cli(5, 90000), cli(12, 90000)
    inst = instance(version, interface, unzipped, f"expected{version}{interface}")
    inst.set("seat.k", 90000.0)
    inst.set("speed", 5.0)
    inst.enter_init()
    if version == "2":
        # FMI 2.0 lets calculated parameters be read in initialization mode.
        assert inst.get("expected.valid") == 1.0
        assert abs(inst.get("expected.aw") / want5["expected.aw"] - 1) < 1e-12
    inst.set("speed", 12.0)
    inst.exit_init()
    got = inst.read_all()
    assert got["expected.valid"] == 1.0
    for n in NAMES:
        assert abs(got[n] / want12[n] - 1) < 1e-12, (n, got[n], want12[n])
    # The highest axis and the resultant are what their rules make of the three values.
    aw = [got["expected.aw"], got["expected.awx"], got["expected.awy"]]
    assert got["expected.A8_highest"] == max(aw)
    assert abs(got["expected.aren_resultant"] - sum(a * a for a in aw) ** 0.5) < 1e-12 * max(aw)
    inst.do_step(1e-3, lambda t: {"speed": 20.0})
    after = inst.read_all()
    for n in NAMES:
        assert after[n] == got[n], n
    inst.close()


NO_ANSWER = [({"road.source": 0}, "road.source = 0"), ({"speed": 0.0}, "speed = 0")]


@pytest.mark.parametrize("version,interface", CASES)
@pytest.mark.parametrize("settings,why", NO_ANSWER)
def test_no_stationary_answer_reads_zero_and_invalid_at_ok(version, interface, settings, why,
                                                           unzipped):
    inst = instance(version, interface, unzipped, "noanswer")
    for k, x in settings.items():
        inst.set(k, x)
    inst.enter_init()
    inst.exit_init()
    got = inst.read_all()  # strict: every read returned OK
    assert got["expected.valid"] == 0.0
    assert all(got[n] == 0.0 for n in NAMES)
    if interface == "CS":
        notes = [m for s, _, m in inst.messages if s == 0 and "expected.* are 0" in m]
        assert notes and why in notes[0], inst.messages
    inst.close()


def test_external_seat_has_no_stationary_answer(unzipped):
    inst = instance("2", "CS", unzipped, "coupled")
    inst.set("seat.coupling", 1)
    inst.enter_init()
    inst.exit_init()
    got = inst.read_all()
    assert got["expected.valid"] == 0.0 and got["expected.aw"] == 0.0
    assert any("seat.coupling or tire.coupling = 1" in m for _, _, m in inst.messages)
    inst.close()


@pytest.mark.parametrize("version,interface", CASES)
def test_undamped_mode_reads_zero_and_says_why(version, interface, unzipped):
    """Every damping 0: the modes inside the road's band are undamped and the stationary response
    unbounded (the CLI refuses it): the first read finds that, at OK, and Co-Simulation logs it
    after the next step."""
    dampings = ["seat.c", "front.c_susp", "rear.c_susp", "front.c_tire", "rear.c_tire"]
    sets = [a for n in dampings for a in ("--set", f"{n}=0")]
    r = subprocess.run([str(BIN), "exposure", "--method", "spectral", *sets],
                       capture_output=True, text=True)
    assert r.returncode != 0 and "damping ratio" in r.stderr
    inst = instance(version, interface, unzipped, "undamped")
    for n in dampings:
        inst.set(n, 0.0)
    inst.enter_init()
    inst.exit_init()
    got = inst.read_all()
    assert got["expected.valid"] == 0.0 and all(got[n] == 0.0 for n in NAMES)
    inst.do_step(1e-3)
    if interface == "CS":
        notes = [m for s, _, m in inst.messages if s == 0 and "expected.* are 0" in m]
        assert notes and "damping ratio" in notes[0], inst.messages
    inst.close()
