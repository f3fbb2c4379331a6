"""`fullcar export-system`'s system.json is usable without reading the source: validated against
its schema (docs/schema/system.schema.json), rebuilt as an LTI system (scipy.signal.StateSpace)
from the names, C and D in the file alone, its frequency response H = C (jwI - A)^-1 B + D
equals `fullcar frf`'s (single wheels and both tracks with the rear delay), for the paper's car and
a modified seat. (scipy.signal.freqresp would go through a transfer function, which is badly
conditioned at order 16: the resolvent is evaluated directly.)"""

import csv
import json
import pathlib
import subprocess

import jsonschema
import numpy as np
import pytest
from scipy import signal

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = ROOT / "target" / "release" / "fullcar"
FREQS = [1.0, 2.0, 4.0, 8.0, 16.0]


def fullcar(*args):
    r = subprocess.run([str(BIN), *args], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return r.stdout


@pytest.mark.parametrize("sets", [[], ["--set", "seat.k=50000"]])
def test_system_json_rebuilds_the_frf(tmp_path, sets):
    fullcar("export-system", "--duration", "0.01", "--speed", "10", "--out", str(tmp_path / "ex"),
            *sets)
    sys_doc = json.loads((tmp_path / "ex" / "system.json").read_text())
    schema = json.loads((ROOT / "docs" / "schema" / "system.schema.json").read_text())
    jsonschema.Draft202012Validator(schema).validate(sys_doc)

    a, b, c, d = (np.array(sys_doc[k]) for k in "abcd")
    states = [s["name"] for s in sys_doc["states"]]
    inputs = [s["name"] for s in sys_doc["inputs"]]
    outputs = [s["name"] for s in sys_doc["outputs"]]
    assert a.shape == (len(states), len(states)) and b.shape == (len(states), len(inputs))
    assert c.shape == (len(outputs), len(states)) and d.shape == (len(outputs), len(inputs))
    seat = outputs.index("seat.z")
    assert sys_doc["outputs"][seat]["unit"] == "m"

    fullcar("frf", "--fmin", "1", "--fmax", "16", "--points", "5", "--out", str(tmp_path / "frf"),
            "--channels", "suspension_fr,body", *sets)
    with open(tmp_path / "frf" / "frf.csv") as f:
        rows = list(csv.DictReader(f))
    assert [float(r["f_hz"]) for r in rows] == FREQS

    lti = signal.StateSpace(a, b, c, d)
    w = 2 * np.pi * np.array(FREQS)
    tau = sys_doc["rear_delay_s"]

    def h(wk):
        """All outputs over all inputs at wk (rad/s)."""
        return lti.C @ np.linalg.solve(1j * wk * np.eye(len(states)) - lti.A, lti.B) + lti.D

    for wheel in ["fr", "fl", "rr", "rl"]:
        j = inputs.index(f"road.z_{wheel}")
        for r, wk in zip(rows, w):
            hk = h(wk)[seat, j]
            want = 10 ** (float(r[f"disp_db_{wheel}"]) / 20)
            assert abs(abs(hk) / want - 1) < 1e-6, (wheel, r["f_hz"], abs(hk), want)
            assert abs(np.angle(hk, deg=True) - float(r[f"disp_phase_deg_{wheel}"])) < 1e-3
    # Both tracks: fronts now, rears tau later.
    for r, wk in zip(rows, w):
        g = h(wk)[seat]
        u = np.array([1, 1, np.exp(-1j * wk * tau), np.exp(-1j * wk * tau)])
        want = 10 ** (float(r["disp_db_both_tracks"]) / 20)
        assert abs(abs(g @ u) / want - 1) < 1e-6, (r["f_hz"], abs(g @ u), want)
    # The other output rows: the front-right suspension deflection and body bounce, each wheel.
    with open(tmp_path / "frf" / "frf_channels.csv") as f:
        channels = list(csv.DictReader(f))
    for name, row in [("suspension_fr", "suspension_fr.deflection"), ("body", "body.z")]:
        k = outputs.index(row)
        for wheel in ["fr", "fl", "rr", "rl"]:
            j = inputs.index(f"road.z_{wheel}")
            for r, wk in zip(channels, w):
                want = 10 ** (float(r[f"{name}_db_{wheel}"]) / 20)
                assert abs(abs(h(wk)[k, j]) / want - 1) < 1e-6, (name, wheel, r["f_hz"])
    # The velocity rows (D != 0 for the wheels): jw times the displacement rows.
    for wk in w:
        hk = h(wk)
        for i, name in enumerate(outputs[:8]):
            v = outputs.index({"seat.z": "seat.v", "body.z": "body.v", "body.pitch": "body.pitch_rate",
                               "body.roll": "body.roll_rate"}.get(name, name.replace(".z", ".v_z")))
            assert np.allclose(hk[v], 1j * wk * hk[i], rtol=1e-9, atol=1e-12), name
