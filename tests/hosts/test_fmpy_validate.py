"""The archive and its model description: fmpy finds no problem, the XML is
valid against the FMI 2.0 XSD that fmpy ships, and the archive holds what a host needs."""

import pathlib
import zipfile

import fmpy
from fmpy.validation import validate_fmu
from lxml import etree

from conftest import ROOT


def test_fmpy_validation_reports_no_problem(fmu_path):
    problems = validate_fmu(fmu_path)
    print("fmpy validate_fmu:", problems)
    assert problems == []


def test_model_description_is_valid_against_the_fmi2_xsd(fmu_path):
    xsd = pathlib.Path(fmpy.__file__).parent / "schema" / "fmi2" / "fmi2ModelDescription.xsd"
    schema = etree.XMLSchema(etree.parse(str(xsd)))
    with zipfile.ZipFile(fmu_path) as z:
        doc = etree.fromstring(z.read("modelDescription.xml"))
    assert schema.validate(doc), schema.error_log


def test_archive_contents_and_committed_copy(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
        xml = z.read("modelDescription.xml").decode()
        html = z.read("documentation/index.html").decode()
    for n in ["modelDescription.xml", "binaries/linux64/FullCar.so", "documentation/index.html", "resources/reference.csv"]:
        assert n in names
    assert xml == (ROOT / "modelDescription" / "FullCar" / "modelDescription.xml").read_text()
    assert "geometry.lf" in html and "comfort.aren" in html


def test_interface_matches_issue_5(md):
    names = {v.name: v for v in md.modelVariables}
    params = ["seat.m", "seat.k", "seat.c", "seat.x", "seat.y", "body.m", "body.I_pitch", "body.I_roll",
              "geometry.lf", "geometry.lr", "geometry.bl", "geometry.br", "wheel.m", "front.k_susp",
              "front.c_susp", "rear.k_susp", "rear.c_susp", "front.k_tire", "front.c_tire", "rear.k_tire",
              "rear.c_tire", "solver", "solver.step", "newmark.beta", "newmark.gamma", "road.source",
              "road.class", "road.Gd_n0", "road.seed", "road.coherence_cutoff", "road.n_min", "road.n_max",
              "exposure.duration"]
    for p in params:
        assert names[p].causality == "parameter" and names[p].start is not None, p
    for s in ["solver", "road.source", "road.class", "road.seed"]:
        assert names[s].type == "Integer", s
    assert names["solver.step"].start == "0.001" and names["road.class"].start == "5"
    assert names["road.source"].start == "1" and names["exposure.duration"].start == "14400"
    for i in ["speed", "road.z_fr", "road.z_fl", "road.z_rr", "road.z_rl"]:
        assert names[i].causality == "input", i
    for k in range(1, 9):
        v = names[f"modal.f{k}"]
        assert v.causality == "calculatedParameter" and v.start is None and v.unit == "Hz"
    assert names["solver.cfd_max_step"].causality == "calculatedParameter"
    outs = [v.name for v in md.modelVariables if v.causality == "output"]
    for w in ["fr", "fl", "rr", "rl"]:
        for n in [f"wheel_{w}.z", f"wheel_{w}.road_z", f"suspension_{w}.deflection", f"tire_{w}.force"]:
            assert n in outs, n
    for n in ["seat.z", "seat.v", "seat.a", "body.pitch_acc", "body.roll_acc", "comfort.a_w", "comfort.aw",
              "comfort.mtvv", "comfort.vdv", "comfort.crest_factor", "comfort.A8", "comfort.aren", "comfort.vdvr"]:
        assert n in outs, n
    cs = md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize and cs.canInterpolateInputs
    assert cs.maxOutputDerivativeOrder == 1 and cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert not cs.canBeInstantiatedOnlyOncePerProcess and not cs.needsExecutionTool
    assert cs.providesDirectionalDerivative  # the direct feedthrough at communication points
    cats = [c.name for c in md.logCategories]
    for c in ["logStatusError", "logStatusWarning", "logAll", "logSolver"]:
        assert c in cats
    units = {u.name for u in md.unitDefinitions}
    assert {v.unit for v in md.modelVariables if v.unit} <= units
    assert md.defaultExperiment.stopTime == "10"
