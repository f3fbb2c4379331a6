"""Every FMU `fullcar fmu` writes (FullCar, Seat, Tire, Comfort) passes fmpy's validation and the
FMI 2.0 XSD, and ships the committed modelDescription.xml."""

import pathlib
import zipfile

import fmpy
import pytest
from fmpy.validation import validate_fmu
from lxml import etree

from conftest import ROOT

MODELS = ["FullCar", "Seat", "Tire", "Comfort"]
XSD = pathlib.Path(fmpy.__file__).parent / "schema" / "fmi2" / "fmi2ModelDescription.xsd"


def path(model):
    p = ROOT / "target" / "fmu" / f"{model}.fmu"
    if not p.exists():
        pytest.fail(f"{p} missing: run `cargo build --release && cargo run --release -- fmu`")
    return p


@pytest.mark.parametrize("model", MODELS)
def test_fmu_validates_and_matches_the_committed_description(model):
    assert validate_fmu(str(path(model))) == []
    schema = etree.XMLSchema(etree.parse(str(XSD)))
    with zipfile.ZipFile(path(model)) as z:
        xml = z.read("modelDescription.xml")
        assert f"binaries/linux64/{model}.so" in z.namelist()
    assert schema.validate(etree.fromstring(xml)), schema.error_log
    assert xml.decode() == (ROOT / "modelDescription" / model / "modelDescription.xml").read_text()
