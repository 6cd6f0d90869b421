"""Writes the OSDC JSON files in osdc/ (README: source, licence, what is derived), following the
published OSDC schemas: Trajectory (github.com/Open-Source-Drilling-Community/Trajectory,
Service/wwwroot/json-schema/TrajectoryMergedModel.json) and DrillString (.../DrillString,
Service/wwwroot/json-schema/DrillStringMergedModel.json). OSDC stores SI without unit names:
lengths and diameters in m, angles in rad, masses in kg. Every property of the schema is written,
null where nullable and not known, as the OSDC services serialise them. Run from the repository
root: .venv/bin/python tests/data/derive_osdc.py"""

import json
import math
import pathlib
import uuid

HERE = pathlib.Path(__file__).resolve().parent
OUT = HERE / "osdc"
IN, FT = 0.0254, 0.3048
STEEL = 7800.0  # OSDC DrillStringComponentPart's default density (AveragePartDensity)
STATION = ["Z", "Abscissa", "Inclination", "Azimuth", "MD", "X", "Y", "TVD", "RiemannianNorth",
           "RiemannianEast", "Latitude", "Longitude", "Curvature", "Toolface", "BUR", "TUR",
           "VerticalSection", "Annotation", "Covariance", "EigenVectors", "EigenValues", "Bias",
           "SurveyTool", "BoreholeRadius"]  # fmt: skip
PART = ["ID", "Name", "TotalLength", "OuterDiameter", "InnerDiameter", "OuterDiameterState2",
        "OuterDiameterStateBoolean", "FrictionFactorRotation", "FrictionFactorAxialDisplacement",
        "PressureLossConstantLowFlowRate", "PressureLossConstantHighFlowRate",
        "EccentricityDistance", "EccentricityAngle", "TotalFlowAreaCondition1",
        "TotalFlowAreaCondition2", "TotalFlowAreaConditionBoolean", "FlowrateThresholdValue",
        "InnerCoatingThickness", "InnerCoatingDensity", "InnerCoatingThermalCondutivity",
        "InnerCoatingHeatCapacity", "OuterCoatingThickness", "OuterCoatingDensity",
        "OuterCoatingThermalCondutivity", "OuterCoatingHeatCapacity", "YieldStrength",
        "UltimateStrength", "SecondCrossSectionTorsionalInertia",
        "FirstCrossSectionTorsionalInertia", "CrossSectionArea", "YoungModulus", "PoissonRatio",
        "MaterialDensity", "AveragePartDensity", "Mass", "HeatCapacity", "ThermalCondutivity"]  # fmt: skip


def ident(name):
    return str(uuid.uuid5(uuid.NAMESPACE_URL, "drillstring/tests/data/osdc/" + name))


def head(kind, name, about):
    return {"MetaInfo": {"ID": ident(kind), "HttpHostName": None, "HttpHostBasePath": None,
                         "HttpEndPoint": None},
            "Name": name, "Description": about, "CreationDate": "2026-01-01T00:00:00+00:00",
            "LastModificationDate": "2026-01-01T00:00:00+00:00"}  # fmt: skip


def trajectory():
    """The U3 survey (Wellbores/U3-Calc.txt: MD m, inclination deg, azimuth deg, TVD m, N m,
    E m) as an OSDC Trajectory: MD, TVD, north and east unchanged, angles in rad."""
    stations = []
    for line in (HERE / "ullrigg_u3_survey.txt").read_text().splitlines():
        md, inc, azi, tvd, north, east = map(float, line.split()[:6])
        s = dict.fromkeys(STATION)
        s.update(MD=md, Inclination=math.radians(inc), Azimuth=math.radians(azi), TVD=tvd,
                 RiemannianNorth=north, RiemannianEast=east)  # fmt: skip
        stations.append(s)
    t = head("trajectory", "Ullrigg U3", "OSDC Trajectory repo Wellbores/U3-Calc.txt; MD from RTE")
    t.update(FieldID=None, ClusterID=None, WellID=None, WellBoreID=ident("wellbore"),
             TrajectoryType="Actual", IsDefinitive=True, CalculationState="Completed",
             CalculationProgress=1.0, CalculationMessage=None, SurveyRunSectionList=None,
             SurveyStationList=stations, TieInPoint=stations[0],
             CalculationType="MinimumCurvatureMethod", MDStep=0.0)  # fmt: skip
    return t


def part(name, length, od, d, mass=None):
    """A DrillStringComponentPart; Mass as the published getter gives it (steel 7800 kg/m³ of
    the part's cross-section) unless the part's own mass is given."""
    area = math.pi / 4 * (od**2 - d**2)
    p = dict.fromkeys(PART)
    p.update(ID=ident(name), Name=name, TotalLength=length, OuterDiameter=od, InnerDiameter=d,
             FirstCrossSectionTorsionalInertia=0.125 * (od**2 + d**2) * area,
             CrossSectionArea=area, YoungModulus=220e9, PoissonRatio=0.28,
             MaterialDensity=STEEL, AveragePartDensity=STEEL,
             Mass=round(STEEL * length * area, 3) if mass is None else mass,
             HeatCapacity=510.0, ThermalCondutivity=54.0)  # fmt: skip
    return p


def component(kind, name, parts):
    return {"MetaInfo": {"ID": ident(name), "HttpHostName": None, "HttpHostBasePath": None,
                         "HttpEndPoint": None},
            "Name": name, "CreationDate": None, "LastModificationDate": None, "Description": None,
            "FieldID": None, "Type": kind, "PartList": parts,
            "Length": sum(p["TotalLength"] for p in parts)}  # fmt: skip


def jointed(kind, name, joint_od, joint_id, box, pin, body_len, od, d):
    """A pipe joint: box tool joint, body, pin tool joint."""
    return component(kind, name, [part(name + " box", box, joint_od, joint_id),
                                  part(name + " body", body_len, od, d),
                                  part(name + " pin", pin, joint_od, joint_id)])  # fmt: skip


def drill_string():
    """An 8 1/2 in motor string for U3 in OSDC's order, bit first (NOT a real well's string; API
    nominal sizes): the bit, a 6 3/4 in mud motor (OSDC has no motor type: Other), a blade
    stabilizer, an MWD, three collars, a jar, nine HWDP joints and 100 drill-pipe joints."""
    bha = [
        component("Bit", "8 1/2 in PDC bit", [part("bit", 0.3, 8.5 * IN, 0.0)]),
        component("Other", "6 3/4 in positive displacement mud motor",
                  [part("motor", 7.9, 6.75 * IN, 3.5 * IN, mass=1150.0)]),
        component("Stabilizer", "8 3/8 in string stabilizer",
                  [part("stab lower body", 0.6, 6.75 * IN, 2.8125 * IN),
                   part("stab blades", 0.5, 8.375 * IN, 2.8125 * IN),
                   part("stab upper body", 0.6, 6.75 * IN, 2.8125 * IN)]),
        component("Mwd", "6 3/4 in MWD", [part("mwd", 8.5, 6.75 * IN, 3.25 * IN, mass=1050.0)]),
    ]  # fmt: skip
    sections = [
        ("BHA", 1, bha),
        ("Drill collars", 3, [component("DrillCollar", "6 1/2 in drill collar",
                                        [part("dc", 9.3, 6.5 * IN, 2.8125 * IN)])]),
        ("Jar", 1, [component("Jar", "6 1/2 in jar", [part("jar", 9.75, 6.5 * IN, 2.75 * IN)])]),
        ("HWDP", 9, [jointed("HeavyWeightDrillPipe", "5 in HWDP", 6.5 * IN, 3.0 * IN, 0.6, 0.6,
                             8.25, 5.0 * IN, 3.0 * IN)]),
        ("Drill pipe", 100, [jointed("DrillPipe", "5 in 19.5 lb/ft DP", 6.625 * IN, 3.25 * IN,
                                    0.4, 0.3, 8.75, 5.0 * IN, 4.276 * IN)]),
    ]  # fmt: skip
    ds = head(
        "drillstring",
        "U3 8 1/2 in motor string",
        "constructed from API nominal sizes, not a real well's string; bit first",
    )
    ds.update(WellBoreID=ident("wellbore"), SensorsList=None, DrillStringSectionList=[
        {"Name": n, "Count": c, "SectionComponentList": comps} for n, c, comps in sections])  # fmt: skip
    return ds


if __name__ == "__main__":
    OUT.mkdir(exist_ok=True)
    for name, data in (
        ("u3_trajectory.json", trajectory()),
        ("drillstring_motor.json", drill_string()),
    ):
        (OUT / name).write_text(json.dumps(data, indent=1) + "\n")
