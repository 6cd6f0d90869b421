"""Writes the WITSML 2.1 files in witsml/ from the two real OSDC sources beside this script
(README: source, licence, what is derived). Run from the repository root:
.venv/bin/python tests/data/derive_witsml.py"""

import json
import pathlib

HERE = pathlib.Path(__file__).resolve().parent
OUT = HERE / "witsml"
FT = 0.3048
HEAD = (
    '<?xml version="1.0" encoding="UTF-8"?>\n'
    '<{kind} xmlns="http://www.energistics.org/energyml/data/witsmlv2" '
    'xmlns:eml="http://www.energistics.org/energyml/data/commonv2" '
    'schemaVersion="2.1" uuid="{uuid}">\n'
    "  <eml:Citation><eml:Title>{title}</eml:Title><eml:Originator>drillstring tests/data"
    "</eml:Originator><eml:Creation>2026-01-01T00:00:00Z</eml:Creation>"
    "<eml:Format>derive_witsml.py</eml:Format><eml:Description>{about}</eml:Description>"
    "</eml:Citation>\n"
)


def trajectory(path, length_uom, scale):
    rows = [line.split() for line in (HERE / "ullrigg_u3_survey.txt").read_text().splitlines()]
    out = [
        HEAD.format(
            kind="Trajectory",
            uuid="9ac48b0f-61bd-46de-a6ae-3ba26ff8f8d8",
            title="Ullrigg U3 survey",
            about=f"OSDC Trajectory repo Wellbores/U3-Calc.txt, MD in {length_uom}",
        )
    ]
    for i, r in enumerate(rows):
        md = float(r[0]) / scale
        out.append(
            f'  <TrajectoryStation uid="stn-{i}">\n'
            f'    <eml:Md><eml:MeasuredDepth uom="{length_uom}">{md:.4f}</eml:MeasuredDepth>'
            f"<eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid>"
            f"<eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType>"
            f"<eml:Title>RTE</eml:Title></eml:Datum></eml:Md>\n"
            f"    <TypeTrajStation>{'tie in point' if i == 0 else 'magnetic MWD'}</TypeTrajStation>\n"
            f'    <Incl uom="dega">{r[1]}</Incl>\n'
            f'    <Azi uom="dega">{r[2]}</Azi>\n'
            f"  </TrajectoryStation>\n"
        )
    out.append("</Trajectory>\n")
    (OUT / path).write_text("".join(out))


def md_interval(top, bottom, uom="m"):
    return (
        f"<eml:MdInterval><eml:MdMin>{top:.4f}</eml:MdMin><eml:MdMax>{bottom:.4f}"
        f"</eml:MdMax><eml:Uom>{uom}</eml:Uom><eml:Datum><eml:Uuid>"
        "00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>"
        "eml23.WellboreDatum</eml:QualifiedType></eml:Datum></eml:MdInterval>"
    )


def wellbore_geometry():
    """The innermost bore of U3 in MD below the rig floor (RTE): the OSDC depths are to WGS84,
    RTE at -99.22 m, so MD = depth + 99.22."""
    a = json.loads((HERE / "osdc_u3_architecture.json").read_text())
    rte = -99.22
    riser = a["SurfaceSections"][0]
    sections = [
        (
            "riser",
            "riser",
            0.0,
            riser["SectionLength"]["GaussianValue"]["Mean"],
            riser["BodyID"]["GaussianValue"]["Mean"],
            riser["BodyOD"]["GaussianValue"]["Mean"],
        )
    ]
    inner = a["CasingSections"][-1]
    md = inner["TopDepth"]["GaussianValue"]["Mean"] - rte
    for j, el in enumerate(inner["CasingSectionElements"]):
        length = el["SectionLength"]["GaussianValue"]["Mean"]
        sections.append(
            (
                f"casing-{j}",
                "casing",
                md,
                md + length,
                el["BodyID"]["GaussianValue"]["Mean"],
                el["BodyOD"]["GaussianValue"]["Mean"],
            )
        )
        md += length
    for j, hs in enumerate(a["OpenHoleSection"]["HoleSizes"]):
        length = hs["Length"]["GaussianValue"]["Mean"]
        sections.append(
            (
                f"open-hole-{j}",
                "open hole",
                md,
                md + length,
                hs["HoleSize"]["GaussianValue"]["Mean"],
                None,
            )
        )
        md += length
    out = [
        HEAD.format(
            kind="WellboreGeometry",
            uuid="0b9e132c-ea0c-4b67-bacb-9dc6f025e243",
            title="Ullrigg U3 wellbore geometry",
            about="OSDC Trajectory repo ModelTest/TestData/Ullrigg/"
            "Interpolation-U3-Architecture.json, innermost string, MD below RTE",
        )
    ]
    for uid, kind, top, bottom, d, od in sections:
        out.append(
            f'  <WellboreGeometrySection uid="{uid}">\n    {md_interval(top, bottom)}\n'
            f"    <TypeHoleCasing>{kind}</TypeHoleCasing>\n"
            f'    <IdSection uom="m">{d}</IdSection>\n'
            + (f'    <OdSection uom="m">{od}</OdSection>\n' if od else "")
            + "  </WellboreGeometrySection>\n"
        )
    out.append("</WellboreGeometry>\n")
    (OUT / "u3_wellbore_geometry.xml").write_text("".join(out))


# A drilling string for U3's 8 1/2 in open hole, from API nominal sizes (API RP 7G / Spec 7-1
# tables): 5 in 19.5 lb/ft drill pipe, 5 in 49.3 lb/ft HWDP, 6 1/2 in x 2 13/16 in drill
# collars, a stabilizer, a jar and an 8 1/2 in PDC bit; in inches, feet and lbm/ft.
TUBULAR = [  # uid, type, od in, id in, length ft, lbm/ft, blade od in
    ("dp", "drill pipe", 5.0, 4.276, 2953.0, 22.6, None),
    ("hwdp", "heavy weight drill pipe", 5.0, 3.0, 279.0, 49.3, None),
    ("jar", "jar", 6.5, 2.75, 32.0, 91.0, None),
    ("dc", "drill collar", 6.5, 2.8125, 270.0, 91.0, None),
    ("stab", "stabilizer", 6.5, 2.8125, 6.0, 91.0, 8.375),
    ("dc2", "drill collar", 6.5, 2.8125, 30.0, 91.0, None),
    ("bit", "bit PDC fixed cutter", 8.5, None, 1.0, None, None),
]
# The same hole drilled with a 6 3/4 in positive displacement motor (a BhaRun's string): the
# collars shortened by the motor's 26 ft and a near-bit stabilizer on the motor.
MOTOR_TUBULAR = TUBULAR[:3] + [
    ("dc", "drill collar", 6.5, 2.8125, 244.0, 91.0, None),
    ("stab", "stabilizer", 6.5, 2.8125, 6.0, 91.0, 8.375),
    ("dc2", "drill collar", 6.5, 2.8125, 30.0, 91.0, None),
    ("pdm", "motor", 6.75, 3.5, 26.0, 100.0, None),
    TUBULAR[-1],
]
TUBULAR_UUID = "0b9e132c-ea0c-4b67-bacb-9dc6f025e244"
MOTOR_UUID = "0b9e132c-ea0c-4b67-bacb-9dc6f025e245"


def tubular(path, uuid, title, rows):
    out = [
        HEAD.format(
            kind="Tubular",
            uuid=uuid,
            title=title,
            about="constructed from API nominal sizes, not a real well's string",
        )
    ]
    out.append("  <TypeTubularAssy>drilling</TypeTubularAssy>\n")
    for k, (uid, kind, od, d, length, w, blade) in enumerate(rows):
        out.append(
            f'  <TubularComponent uid="{uid}">\n'
            f"    <TypeTubularComponent>{kind}</TypeTubularComponent>\n"
            f"    <Sequence>{k + 1}</Sequence>\n"
            + (f'    <Id uom="in">{d}</Id>\n' if d is not None else "")
            + f'    <Od uom="in">{od}</Od>\n    <Len uom="ft">{length}</Len>\n'
            + (f'    <WtPerLen uom="lbm/ft">{w}</WtPerLen>\n' if w else "")
            + (
                f'    <Stabilizer><OdBladeMx uom="in">{blade}</OdBladeMx></Stabilizer>\n'
                if blade
                else ""
            )
            + "  </TubularComponent>\n"
        )
    out.append("</Tubular>\n")
    (OUT / path).write_text("".join(out))


def reference(element, uuid, kind, title):
    return (
        f"  <{element}><eml:Uuid>{uuid}</eml:Uuid><eml:QualifiedType>witsml21.{kind}"
        f"</eml:QualifiedType><eml:Title>{title}</eml:Title></{element}>\n"
    )


def bharun():
    """A BhaRun of U3 (a run with the motor string) referring to its Tubular by uuid."""
    out = [
        HEAD.format(
            kind="BhaRun",
            uuid="5d1f0a3e-2c47-4b8e-9f61-3a7c0e9b2d14",
            title="U3 run 1: 8 1/2 in motor BHA",
            about="constructed: a run of the motor string in tubular_motor_8in5.xml",
        ),
        "  <NumStringRun>1</NumStringRun>\n",
        reference("Wellbore", "00000000-0000-0000-0000-000000000002", "Wellbore", "U3"),
        reference("Tubular", MOTOR_UUID, "Tubular", "8 1/2 in motor drilling string"),
        "</BhaRun>\n",
    ]
    (OUT / "bharun_motor.xml").write_text("".join(out))


if __name__ == "__main__":
    OUT.mkdir(exist_ok=True)
    trajectory("u3_trajectory.xml", "m", 1.0)
    trajectory("u3_trajectory_ft.xml", "ft", FT)
    wellbore_geometry()
    tubular(
        "tubular_8in5.xml",
        TUBULAR_UUID,
        "8 1/2 in rotary drilling string (API nominal sizes)",
        TUBULAR,
    )
    tubular("tubular_motor_8in5.xml", MOTOR_UUID, "8 1/2 in motor drilling string", MOTOR_TUBULAR)
    bharun()
