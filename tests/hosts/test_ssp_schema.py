"""Every .ssd `fullcar fmu` writes is valid SSP 1.0 (the schema fmpy ships, checked with lxml) and
carries what OMSimulator's importer needs: an explicit component type, its org.openmodelica system
annotation, and instance names that are no variable's first name segment."""

import pathlib
import zipfile

import fmpy
import pytest
from fmpy import read_model_description
from lxml import etree

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMUS = ROOT / "target" / "fmu"
SCHEMA = pathlib.Path(fmpy.__file__).parent / "ssp" / "schema" / "SystemStructureDescription.xsd"
SYSTEMS = ["FullCarSeat", "FullCarSeatComfort", "FullCarTires", "FullCarTiresLiftOff"]
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
}


@pytest.fixture(scope="module")
def schema():
    return etree.XMLSchema(etree.parse(str(SCHEMA)))


def ssd(name):
    path = FMUS / f"{name}.ssp"
    if not path.exists():
        pytest.fail(f"{path} missing: run `cargo build --release && cargo run --release -- fmu`")
    with zipfile.ZipFile(path) as z:
        return etree.fromstring(z.read("SystemStructure.ssd")), z


@pytest.mark.parametrize("name", SYSTEMS)
def test_ssd_is_valid_ssp_1_0_and_opens_in_omsimulator(schema, name, tmp_path):
    doc, _ = ssd(name)
    schema.assertValid(doc)
    system = doc.find("ssd:System", NS)
    comps = system.findall("ssd:Elements/ssd:Component", NS)
    assert comps
    for c in comps:
        assert c.get("type") == "application/x-fmu-sharedlibrary", c.get("name")
    master = system.find(
        "ssd:Annotations/ssc:Annotation[@type='org.openmodelica']/oms:Annotations/"
        "oms:SimulationInformation/oms:FixedStepMaster", NS)
    assert master is not None and float(master.get("stepSize")) > 0
    # No instance name (any case) is the first segment of a variable of any FMU in the system.
    with zipfile.ZipFile(FMUS / f"{name}.ssp") as z:
        names = set()
        for c in comps:
            fmu = tmp_path / pathlib.Path(c.get("source")).name
            fmu.write_bytes(z.read(c.get("source")))
            names |= {v.name.lower() for v in read_model_description(str(fmu)).modelVariables}
    for c in comps:
        prefix = c.get("name").lower() + "."
        assert not [n for n in names if n.startswith(prefix)], c.get("name")


def test_a_broken_ssd_fails_the_schema(schema):
    """The check can fail: an unknown connector kind is refused."""
    doc, _ = ssd("FullCarSeat")
    doc.find(".//ssd:Connector", NS).set("kind", "sideways")
    assert not schema.validate(doc)
