"""`drillstring import`: real wells into a scenario (docs/scenario.md, "Importing a well").

Each file's kind is read from its content: WITSML 2.0 or 2.1 Trajectory, Tubular, BhaRun (its
Tubular, given beside it, found by uuid) or WellboreGeometry, parsed with Energistics' bindings
(energyml-witsml2-0/2-1, xsdata dataclasses); or an OSDC WellBoreArchitecture, Trajectory or
DrillString JSON (OSDC's published schemas, SI without unit names). Every WITSML value is
converted to SI with the unit its element names; an unknown unit, a station out of order or out
of range, a component without OD, overlapping hole sections, a BhaRun without its Tubular or a
file of another kind is one line naming the element, and nothing is written. The scenario is then
checked by the FMU itself (config_file on an instance), and a report lists each value assumed
and each unit converted.
"""

import json
import math
import os
import pathlib
import tempfile
import warnings
import xml.etree.ElementTree as ET

from .errors import BadInput, Failed
from .units import UREG

WITSML_NS = "http://www.energistics.org/energyml/data/witsmlv2"
KINDS = ("Trajectory", "Tubular", "BhaRun", "WellboreGeometry")
# Energistics unit symbols (the uom attribute) -> pint, for the quantities read here.
UOMS = {
    "m": "m", "cm": "cm", "mm": "mm", "km": "km", "ft": "ft", "in": "in",
    "ft[US]": "survey_foot", "0.1 in": "0.1 * in", "0.1 ft": "0.1 * ft",
    "dega": "degree", "rad": "radian", "grad": "gradian", "0.001 seca": "0.001 * arcsecond",
    "kg/m": "kg/m", "lbm/ft": "lb/ft", "g/cm": "g/cm", "kg/ft": "kg/ft",
}  # fmt: skip
# WITSML TubularComponentType -> what the scenario makes of it.
PIPE, BHA, MOTOR, BIT = "pipe", "bha", "motor", "bit"
NOTES = {PIPE: "pipe section", BHA: "BHA section", BIT: "the bit (last entry)",
         MOTOR: "BHA section; a mud motor: its motor data (displacement, efficiencies, stall "
                "pressure) is not imported yet"}  # fmt: skip
TYPES = {
    "drill pipe": PIPE, "drill pipe compressive": PIPE, "drill pipe LH": PIPE,
    "heavy weight drill pipe": PIPE, "heavy weight drill pipe LH": PIPE,
    "drill collar": BHA, "drill collar short": BHA, "stabilizer": BHA, "jar": BHA,
    "accelerator": BHA, "logging while drilling tool": BHA, "MWD tool": BHA,
    "measurement while drilling tool": BHA, "shock sub": BHA, "crossover": BHA, "sub": BHA,
    "non-magnetic drill collar": BHA, "non-magnetic stabilizer": BHA, "non-magnetic collar": BHA,
    "stabilizer inline": BHA, "stabilizer near bit": BHA, "stabilizer string": BHA,
    "rotary steering tool": BHA, "motor": MOTOR, "motor instrumented": MOTOR,
    "motor steerable": MOTOR, "positive displacement motor": MOTOR, "turbine": MOTOR,
}  # fmt: skip
# OSDC DrillStringComponentTypes (serialised by name; by index without the string converter).
# OSDC has no motor type: an Other named a motor is taken as one.
OSDC_TYPES = {"DrillPipe": PIPE, "DrillCollar": BHA, "HeavyWeightDrillPipe": PIPE, "Jar": BHA,
              "Mwd": BHA, "Stabilizer": BHA, "SteerableRotaryTool": BHA, "Bit": BIT, "Other": BHA}  # fmt: skip
OSDC_KINDS = {"CasingSections": "WellBoreArchitecture", "OpenHoleSection": "WellBoreArchitecture",
              "SurveyStationList": "Trajectory", "DrillStringSectionList": "DrillString"}  # fmt: skip
OSDC_STEEL = 7800.0  # OSDC DrillStringComponentPart's default density
DENSITY = 7850.0  # the scenario's default steel density, for a component without a weight


class Import:
    """What the files gave: stations, string, hole; and the report's lines."""

    def __init__(self):
        self.survey = None
        self.string = None
        self.hole = None
        self.sources = []
        self.conversions = []
        self.assumed = []
        self.mapped = []

    def si(self, measure, unit, where):
        """A measure (value, uom) in `unit`; the conversion noted once per (uom, unit)."""
        value = float(measure.value)
        uom = getattr(measure.uom, "value", measure.uom)
        if uom not in UOMS:
            raise BadInput(f"{where}: unknown unit {uom!r}")
        if not math.isfinite(value):
            raise BadInput(f"{where}: {value} is not a number")
        out = UREG.Quantity(value, UOMS[uom]).to(unit).magnitude
        if uom != unit and not (uom == "dega" and unit == "degree"):
            factor = UREG.Quantity(1.0, UOMS[uom]).to(unit).magnitude
            self.convert(f"{uom} -> {unit} (x {factor:.10g})")
        return out

    def convert(self, line):
        if line not in self.conversions:
            self.conversions.append(line)


def kind_of(path):
    """('witsml', version, kind, root) or ('osdc', kind, data)."""
    try:
        text = path.read_bytes()
    except OSError as e:
        raise BadInput(f"{path}: {e.strerror}") from None
    if text.lstrip()[:1] in (b"{", b"["):
        try:
            data = json.loads(text)
        except ValueError as e:
            raise BadInput(f"{path}: not JSON: {e}") from None
        for key, kind in OSDC_KINDS.items():
            if isinstance(data, dict) and key in data:
                return "osdc", kind, data
        raise BadInput(
            f"{path}: a JSON file that is not an OSDC WellBoreArchitecture, Trajectory or "
            "DrillString"
        )
    try:
        root = ET.fromstring(text)
    except ET.ParseError as e:
        raise BadInput(f"{path}: neither JSON nor XML: {e}") from None
    ns, _, local = root.tag[1:].partition("}") if root.tag.startswith("{") else ("", "", root.tag)
    if ns != WITSML_NS:
        what = "WITSML 1.x" if "witsml.org" in ns else f"{local} ({ns or 'no namespace'})"
        raise BadInput(f"{path}: {what} is not a WITSML 2.0/2.1 object")
    if local not in KINDS:
        raise BadInput(f"{path}: a WITSML {local}, not one of {', '.join(KINDS)}")
    version = "2.0" if root.get("schemaVersion", "2.1").startswith("2.0") else "2.1"
    return "witsml", local, parse_witsml(path, version, local)


def parse_witsml(path, version, kind):
    from xsdata.exceptions import ParserError
    from xsdata.formats.dataclass.parsers import XmlParser
    from xsdata.formats.dataclass.parsers.config import ParserConfig

    if version == "2.0":
        from energyml.witsml.v2_0 import witsmlv2 as binding
    else:
        from energyml.witsml.v2_1 import witsmlv2 as binding
    parser = XmlParser(config=ParserConfig(fail_on_unknown_properties=False))
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # an unknown uom is kept as text and refused below
            return parser.from_path(path, getattr(binding, kind))
    except (ParserError, ValueError, TypeError) as e:
        raise BadInput(f"{path}: not a valid WITSML {version} {kind}: {e}") from None


def md_of(station):
    """A station's Md: 2.1 eml:MeasuredDepth (MeasuredDepth inside), 2.0 a measure."""
    md = station.md
    return getattr(md, "measured_depth", md)


def trajectory(imp, path, traj):
    rows = []
    for i, st in enumerate(traj.trajectory_station):
        where = f"{path.name}: TrajectoryStation {st.uid or i}"
        if st.md is None or st.incl is None or st.azi is None:
            raise BadInput(f"{where}: needs Md, Incl and Azi")
        rows.append((where, imp.si(md_of(st), "m", where + " Md"),
                     imp.si(st.incl, "degree", where + " Incl"),
                     imp.si(st.azi, "degree", where + " Azi")))  # fmt: skip
    set_survey(imp, path, rows, "Trajectory")


def osdc_trajectory(imp, path, data):
    """An OSDC Trajectory's SurveyStationList: MD in m, Inclination and Azimuth in rad (OSDC's
    SI; the file names no unit)."""
    rows = []
    for i, st in enumerate(data.get("SurveyStationList") or []):
        where = f"{path.name}: SurveyStationList[{i}]"
        md, inc, azi = (number(st, k, where) for k in ("MD", "Inclination", "Azimuth"))
        if not 0.0 <= azi <= 2.0 * math.pi + 1e-9:
            raise BadInput(f"{where}: azimuth {azi:g} rad is outside 0-2π (OSDC angles are rad)")
        rows.append((where, md, math.degrees(inc), math.degrees(azi)))
    imp.convert("OSDC Trajectory: MD in m, angles rad -> degree (x 57.29577951), no unit named")
    set_survey(imp, path, rows, "OSDC Trajectory")


def number(obj, key, where):
    """obj[key] as a finite float, or a one-line error naming `where` and the key."""
    v = obj.get(key) if isinstance(obj, dict) else None
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise BadInput(
            f"{where}: no {key}" if v is None else f"{where}: {key} {v!r} is not a number"
        )
    return float(v)


def set_survey(imp, path, rows, kind):
    """rows: (where, md m, inclination °, azimuth °), checked in order."""
    stations = []
    for where, md, inc, azi in rows:
        if not 0.0 <= inc <= 180.0:
            raise BadInput(f"{where}: inclination {inc:g}° is outside 0-180°")
        if stations and md <= stations[-1]["md"]:
            raise BadInput(
                f"{where}: MD {md:g} m is not beyond the station before ({stations[-1]['md']:g} m)"
            )
        stations.append({"md": md, "inc_deg": inc, "azi_deg": math.fmod(azi, 360.0)})
    if not stations:
        raise BadInput(f"{path.name}: the {kind} has no stations")
    if stations[0]["md"] > 0.0:
        first = stations[0]
        stations.insert(0, {"md": 0.0, "inc_deg": first["inc_deg"], "azi_deg": first["azi_deg"]})
        imp.assumed.append(
            f"survey: a station at MD 0 (the rig floor) with the tie-in's inclination "
            f"{first['inc_deg']:g}° and azimuth {first['azi_deg']:g}° (the first station is at "
            f"{first['md']:g} m)"
        )
    elif stations[0]["md"] < 0.0:
        raise BadInput(f"{path.name}: the first station is above the rig floor (MD < 0)")
    if imp.survey is not None:
        raise BadInput(f"{path.name}: a second survey (give one)")
    imp.survey = stations
    imp.sources.append(f"{path.name}: {kind}, {len(rows)} stations")


def tubular(imp, path, tub, via=""):
    comps = list(tub.tubular_component)
    if any(c.sequence is not None for c in comps):
        comps.sort(key=lambda c: c.sequence if c.sequence is not None else math.inf)
    string, role = [], None
    for i, c in enumerate(comps):
        where = f"{path.name}: TubularComponent {c.uid or i}"
        kind = getattr(c.type_tubular_component, "value", c.type_tubular_component) or ""
        if c.od is None:
            raise BadInput(f"{where}: no Od")
        if c.len is None:
            raise BadInput(f"{where}: no Len")
        od = imp.si(c.od, "m", where + " Od")
        length = imp.si(c.len, "m", where + " Len")
        role = BIT if kind.startswith("bit") else TYPES.get(kind)
        if c.id is not None:
            d = imp.si(c.id, "m", where + " Id")
        else:
            d = 0.0
            what = "a bit is solid" if role == BIT else "taken as solid"
            imp.assumed.append(f"{c.uid}: no Id; {what} (id 0)")
        mpl = None
        if c.wt_per_len is not None:
            mpl = imp.si(c.wt_per_len, "kg/m", where + " WtPerLen")
        else:
            imp.assumed.append(
                f"{c.uid}: no WtPerLen; mass from Od, Id and steel {DENSITY:g} kg/m³"
            )
        notes = []
        for stab in c.stabilizer or []:
            if stab.od_blade_mx is not None:
                blade = imp.si(stab.od_blade_mx, "m", where + " OdBladeMx")
                notes.append(unmodelled("blade", blade, od))
        if kind == "jar":
            notes.append("a rigid section (the jar's stroke is not modelled)")
        name = f"{kind or 'component'} ({c.uid})" if c.uid else kind
        string.append(section(imp, where, f"{c.uid or i} `{kind}`", role, notes,
                              name=name, od=od, id=d, length=length, mass_per_length=mpl))  # fmt: skip
    set_string(imp, path, string, role, f"Tubular{via}, {len(comps)} components")


def osdc_drillstring(imp, path, data):
    """An OSDC DrillString: each section's components Count times (one section of Count times
    the length where the section holds one component), a component's length the sum of its
    parts', its OD and ID those of its longest part (the body), its linear weight the parts'
    mass over its length. OSDC lists the string bit first or top first; read from content."""
    comps = []
    for i, sec in enumerate(data.get("DrillStringSectionList") or []):
        where = f"{path.name}: DrillStringSectionList[{i}]"
        count = sec.get("Count")
        if not isinstance(count, int) or isinstance(count, bool) or count < 1:
            raise BadInput(f"{where}: Count {count!r} is not a whole number of 1 or more")
        listed = sec.get("SectionComponentList") or []
        for _ in range(1 if len(listed) == 1 else count):
            for j, c in enumerate(listed):
                comps.append(
                    (f"{where}.SectionComponentList[{j}]", c, count if len(listed) == 1 else 1)
                )
    roles = [osdc_role(c, where) for where, c, _ in comps]
    if roles and (roles[0] == BIT or (roles[-1] != BIT and roles[0] != PIPE)):
        comps.reverse()
        roles.reverse()
        imp.assumed.append(f"{path.name}: listed bit first (its first component is not pipe); "
                           "reversed to the scenario's order, top to bit")  # fmt: skip
    imp.convert("OSDC DrillString: lengths and diameters in m, masses in kg, no unit named")
    string = []
    for (where, c, times), role in zip(comps, roles):
        parts = [osdc_part(imp, f"{where}.PartList[{k}]", p)
                 for k, p in enumerate(c.get("PartList") or [])]  # fmt: skip
        if not parts:
            raise BadInput(f"{where}: no PartList")
        length, mass = sum(p[0] for p in parts), sum(p[3] for p in parts)
        _, od, d, _, _ = max(parts, key=lambda p: p[0])  # the longest part: the body
        _, wide, _, _, wide_name = max(parts, key=lambda p: p[1])
        notes = [f"x {times}"] if times > 1 else []
        if wide > od:
            notes.append(unmodelled(wide_name, wide, od))
        label = f"{c.get('Name') or c.get('Type')}"
        string.append(section(imp, where, f"{where.split(': ')[1]} `{label}`", role, notes,
                              name=label, od=od, id=d, length=length * times,
                              mass_per_length=mass / length))  # fmt: skip
    last = roles[-1] if roles else None
    set_string(imp, path, string, last, f"OSDC DrillString, {len(comps)} components")


def osdc_part(imp, where, part):
    """(length, OD, ID, mass, name) of a DrillStringComponentPart; a missing Mass made as OSDC's
    getter makes it: its density (7800 kg/m³ by default) of its OD and ID."""
    length, od = number(part, "TotalLength", where), number(part, "OuterDiameter", where)
    d = number(part, "InnerDiameter", where) if part.get("InnerDiameter") is not None else 0.0
    if od <= 0.0 or length <= 0.0 or not 0.0 <= d < od:
        raise BadInput(f"{where}: needs TotalLength > 0 and 0 <= InnerDiameter < OuterDiameter")
    name = part.get("Name") or "part"
    if part.get("Mass"):
        return length, od, d, number(part, "Mass", where), name
    rho = part.get("AveragePartDensity") or part.get("MaterialDensity") or OSDC_STEEL
    imp.assumed.append(f"{where}: no Mass; {rho:g} kg/m³ of its OD and ID")
    return length, od, d, rho * math.pi / 4 * (od**2 - d**2) * length, name


def osdc_role(c, where):
    kind = c.get("Type") if isinstance(c, dict) else None
    if isinstance(kind, int) and not isinstance(kind, bool) and 0 <= kind < len(OSDC_TYPES):
        kind = list(OSDC_TYPES)[kind]
    if kind not in OSDC_TYPES:
        raise BadInput(f"{where}: Type {kind!r} is not one of {', '.join(OSDC_TYPES)}")
    if kind == "Other" and "motor" in f"{c.get('Name')} {c.get('Description')}".lower():
        return MOTOR
    return OSDC_TYPES[kind]


def unmodelled(what, wide, od):
    return (f"{what} OD {wide * 1000:.1f} mm not modelled (no blade or tool-joint contact): the "
            f"body OD {od * 1000:.1f} mm is used")  # fmt: skip


def section(imp, where, label, role, notes, **entry):
    """One string entry (a missing mass_per_length left to the scenario's steel), and the
    report's line of how it was mapped."""
    if entry["id"] >= entry["od"]:
        raise BadInput(f"{where}: ID {entry['id']:g} m is not less than OD {entry['od']:g} m")
    note = NOTES.get(role, "a plain section (type not known to the model)")
    imp.mapped.append(f"{label} -> " + "; ".join([note, *notes]))
    return {k: v for k, v in entry.items() if v is not None}


def set_string(imp, path, string, last_role, source):
    if not string:
        raise BadInput(f"{path.name}: the drill string has no components")
    if last_role != BIT:
        imp.assumed.append(f"the last component ({string[-1]['name']}) is taken as the bit")
    if imp.string is not None:
        raise BadInput(f"{path.name}: a second drill string (give one)")
    imp.string = string
    imp.sources.append(f"{path.name}: {source}")


def geometry(imp, path, geo):
    sections = []
    for i, s in enumerate(geo.wellbore_geometry_section):
        where = f"{path.name}: WellboreGeometrySection {s.uid or i}"
        interval = getattr(s, "md_interval", None) or getattr(s, "section_md_interval", None)
        if interval is None or s.id_section is None:
            raise BadInput(f"{where}: needs an MD interval and IdSection")
        if hasattr(interval, "md_min"):  # 2.1 eml:MdInterval (one uom)
            top = imp.si(_m(interval.md_min, interval.uom), "m", where + " MdMin")
            bottom = imp.si(_m(interval.md_max, interval.uom), "m", where + " MdMax")
        else:  # 2.0 MdInterval: MdTop, MdBase measures
            top = imp.si(interval.md_top, "m", where + " MdTop")
            bottom = imp.si(interval.md_base, "m", where + " MdBase")
        if bottom <= top:
            raise BadInput(f"{where}: bottom {bottom:g} m is not below top {top:g} m")
        d = imp.si(s.id_section, "m", where + " IdSection")
        kind = getattr(s.type_hole_casing, "value", s.type_hole_casing) or "section"
        sections.append({"name": f"{kind} ({s.uid})", "top": top, "bottom": bottom, "diameter": d})
    set_hole(imp, path, sections, "WellboreGeometry")


def _m(value, uom):
    class M:
        pass

    m = M()
    m.value, m.uom = value, uom
    return m


def osdc_architecture(imp, path, data):
    """The innermost bore of an OSDC WellBoreArchitecture: surface sections, then the last
    casing string's elements, then the open hole; OSDC depths (to the vertical datum) are
    shifted so that the top of the first surface section is MD 0 (the rig floor)."""

    def mean(x, where):
        v = None
        if isinstance(x, dict):
            for key in ("GaussianValue", "DiracDistributionValue"):
                if isinstance(x.get(key), dict):
                    v = x[key].get("Mean", x[key].get("Value"))
        if v is None:
            raise BadInput(f"{path.name}: {where}: no value")
        return float(v)

    sections, md = [], 0.0
    for i, s in enumerate(data.get("SurfaceSections") or []):
        length = mean(s.get("SectionLength"), f"SurfaceSections[{i}].SectionLength")
        d = mean(s.get("BodyID"), f"SurfaceSections[{i}].BodyID")
        sections.append({"name": f"{s.get('Type', 'surface')} [{i}]", "top": md,
                         "bottom": md + length, "diameter": d})  # fmt: skip
        md += length
    casings = data.get("CasingSections") or []
    if casings:
        inner = casings[-1]
        top = mean(inner.get("TopDepth"), f"CasingSections[{len(casings) - 1}].TopDepth")
        wellhead = mean(data["WellHead"]["Depth"], "WellHead.Depth") if "WellHead" in data else top
        datum = wellhead - md  # the rig floor's depth on the OSDC datum
        md = top - datum
        imp.assumed.append(
            f"{path.name}: MD 0 (the rig floor) at {datum:g} m on the file's vertical datum "
            f"(the wellhead at {wellhead:g} m less {wellhead - datum:g} m of surface sections); "
            "only the innermost casing string is read"
        )
        for j, el in enumerate(inner.get("CasingSectionElements") or []):
            where = f"CasingSections[{len(casings) - 1}].CasingSectionElements[{j}]"
            length = mean(el.get("SectionLength"), where + ".SectionLength")
            md = stacked(
                sections, f"casing [{j}]", md, length, mean(el.get("BodyID"), where + ".BodyID")
            )
    for j, hs in enumerate((data.get("OpenHoleSection") or {}).get("HoleSizes") or []):
        where = f"OpenHoleSection.HoleSizes[{j}]"
        length = mean(hs.get("Length"), where + ".Length")
        md = stacked(
            sections, f"open hole [{j}]", md, length, mean(hs.get("HoleSize"), where + ".HoleSize")
        )
    set_hole(imp, path, sections, "OSDC WellBoreArchitecture")


def stacked(sections, name, md, length, diameter):
    """Appends a section of `length` from `md` down; returns its bottom."""
    sections.append({"name": name, "top": md, "bottom": md + length, "diameter": diameter})
    return md + length


def set_hole(imp, path, sections, kind):
    if not sections:
        raise BadInput(f"{path.name}: the {kind} has no sections")
    sections.sort(key=lambda s: s["top"])
    for a, b in zip(sections, sections[1:]):
        if b["top"] < a["bottom"] - 1e-9:
            raise BadInput(
                f"{path.name}: {b['name']} (from {b['top']:g} m) overlaps {a['name']} "
                f"(to {a['bottom']:g} m)"
            )
        if b["top"] > a["bottom"] + 1e-9:
            raise BadInput(
                f"{path.name}: a gap between {a['name']} (to {a['bottom']:g} m) and {b['name']} "
                f"(from {b['top']:g} m)"
            )
    for s in sections:
        if s["top"] < 0.0 < s["bottom"] and s["top"] < -1000.0:
            raise BadInput(f"{path.name}: {s['name']} starts more than 1000 m above the rig floor")
    if imp.hole is not None:
        raise BadInput(f"{path.name}: a second hole description (give one)")
    imp.hole = sections
    imp.sources.append(f"{path.name}: {kind}, {len(sections)} sections")


READERS = {"Trajectory": trajectory, "Tubular": tubular, "WellboreGeometry": geometry,
           "OSDC WellBoreArchitecture": osdc_architecture, "OSDC Trajectory": osdc_trajectory,
           "OSDC DrillString": osdc_drillstring}  # fmt: skip


def read(paths):
    imp = Import()
    files = []
    for p in map(pathlib.Path, paths):
        fmt, kind, obj = kind_of(p)
        files.append((p, f"OSDC {kind}" if fmt == "osdc" else kind, obj))
    tubulars = {obj.uuid: (p, obj) for p, kind, obj in files if kind == "Tubular"}
    used = set()
    for p, kind, run in files:
        if kind == "BhaRun":  # its Tubular, by the uuid it refers to
            ref = run.tubular
            if ref is None:
                raise BadInput(f"{p.name}: BhaRun {run.uuid}: it refers to no Tubular")
            if ref.uuid not in tubulars:
                raise BadInput(
                    f"{p.name}: BhaRun {run.uuid}: its Tubular {ref.uuid} ({ref.title}) is not "
                    "among the files"
                )
            tp, tub = tubulars[ref.uuid]
            used.add(ref.uuid)
            tubular(imp, tp, tub, f" of BhaRun {run.uuid} ({p.name})")
    for p, kind, obj in files:
        if kind != "BhaRun" and not (kind == "Tubular" and obj.uuid in used):
            READERS[kind](imp, p, obj)
    missing = [n for n, v in (("Trajectory", imp.survey), ("Tubular or DrillString", imp.string),
                              ("WellboreGeometry or WellBoreArchitecture", imp.hole)) if v is None]  # fmt: skip
    if missing:
        raise BadInput(f"no {' and no '.join(missing)} among the files")
    return imp


def scenario(imp, bit_depth=None):
    length = sum(s["length"] for s in imp.string)
    if bit_depth is None:
        bit_depth = length
        imp.assumed.append(
            f"bit_depth {bit_depth:.2f} m: the string's length (its top at the rig floor)"
        )
    hole_bottom = imp.hole[-1]["bottom"]
    if bit_depth > hole_bottom + 1e-9:
        raise BadInput(
            f"the bit at {bit_depth:.2f} m is below the hole's deepest section ({hole_bottom:g} m)"
        )
    hole = [s for s in imp.hole if s["bottom"] > 0.0]
    if hole and hole[0]["top"] > 0.0:
        raise BadInput(f"the hole sections start at {hole[0]['top']:g} m, below the rig floor")
    imp.assumed.append(
        "mesh, material, contact, friction, solver: the scenario defaults (docs/scenario.md); "
        "the model constants are the FMU's parameter start values"
    )
    imp.assumed.append("start: steady (the scenario default); no gauge section")
    return {
        "description": "imported: " + "; ".join(imp.sources),
        "string": imp.string,
        "survey": imp.survey,
        "hole": hole,
        "bit_depth": bit_depth,
    }


def report(imp, sc, out):
    length = sum(s["length"] for s in sc["string"])
    lines = [f"# Import report: {out.name}", "", "## Sources", ""]
    lines += [f"- {s}" for s in imp.sources]
    lines += ["", "## Mapped components", ""] + [f"- {m}" for m in imp.mapped]
    lines += ["", "## Unit conversions", ""] + [f"- {c}" for c in imp.conversions or ["none"]]
    lines += ["", "## Assumed values", ""] + [f"- {a}" for a in imp.assumed]
    lines += [
        "",
        "## The result",
        "",
        f"- string: {len(sc['string'])} sections, {length:.2f} m",
        f"- survey: {len(sc['survey'])} stations to MD {sc['survey'][-1]['md']:.2f} m",
        f"- hole: {len(sc['hole'])} sections to MD {sc['hole'][-1]['bottom']:.2f} m",
        f"- bit_depth: {sc['bit_depth']:.2f} m",
        "- accepted by the FMU's own validation (config_file on an instance)",
        "",
    ]
    return "\n".join(lines)


def validate(model, path):
    """The FMU's own check: an instance started on the scenario; its refusal as Failed."""
    inst = model.instance("import")
    try:
        inst.set({"config_file": str(path)})
    except Exception:
        errors = inst.errors() or [inst.text() or "refused"]
        raise Failed(f"the FMU refuses the imported scenario: {errors[-1].splitlines()[0]}")
    finally:
        try:
            inst.fmu.freeInstance()
        except Exception:
            pass


def main(args, model):
    imp = read(args.files)
    sc = scenario(imp, args.bit_depth)
    out = pathlib.Path(args.out)
    folder = out.parent if str(out.parent) else pathlib.Path(".")
    folder.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".import-", suffix=".json", dir=folder)
    try:
        with os.fdopen(fd, "w") as f:
            json.dump(sc, f, indent=1)
        validate(model, tmp)
        text = report(imp, sc, out)
        os.replace(tmp, out)
    except BaseException:
        pathlib.Path(tmp).unlink(missing_ok=True)
        raise
    rep = out.with_suffix(".report.md")
    rep.write_text(text)
    print(f"{out}: {len(sc['string'])} string sections, {len(sc['survey'])} stations, "
          f"{len(sc['hole'])} hole sections; report {rep}")  # fmt: skip
    return 0
