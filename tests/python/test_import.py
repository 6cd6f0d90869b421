"""`drillstring import` (issue 24): real wells (tests/data/README) into a scenario the FMU
accepts; the survey's TVD, the string's length and weight and the steady hook load checked
against values computed here from the source files, independently of the importer; each bad
input one line, exit 2, nothing written."""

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
NS = {"w": "http://www.energistics.org/energyml/data/witsmlv2",
      "eml": "http://www.energistics.org/energyml/data/commonv2"}  # fmt: skip
FT, IN, LBM = 0.3048, 0.0254, 0.45359237


def run(*args):
    return subprocess.run(
        [str(COMMAND), "import", *map(str, args), "--fmu", str(FMU)],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip


@pytest.fixture(scope="module")
def imported(tmp_path_factory, fmu_path):
    """The U3 well in feet and degrees, its hole from the OSDC JSON."""
    out = tmp_path_factory.mktemp("import") / "u3.json"
    p = run(TRAJ_FT, TUBULAR, ARCH, "--out", out)
    assert p.returncode == 0, p.stderr
    return out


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


def test_the_imported_well_runs_and_hangs_its_soft_string_weight(imported, md, unzipped):
    """2 s of steady drilling in the imported well: finite outputs; the hook load plus the WOB
    is the string's buoyed weight along the path, the soft string rotating (no axial friction),
    each section's ρA set to its imported mass per length."""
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
        ('{"Name": "a well"}', "not an OSDC WellBoreArchitecture"),
    ],
)  # fmt: skip
def test_a_file_of_another_kind_is_refused(content, reason, tmp_path):
    other = tmp_path / "other.xml"
    other.write_text(content)
    p = run(TRAJ, TUBULAR, other, "--out", tmp_path / "out.json")
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert "other.xml" in p.stderr and reason in p.stderr, p.stderr
    assert not (tmp_path / "out.json").exists()
