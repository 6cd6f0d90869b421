"""`drillstring import` (issue 24): real wells (tests/data/README) into a scenario the FMU
accepts, from WITSML 2.1 (a Trajectory, a Tubular or a BhaRun and its Tubular, a
WellboreGeometry) and from OSDC JSON (Trajectory, DrillString, WellBoreArchitecture); the
survey's TVD, the string's length and weight and the steady hook load checked against values
computed here from the source files, independently of the importer; each bad input one line,
exit 2, nothing written."""

import json
import math
import pathlib
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from conftest import COMMAND, FMU, Slave
from drillstring.cycle import GRAVITY, soft_string, soft_string_torque

DATA = pathlib.Path(__file__).resolve().parents[1] / "data"
W = DATA / "witsml"
TRAJ, TRAJ_FT = W / "u3_trajectory.xml", W / "u3_trajectory_ft.xml"
TUBULAR, GEOMETRY = W / "tubular_8in5.xml", W / "u3_wellbore_geometry.xml"
ARCH = DATA / "osdc_u3_architecture.json"
OSDC_TRAJ, OSDC_STRING = (
    DATA / "osdc" / "u3_trajectory.json",
    DATA / "osdc" / "drillstring_motor.json",
)
BHARUN, MOTOR_TUBULAR = W / "bharun_motor.xml", W / "tubular_motor_8in5.xml"
PUBLIC_WITSML = W / "geosiris_trajectory_sample_0.xml"
NS = {"w": "http://www.energistics.org/energyml/data/witsmlv2",
      "eml": "http://www.energistics.org/energyml/data/commonv2"}  # fmt: skip
FT, IN, LBM = 0.3048, 0.0254, 0.45359237


def run(*args):
    return subprocess.run(
        [str(COMMAND), "import", *map(str, args), "--fmu", str(FMU)],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip


def imports(tmp_path_factory, name, *files):
    out = tmp_path_factory.mktemp("import") / name
    p = run(*files, "--out", out)
    assert p.returncode == 0, p.stderr
    return out


@pytest.fixture(scope="module")
def imported(tmp_path_factory, fmu_path):
    """The U3 well in feet and degrees, its hole from the OSDC JSON."""
    return imports(tmp_path_factory, "u3.json", TRAJ_FT, TUBULAR, ARCH)


@pytest.fixture(scope="module")
def osdc_imported(tmp_path_factory, fmu_path):
    """The U3 well from OSDC JSON alone: survey, motor string, architecture."""
    return imports(tmp_path_factory, "u3_osdc.json", OSDC_TRAJ, OSDC_STRING, ARCH)


@pytest.fixture(scope="module")
def bharun_imported(tmp_path_factory, fmu_path):
    """The U3 well from WITSML: a BhaRun and its (motor) Tubular, survey, geometry."""
    return imports(tmp_path_factory, "u3_run.json", BHARUN, TRAJ, MOTOR_TUBULAR, GEOMETRY)


def stations(path):
    """(md m, inc rad, azi rad) read from the file with ElementTree, units by hand."""
    rows = []
    for st in ET.parse(path).getroot().findall("w:TrajectoryStation", NS):
        md = st.find("eml:Md/eml:MeasuredDepth", NS)
        scale = {"m": 1.0, "ft": FT}[md.get("uom")]
        assert st.find("w:Incl", NS).get("uom") == "dega"
        rows.append((float(md.text) * scale, math.radians(float(st.find("w:Incl", NS).text)),
                     math.radians(float(st.find("w:Azi", NS).text))))  # fmt: skip
    return rows


def min_curvature_tvd(rows):
    tvd = 0.0
    for (m1, i1, a1), (m2, i2, a2) in zip(rows, rows[1:]):
        cos_dl = math.cos(i2 - i1) - math.sin(i1) * math.sin(i2) * (1 - math.cos(a2 - a1))
        dl = math.acos(max(-1.0, min(1.0, cos_dl)))
        rf = 1.0 if dl < 1e-9 else 2.0 / dl * math.tan(dl / 2.0)
        tvd += (m2 - m1) / 2.0 * (math.cos(i1) + math.cos(i2)) * rf
    return tvd


def test_the_survey_length_and_weight_are_the_source_files(imported):
    sc = json.loads(imported.read_text())
    # The last station's TVD by minimum curvature from the source's own values; and the TVD
    # the source (OSDC's U3-Calc.txt, column 4) publishes for MD 1082 m.
    want = min_curvature_tvd(stations(TRAJ_FT))
    got = min_curvature_tvd([(s["md"], math.radians(s["inc_deg"]), math.radians(s["azi_deg"]))
                             for s in sc["survey"]])  # fmt: skip
    print(
        f"last station TVD: imported {got:.3f} m, source values {want:.3f} m, published 1033.65 m"
    )
    assert got == pytest.approx(want, abs=1e-3)
    assert want == pytest.approx(1033.65, abs=0.05)
    # Length and weight in air by hand from tubular_8in5.xml: 3571 ft; 22.6 lbm/ft x 2953 ft +
    # 49.3 x 279 + 91 x (32 + 270 + 6 + 30), the bit (8.5 in, 1 ft, no weight given) solid steel.
    length = sum(s["length"] for s in sc["string"])
    mass = sum(s.get("mass_per_length", 7850.0 * math.pi / 4 * (s["od"] ** 2 - s["id"] ** 2))
               * s["length"] for s in sc["string"])  # fmt: skip
    hand_mass = (22.6 * 2953 + 49.3 * 279 + 91.0 * 338) * LBM + 7850.0 * math.pi / 4 * (
        8.5 * IN
    ) ** 2 * FT
    print(
        f"string: {length:.4f} m (3571 ft = {3571 * FT:.4f} m), {mass:.1f} kg (hand {hand_mass:.1f})"
    )
    assert length == pytest.approx(3571 * FT, abs=1e-6)
    assert mass == pytest.approx(hand_mass, rel=1e-9)
    # The metric file and the WITSML geometry give the same well.
    out = imported.with_name("metric.json")
    p = run(TRAJ, TUBULAR, GEOMETRY, "--out", out)
    assert p.returncode == 0, p.stderr
    metric = json.loads(out.read_text())
    assert [s["md"] for s in metric["survey"]] == pytest.approx([s["md"] for s in sc["survey"]])

    def flat(sc):
        return [h[k] for h in sc["hole"] for k in ("top", "bottom", "diameter")]

    assert flat(metric) == pytest.approx(flat(sc))
    report = imported.with_suffix(".report.md").read_text()
    for line in ("ft -> m", "lbm/ft -> kg/m", "bit_depth 1088.44 m", "blade OD 212.7 mm"):
        assert line in report


@pytest.mark.parametrize("well", ["imported", "osdc_imported", "bharun_imported"])
def test_the_imported_well_runs_and_hangs_its_soft_string_weight(well, request, md, unzipped):
    """2 s of steady drilling in the imported well: finite outputs; the hook load plus the WOB
    is the string's buoyed weight along the path, the soft string rotating (no axial friction),
    each section's ρA set to its imported mass per length."""
    imported = request.getfixturevalue(well)
    sc = json.loads(imported.read_text())
    mud = float(next(v.start for v in md.modelVariables if v.name == "mud_density"))
    names = ["hook_load", "weight_on_bit", "surface_torque", "bit_depth", "torque_on_bit"]
    inst = Slave(md, unzipped, name="imported")
    try:
        inst.start(imported)
        rec = inst.record(names, 2.0, 0.01)
    finally:
        inst.close()
    for n in names:
        assert np.all(np.isfinite(rec[n])), n
    hook = float(np.mean(rec["hook_load"][-50:]))
    wob = float(np.mean(rec["weight_on_bit"][-50:]))
    rho = 7850.0
    est = {**sc, "mud": {"density": mud}, "string": [
        {**s, "id": math.sqrt(max(s["od"] ** 2 - 4 * s["mass_per_length"] / (rho * math.pi), 0))
         if "mass_per_length" in s else s["id"]} for s in sc["string"]]}  # fmt: skip
    soft = soft_string(est, 0.0, 0.0)
    print(f"hook load {hook / 1e3:.1f} kN + WOB {wob / 1e3:.1f} kN = {(hook + wob) / 1e3:.1f} kN; "
          f"soft string {soft / 1e3:.1f} kN; surface torque {rec['surface_torque'][-1]:.0f} N·m")  # fmt: skip
    assert hook + wob == pytest.approx(soft, rel=0.03)
    assert soft < sum(s.get("mass_per_length", 0) * s["length"] for s in sc["string"]) * GRAVITY
    # The wall's torque, the surface torque less the bit's, against the soft string's at the
    # FMU's friction coefficient. The soft string lays all of the string on the wall; the FMU's
    # stiff string touches where it bends onto it: 20 % less here, 30 % allowed.
    mu = float(next(v.start for v in md.modelVariables if v.name == "friction_coefficient"))
    wall = float(np.mean(rec["surface_torque"][-50:] - rec["torque_on_bit"][-50:]))
    soft_torque = soft_string_torque(est, mu)
    print(f"wall torque {wall:.0f} N·m; soft string {soft_torque:.0f} N·m")
    assert wall == pytest.approx(soft_torque, rel=0.3)


def edited(tmp_path, source, old, new, count=1):
    text = source.read_text()
    assert old in text, old
    path = tmp_path / source.name
    path.write_text(text.replace(old, new, count))
    return path


BAD = {
    "non-monotonic MD": (TRAJ, '>150.0000<', '>40.0000<', "TrajectoryStation stn-3", "not beyond"),
    "inclination outside 0-180": (TRAJ, '<Incl uom="dega">8.350<', '<Incl uom="dega">190<',
                                  "TrajectoryStation stn-4", "outside 0-180"),
    "unknown unit": (TUBULAR, '<Len uom="ft">279.0<', '<Len uom="furlong">279.0<',
                     "TubularComponent hwdp", "unknown unit 'furlong'"),
    "a component without OD": (TUBULAR, '<Od uom="in">6.5</Od>\n    <Len uom="ft">32.0',
                               '<Len uom="ft">32.0', "TubularComponent jar", "no Od"),
    "overlapping hole sections": (GEOMETRY, "<eml:MdMin>596.0000<", "<eml:MdMin>500.0000<",
                                  "casing (casing-3)", "overlaps"),
}  # fmt: skip


@pytest.mark.parametrize("case", list(BAD))
def test_bad_input_is_one_line_naming_the_element(case, tmp_path):
    source, old, new, element, reason = BAD[case]
    bad = edited(tmp_path, source, old, new)
    files = [bad if f == source else f for f in (TRAJ, TUBULAR, GEOMETRY)]
    out = tmp_path / "out.json"
    p = run(*files, "--out", out)
    lines = p.stderr.strip().splitlines()
    assert p.returncode == 2 and len(lines) == 1, (p.returncode, p.stderr)
    assert element in lines[0] and reason in lines[0], lines[0]
    assert "Traceback" not in p.stderr
    assert list(tmp_path.iterdir()) == [bad], "nothing written"


@pytest.mark.parametrize(
    "content, reason",
    [
        ('<Log xmlns="http://www.energistics.org/energyml/data/witsmlv2" schemaVersion="2.1" '
         'uuid="x"/>', "a WITSML Log, not one of"),
        ('<trajectorys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1"/>',
         "WITSML 1.x is not a WITSML 2.0/2.1 object"),
        ('{"Name": "a well"}', "not an OSDC WellBoreArchitecture, Trajectory or DrillString"),
    ],
)  # fmt: skip
def test_a_file_of_another_kind_is_refused(content, reason, tmp_path):
    other = tmp_path / "other.xml"
    other.write_text(content)
    p = run(TRAJ, TUBULAR, other, "--out", tmp_path / "out.json")
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert "other.xml" in p.stderr and reason in p.stderr, p.stderr
    assert not (tmp_path / "out.json").exists()


def test_the_osdc_well_is_its_source_files(osdc_imported):
    """OSDC JSON (SI, angles in rad): the last station's TVD by minimum curvature from the
    file's own MD, Inclination and Azimuth, and the TVD it carries (U3-Calc.txt's); the string's
    length and mass from its sections' Count and parts, by hand; its order top to bit."""
    sc = json.loads(osdc_imported.read_text())
    src = json.loads(OSDC_TRAJ.read_text())["SurveyStationList"]
    want = min_curvature_tvd([(s["MD"], s["Inclination"], s["Azimuth"]) for s in src])
    got = min_curvature_tvd([(s["md"], math.radians(s["inc_deg"]), math.radians(s["azi_deg"]))
                             for s in sc["survey"]])  # fmt: skip
    print(f"last station TVD: imported {got:.3f} m, source {want:.3f} m, file {src[-1]['TVD']} m")
    assert got == pytest.approx(want, abs=1e-3)
    assert want == pytest.approx(src[-1]["TVD"], abs=0.05)
    # By hand from drillstring_motor.json: bit 0.3 + motor 7.9 + stabilizer 0.6 + 0.5 + 0.6 +
    # MWD 8.5 + 3 collars x 9.3 + jar 9.75 + 9 HWDP x (0.6 + 8.25 + 0.6) + 100 DP x (0.4 +
    # 8.75 + 0.3) = 1086.10 m. Mass: the motor 1150 kg and the MWD 1050 kg as given, every other
    # part steel (7800 kg/m³, the file's density) of its OD and ID.
    length = sum(s["length"] for s in sc["string"])
    mass = sum(s["mass_per_length"] * s["length"] for s in sc["string"])

    def steel(length, od_in, id_in):
        return 7800.0 * math.pi / 4 * ((od_in * IN) ** 2 - (id_in * IN) ** 2) * length

    hand = (steel(0.3, 8.5, 0) + 1150 + steel(1.2, 6.75, 2.8125) + steel(0.5, 8.375, 2.8125)
            + 1050 + steel(3 * 9.3, 6.5, 2.8125) + steel(9.75, 6.5, 2.75)
            + 9 * (steel(1.2, 6.5, 3.0) + steel(8.25, 5.0, 3.0))
            + 100 * (steel(0.7, 6.625, 3.25) + steel(8.75, 5.0, 4.276)))  # fmt: skip
    print(f"string: {length:.4f} m (hand 1086.10 m), {mass:.1f} kg (hand {hand:.1f} kg)")
    assert length == pytest.approx(1086.10, abs=1e-9)
    assert mass == pytest.approx(hand, rel=1e-6)  # the file's masses are rounded to 1 g
    names = [s["name"] for s in sc["string"]]
    assert (names[0], names[-1]) == ("5 in 19.5 lb/ft DP", "8 1/2 in PDC bit")
    assert sc["string"][0]["od"] == 5.0 * IN and sc["string"][0]["id"] == 4.276 * IN
    report = osdc_imported.with_suffix(".report.md").read_text()
    for line in ("listed bit first", "a mud motor: its motor data", "stab blades OD 212.7 mm",
                 "angles rad -> degree"):  # fmt: skip
        assert line in report, line


def test_a_bharun_is_read_with_its_tubular(bharun_imported, tmp_path):
    """The BhaRun's Tubular, found by the uuid it refers to: 3571 ft, the motor a BHA section;
    the mass by hand, lbm/ft x ft: 22.6 x 2953 + 49.3 x 279 + 91 x (32 + 244 + 6 + 30) + 100 x
    26, and the 8 1/2 in x 1 ft bit solid steel. Without its Tubular: one line naming the
    reference, nothing written."""
    sc = json.loads(bharun_imported.read_text())
    length = sum(s["length"] for s in sc["string"])
    mass = sum(s.get("mass_per_length", 7850.0 * math.pi / 4 * s["od"] ** 2) * s["length"]
               for s in sc["string"])  # fmt: skip
    hand = (22.6 * 2953 + 49.3 * 279 + 91.0 * 312 + 100.0 * 26) * LBM + 7850.0 * math.pi / 4 * (
        8.5 * IN
    ) ** 2 * FT
    print(f"BhaRun string: {length:.4f} m (3571 ft), {mass:.1f} kg (hand {hand:.1f} kg)")
    assert length == pytest.approx(3571 * FT, abs=1e-6)
    assert mass == pytest.approx(hand, rel=1e-9)
    report = bharun_imported.with_suffix(".report.md").read_text()
    assert "Tubular of BhaRun 5d1f0a3e-2c47-4b8e-9f61-3a7c0e9b2d14" in report
    assert "pdm `motor` -> BHA section; a mud motor" in report
    out = tmp_path / "out.json"
    p = run(BHARUN, TRAJ, TUBULAR, GEOMETRY, "--out", out)
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert "BhaRun 5d1f0a3e-2c47-4b8e-9f61-3a7c0e9b2d14: its Tubular " in p.stderr
    assert (
        "0b9e132c-ea0c-4b67-bacb-9dc6f025e245 (8 1/2 in motor drilling string) is not among"
        in p.stderr
    )
    assert list(tmp_path.iterdir()) == []


def test_the_public_witsml_trajectory_is_read_and_refused_for_its_missing_angles(tmp_path):
    """Geosiris' public WITSML 2.1 Trajectory (tests/data/README) parses with Energistics'
    bindings; its stations carry MD, TVD and displacements but no inclination or azimuth, so the
    import stops at its first station, naming it."""
    p = run(PUBLIC_WITSML, TUBULAR, GEOMETRY, "--out", tmp_path / "out.json")
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert (
        "TrajectoryStation d3ac5401-d3e7-4474-b846-070673b210ae: needs Md, Incl and Azi" in p.stderr
    )
    assert list(tmp_path.iterdir()) == []


def osdc_station(i, key, value):
    return lambda d: d["SurveyStationList"][i].update({key: value})


def osdc_part(i, j, k, key, value):
    return lambda d: d["DrillStringSectionList"][i]["SectionComponentList"][j]["PartList"][
        k
    ].update({key: value})


OSDC_BAD = {
    "non-monotonic MD": (OSDC_TRAJ, osdc_station(3, "MD", 40.0), "SurveyStationList[3]",
                         "not beyond"),
    "inclination outside 0-180": (OSDC_TRAJ, osdc_station(4, "Inclination", 3.5),
                                  "SurveyStationList[4]", "outside 0-180"),
    "azimuth in degrees": (OSDC_TRAJ, osdc_station(5, "Azimuth", 169.4), "SurveyStationList[5]",
                           "outside 0-2π (OSDC angles are rad)"),
    "a station without MD": (OSDC_TRAJ, osdc_station(2, "MD", None), "SurveyStationList[2]",
                             "no MD"),
    "a part without OD": (OSDC_STRING, osdc_part(0, 2, 1, "OuterDiameter", None),
                          "DrillStringSectionList[0].SectionComponentList[2].PartList[1]",
                          "no OuterDiameter"),
    "a section counted 0": (OSDC_STRING, lambda d: d["DrillStringSectionList"][1].update(Count=0),
                            "DrillStringSectionList[1]", "Count 0 is not a whole number"),
    "an unknown type": (OSDC_STRING, lambda d: d["DrillStringSectionList"][0][
        "SectionComponentList"][1].update(Type="Motor"),
        "DrillStringSectionList[0].SectionComponentList[1]", "Type 'Motor' is not one of"),
}  # fmt: skip


@pytest.mark.parametrize("case", list(OSDC_BAD))
def test_bad_osdc_input_is_one_line_naming_the_element(case, tmp_path):
    source, edit, element, reason = OSDC_BAD[case]
    data = json.loads(source.read_text())
    edit(data)
    bad = tmp_path / source.name
    bad.write_text(json.dumps(data))
    files = [bad if f == source else f for f in (OSDC_TRAJ, OSDC_STRING, ARCH)]
    p = run(*files, "--out", tmp_path / "out.json")
    lines = p.stderr.strip().splitlines()
    assert p.returncode == 2 and len(lines) == 1, (p.returncode, p.stderr)
    assert element in lines[0] and reason in lines[0], lines[0]
    assert "Traceback" not in p.stderr
    assert list(tmp_path.iterdir()) == [bad], "nothing written"
