"""The command line's machine-readable outputs, read by the tools an engineer would use: every
command's --json validates against its committed JSON Schema (docs/schema/), follows the one key
rule of README "Machine-readable output", and `fullcar params --out` writes an SSP 1.0 parameter
set that validates against the SSP schema (the copy fmpy ships)."""

import json
import pathlib
import re
import subprocess

import fmpy
import jsonschema
import pytest
from lxml import etree
from referencing import Registry, Resource

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = ROOT / "target" / "release" / "fullcar"
SCHEMAS = ROOT / "docs" / "schema"
SSP_SCHEMA = pathlib.Path(fmpy.__file__).parent / "ssp" / "schema"

# Keys holding dimensional numbers end in their SI unit (README "Machine-readable output").
# dB and degrees are allowed as the units of gains and phases.
UNIT_SUFFIX = re.compile(r"(^|_)(m|s|m_s|m_s2|m3|hz|db|deg|m_s1_75|n|rad_s2|pct)$")
# Numbers without a unit: counts, seeds, ratios, and values inside an object that names its unit.
DIMENSIONLESS = {
    "seed", "steps", "events", "mode", "largest_relative_deviation", "damping_ratio", "crest_factor",
    "seat_z", "body_z", "seat_a", "body_a", "printed", "likely", "a", "b", "x0",
    "lift_off_events", "lift_off_runs", "seeds", "energy_share", "dose_share", "runs", "resumed", "threads",
    "relative_error", "evaluations", "dof", "p_eu_a8_above_action", "p_eu_a8_above_limit",
    "p_nho09_aren_above_limit", "p_nho09_aren_above_action", "conditions",
    "beyond_end_stop_share", "dynamic_tire_load_ratio",
}


def fullcar(*args):
    if not BIN.exists():
        pytest.fail(f"{BIN} missing: run `cargo build --release` first")
    r = subprocess.run([str(BIN), *args], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    return r.stdout


def registry():
    resources = []
    for p in SCHEMAS.glob("*.schema.json"):
        resources.append((p.name, Resource.from_contents(json.loads(p.read_text()))))
    return Registry().with_resources(resources)


def validate(doc, name):
    schema = json.loads((SCHEMAS / f"{name}.schema.json").read_text())
    jsonschema.Draft202012Validator(schema, registry=registry()).validate(doc)


def numeric_keys(v, path=""):
    """(path, key) of every number (or list of numbers) outside an object carrying a `unit`."""
    if isinstance(v, dict):
        with_unit = "unit" in v
        for k, x in v.items():
            numbers = isinstance(x, (int, float)) and not isinstance(x, bool)
            numbers |= isinstance(x, list) and bool(x) and all(
                isinstance(y, (int, float)) and not isinstance(y, bool) for y in x)
            if numbers and not with_unit:
                yield path, k
            yield from numeric_keys(x, f"{path}.{k}")
    elif isinstance(v, list):
        for x in v:
            yield from numeric_keys(x, path + "[]")


def check_key_rule(doc):
    # A map keyed by names (e.g. excitations) whose own key carries the unit passes its unit on.
    bad = [f"{p}.{k}" for p, k in numeric_keys(doc)
           if not UNIT_SUFFIX.search(k) and k not in DIMENSIONLESS
           and not UNIT_SUFFIX.search(p.rsplit(".", 1)[-1])
           and "mode_shapes" not in k and "limits" not in p]
    assert not bad, f"numbers without a unit in their key: {bad}"


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    return tmp_path_factory.mktemp("cli")


def cases(out):
    return {
        "modes": ["modes", "--json"],
        "frf": ["frf", "--json", "--points", "40", "--channels", "body,suspension_rl",
                "--out", str(out / "frf")],
        "simulate": ["simulate", "--json", "--duration", "2", "--out", str(out / "sim")],
        "exposure": ["exposure", "--json", "--duration", "10", "--seeds", "2"],
        "exposure-spectral": ["exposure", "--json", "--method", "spectral", "--road", "C"],
        "params": ["params", "--json"],
        "export-system": ["export-system", "--json", "--duration", "1", "--out", str(out / "ex")],
        "exposure-cycle": ["exposure", "--json", "--cycle",
                           str(ROOT / "examples" / "cycles" / "tractor_day.toml")],
        "exposure-cycle-spectral": ["exposure", "--json", "--method", "spectral", "--cycle",
                                    str(ROOT / "examples" / "cycles" / "tractor_day.toml")],
        "sweep": ["sweep", str(ROOT / "examples" / "sweeps" / "speed_roads.toml"), "--json",
                  "--out", str(out / "sweep")],
        "sweep-spectral": ["sweep", str(ROOT / "examples" / "sweeps" / "tractor_seat_spectral.toml"),
                           "--method", "spectral", "--json", "--out", str(out / "sweep-spectral")],
    }


@pytest.mark.parametrize("name", ["modes", "frf", "simulate", "exposure", "params", "export-system",
                                  "exposure-cycle", "sweep", "exposure-spectral",
                                  "exposure-cycle-spectral", "sweep-spectral"])
def test_each_command_json_matches_its_schema_and_the_key_rule(name, out):
    doc = json.loads(fullcar(*cases(out)[name]))
    validate(doc, name)
    if name != "params":  # the parameter table gives each row's unit in its `unit` member
        check_key_rule(doc)


def test_exposure_trade_offs_match_the_schema_and_the_key_rule():
    doc = json.loads(fullcar("exposure", "--json", "--duration", "10", "--no-spread", "--trade-offs",
                             "--end-stop-gap", "0.01"))
    validate(doc, "exposure")
    check_key_rule(doc)
    t = doc["run"]["trade_offs"]
    assert t["end_stop_gap_m"] == 0.01 and 0 < t["beyond_end_stop_share"] < 1
    # The SEAT value is the ratio of the two r.m.s. it prints, the seat's the run's own aw.
    assert t["seat_value_pct"] == pytest.approx(100 * t["aw_seat_m_s2"] / t["aw_floor_m_s2"], rel=1e-12)
    assert t["aw_seat_m_s2"] == pytest.approx(doc["run"]["aw_m_s2"], rel=1e-12)
    assert "trade_offs" not in json.loads(fullcar("exposure", "--json", "--duration", "2", "--no-spread"))["run"]


def test_simulate_at_the_paper_step_matches_the_schema(out):
    doc = json.loads(fullcar("simulate", "--json", "--duration", "2", "--step", "0.08825"))
    validate(doc, "simulate")
    assert [m["refused"] is not None for m in doc["methods"]] == [False, True, False]


def test_paper_json_is_one_document_matching_its_schema(out):
    doc = json.loads(fullcar("paper", "--json", "--out", str(out / "paper")))
    validate(doc, "paper")
    check_key_rule(doc)


def test_a_renamed_key_fails_the_schema(out):
    doc = json.loads(fullcar("simulate", "--json", "--duration", "1", "--solver", "newmark"))
    doc["speed"] = doc.pop("speed_m_s")
    with pytest.raises(jsonschema.ValidationError):
        validate(doc, "simulate")


def test_params_writes_a_parameter_set_valid_under_the_ssp_schema(out):
    path = out / "car.ssv"
    fullcar("params", "--out", str(path))
    schema = etree.XMLSchema(etree.parse(str(SSP_SCHEMA / "SystemStructureParameterValues.xsd")))
    doc = etree.parse(str(path))
    assert schema.validate(doc), schema.error_log
    ns = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
          "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon"}
    params = doc.findall(".//ssv:Parameter", ns)
    table = json.loads(fullcar("params", "--json"))["parameters"]
    assert [p.get("name") for p in params] == [r["name"] for r in table]
    for p, r in zip(params, table):
        assert p.get("description") == r["description"]
        value = p[0]
        assert float(value.get("value")) == r["default"], r["name"]
        assert (value.get("unit") or "") == r["unit"], r["name"]
    units = {u.get("name") for u in doc.findall(".//ssc:Unit", ns)}
    assert {r["unit"] for r in table if r["unit"]} <= units


def test_one_parameter_file_sets_the_cli_and_the_fmu_alike(out, fmu_path):
    """The .ssv `params --out` writes, edited, gives the FMU (through fmpy's own SSP reader) and
    the CLI the same car: the FMU's modal.f* equal `modes --params`."""
    from fmpy import simulate_fmu
    from fmpy.ssp.ssd import read_ssv

    path = out / "lf.ssv"
    fullcar("params", "--out", str(path))
    text = path.read_text().replace('<ssv:Real value="1.55" unit="m"/>',
                                    '<ssv:Real value="1.5" unit="m"/>')
    path.write_text(text)
    casts = {"Real": float, "Integer": int, "Boolean": lambda v: v == "true"}
    start = {p.name: casts[p.type](p.value) for p in read_ssv(str(path)).parameters}
    assert start["geometry.lf"] == 1.5
    r = simulate_fmu(fmu_path, stop_time=0.02, output_interval=0.01, start_values=start,
                     output=[f"modal.f{i}" for i in range(1, 9)])
    fmu = [float(r[f"modal.f{i}"][-1]) for i in range(1, 9)]
    cli = json.loads(fullcar("modes", "--json", "--params", str(path)))["natural_frequencies_hz"]
    assert cli == pytest.approx(fmu, rel=1e-12)
    # Table 2 of the paper, computed with lf = 1.50 m: f2 = 1.9389 Hz.
    assert cli[1] == pytest.approx(1.9389, abs=1e-4)
