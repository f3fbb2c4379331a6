"""`fullcar spectrum --json` read as a tool reads it: it validates against
docs/schema/spectrum.schema.json with and without the time run, follows the key rule of README
"Machine-readable output", and its bands (in squares) add up to the totals it reports."""

import json
import math

import pytest

from test_cli_outputs import check_key_rule, fullcar, validate


@pytest.mark.parametrize("args", [["--duration", "60"], ["--no-welch", "--fmin", "1", "--fmax", "10"]])
def test_spectrum_json_matches_its_schema_and_the_key_rule(args):
    doc = json.loads(fullcar("spectrum", "--json", *args))
    validate(doc, "spectrum")
    check_key_rule(doc)
    assert (doc["welch"] is None) == ("--no-welch" in args)
    for i, total in enumerate(doc["totals"]):
        ms = sum(b["axes"][i]["weighted_rms_spectral"] ** 2 for b in doc["bands"])
        assert math.isclose(math.sqrt(ms), total["weighted_rms_spectral"], rel_tol=1e-12)
