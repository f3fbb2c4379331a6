"""FullCar with nonlinear suspension elements (docs/domain.md section 6) through fmpy on a strict
host, FMI 2.0 and 3.0 Co-Simulation: Newmark with the elements gives `fullcar exposure --json`'s
aw, MTVV and VDV for the same drive (the same library integrator; exposure runs Newmark for a
nonlinear car); solver.cfd_max_step is the stiffest configuration's limit, below the linear
car's; a restored FMU state continues bit for bit; the state-space solver is refused by name."""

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
DURATION, SPEED, SEED = 4.0, 10.0, 3
ELEMENTS = {"front.rebound_ratio": 3.0, "front.bump_stop_k": 2e5, "front.bump_stop_gap": 0.005}


@pytest.fixture(scope="module")
def unzipped(tmp_path_factory):
    return {v: extract(str(p), str(tmp_path_factory.mktemp(f"fullcar{v}")))
            for v, p in ARCHIVES.items()}


def cli():
    args = [str(BIN), "exposure", "--json", "--no-spread", "-q", "--duration", str(DURATION),
            "--speed", str(SPEED), "--seed", str(SEED), "--road", "D"]
    for k, v in ELEMENTS.items():
        args += ["--set", f"{k}={v}"]
    return json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)


def car(version, unzipped, name, solver=1, elements=ELEMENTS):
    inst = Instance(str(ARCHIVES[version]), "CS", unzipped[version], name)
    starts = {"solver": solver, "solver.step": 1e-3, "road.class": 4, "road.seed": SEED,
              "speed": SPEED, **elements}
    for k, x in starts.items():
        inst.set(k, x)
    inst.enter_init()
    inst.exit_init()
    return inst


@pytest.mark.parametrize("version", ["2", "3"])
def test_newmark_with_the_elements_gives_the_clis_figures(version, unzipped):
    want = cli()
    assert want["nonlinear_elements"]["solver"] == "newmark"
    inst = car(version, unzipped, f"nl{version}")
    for _ in range(round(DURATION / 0.1)):
        inst.do_step(0.1)
    got = inst.read_all()
    for fmu, key in [("comfort.aw", "aw_m_s2"), ("comfort.mtvv", "mtvv_m_s2"),
                     ("comfort.vdv", "vdv_m_s1_75")]:
        assert got[fmu] == pytest.approx(want["run"][key], rel=1e-12, abs=0), fmu
    linear = car(version, unzipped, f"lin{version}", elements={})
    assert got["solver.cfd_max_step"] < 0.9 * linear.read_all()["solver.cfd_max_step"]
    inst.close()
    linear.close()


@pytest.mark.parametrize("version", ["2", "3"])
def test_a_restored_state_continues_bit_for_bit(version, unzipped):
    inst = car(version, unzipped, f"st{version}")
    for _ in range(10):
        inst.do_step(0.1)
    get, put = (("getFMUstate", "setFMUstate") if version == "2"
                else ("getFMUState", "setFMUState"))
    state, t = getattr(inst.fmu, get)(), inst.t
    for _ in range(10):
        inst.do_step(0.1)
    first = inst.read_all()
    getattr(inst.fmu, put)(state)
    inst.t = t
    for _ in range(10):
        inst.do_step(0.1)
    again = inst.read_all()
    assert again == first
    inst.close()


@pytest.mark.parametrize("version", ["2", "3"])
def test_the_state_space_solver_refuses_the_elements_by_name(version, unzipped):
    with pytest.raises(NotOk) as e:
        car(version, unzipped, f"ss{version}", solver=3)
    assert "state space" in str(e.value) and "front" in str(e.value), str(e.value)
