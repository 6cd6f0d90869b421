//! The rig's system files, written from one description of the rig (the constants below):
//! rig/SystemStructure.ssd (zipped with both FMUs into rig/rig.ssp) and
//! rig/OspSystemStructure.xml. [`check`] reads them back, with the hand-written OSP-IS model
//! descriptions (`rig/<Model>_OspModelDescription.xml`), against the FMUs' modelDescription.xml.
//! It exists because no engine reports a name it cannot resolve: fmpy.ssp, Ecos and libcosim
//! skip an unknown parameter (at most with a warning), and libcosim connects nothing for an
//! unknown variable group.

use std::collections::{BTreeMap, BTreeSet};
use std::f64::consts::PI;
use std::fmt::Write as _;

use fmi2_codegen::{Description, Var};

/// A start value of the operating point.
#[derive(Clone, Copy, Debug)]
enum Value {
    Real(f64),
    String(&'static str),
}

/// The name of the operating point's parameter set: Ecos applies a Component's bindings only
/// when it is initialized with their set's name.
const OPERATING_POINT: &str = "30rpm";

/// One rig: its file's name, its components (each the FMU of the same identifier, in the
/// files' order), its operating point (component, variable, value), its connections
/// (component, output, component, input) and the outputs declared as connectors besides the
/// connected ones (fmpy.ssp records connectors only).
pub struct Rig {
    /// The SSP file's stem in rig/.
    pub name: &'static str,
    /// The name of the operating point's parameter set.
    pub operating_point: &'static str,
    /// The components.
    pub components: &'static [&'static str],
    parameters: &'static [(&'static str, &'static str, Value)],
    connections: &'static [(&'static str, &'static str, &'static str, &'static str)],
    recorded: &'static [(&'static str, &'static str)],
}

/// The rig: the stiff PI at 30 rpm, the string started at that speed, and the drive's torque
/// started at the string's steady surface torque there (what python/rig.py's
/// steady_surface_torque reads from the string; tests/python/test_engines.py checks the value);
/// speed down, torque back.
#[rustfmt::skip]
pub const RIG: Rig = Rig {
    name: "rig",
    operating_point: OPERATING_POINT,
    components: &["TopDrive", "Drillstring"],
    parameters: &[
        ("TopDrive", "controller", Value::String("stiff_pi")),
        ("TopDrive", "speed_setpoint", Value::Real(PI)),
        ("TopDrive", "surface_torque", Value::Real(6733.0)),
        ("Drillstring", "top_drive_speed", Value::Real(PI)),
    ],
    connections: &[
        ("TopDrive", "top_drive_speed", "Drillstring", "top_drive_speed"),
        ("Drillstring", "surface_torque", "TopDrive", "surface_torque"),
    ],
    recorded: &[
        ("TopDrive", "motor_torque"),
        ("Drillstring", "bit_angular_velocity"),
        ("Drillstring", "stick_slip_index"),
    ],
};

/// The flow of the mud rig's operating point (m³/s): 3400 L/min, the shipped motor's rated
/// flow.
const MUD_FLOW: f64 = 0.0567;

/// The rig with mud (docs/hydraulics.md, "The mud rig"): the shipped motor well (motor.json)
/// drilled at 60 rpm on the stiff PI, the mud pumped at 3400 L/min of 1200 kg/m³ through
/// Hydraulics.fmu, whose bit flow turns the string's motor, whose differential pressure adds to
/// the standpipe's and whose ROP adds the drilled volume, through six 14/32-in. nozzles (the
/// default three 12/32-in. would drop 47 MPa at this flow). The drive's torque, the circuit's
/// motor pressure and ROP start at the motor well's steady values there, so that every engine
/// starts steady (tests/python/test_mud_rig.py checks them).
#[rustfmt::skip]
pub const MUD_RIG: Rig = Rig {
    name: "rig_mud",
    operating_point: "60rpm_3400lpm",
    components: &["TopDrive", "Drillstring", "Hydraulics"],
    parameters: &[
        ("TopDrive", "controller", Value::String("stiff_pi")),
        ("TopDrive", "speed_setpoint", Value::Real(2.0 * PI)),
        ("TopDrive", "surface_torque", Value::Real(4962.0)),
        ("Drillstring", "config_file", Value::String("motor.json")),
        ("Drillstring", "mud_density", Value::Real(1200.0)),
        ("Drillstring", "top_drive_speed", Value::Real(2.0 * PI)),
        ("Drillstring", "flow_rate", Value::Real(MUD_FLOW)),
        ("Hydraulics", "config_file", Value::String("motor.json")),
        ("Hydraulics", "mud_density", Value::Real(1200.0)),
        ("Hydraulics", "pump_flow_rate", Value::Real(MUD_FLOW)),
        ("Hydraulics", "bit_nozzle_area", Value::Real(6.0e-4)),
        ("Hydraulics", "motor_differential_pressure", Value::Real(1.2195e6)),
        ("Hydraulics", "rop", Value::Real(0.008824)),
    ],
    connections: &[
        ("TopDrive", "top_drive_speed", "Drillstring", "top_drive_speed"),
        ("Drillstring", "surface_torque", "TopDrive", "surface_torque"),
        ("Hydraulics", "bit_flow_rate", "Drillstring", "flow_rate"),
        ("Drillstring", "motor_differential_pressure", "Hydraulics", "motor_differential_pressure"),
        ("Drillstring", "rop", "Hydraulics", "rop"),
    ],
    recorded: &[
        ("TopDrive", "motor_torque"),
        ("Drillstring", "bit_angular_velocity"),
        ("Drillstring", "motor_speed"),
        ("Drillstring", "weight_on_bit"),
        ("Hydraulics", "standpipe_pressure"),
        ("Hydraulics", "bottomhole_pressure"),
        ("Hydraulics", "ecd"),
    ],
};

/// The angular mechanical ports (torque, angular velocity) of the coupling, (simulator, variable
/// group of its OSP-IS model description): OspSystemStructure.xml connects these two.
const PORTS: [(&str, &str); 2] = [("TopDrive", "quill"), ("Drillstring", "top")];

/// The communication step of OspSystemStructure.xml and of the SSD's OSP annotation (libcosim).
const STEP: f64 = 0.01;

// No "--" in an XML comment: hence `cargo run -p fmu`.
const HEADER: &str = "<!-- Written by the packager (cargo run -p fmu) from fmu/src/rig.rs, the one \
description of the rig: edit that, not this file. -->";

fn variable<'a>(md: &'a Description, name: &str) -> Result<&'a Var, String> {
    md.variables
        .iter()
        .find(|v| v.name == name)
        .ok_or_else(|| format!("{}: no variable `{name}`", md.model_identifier))
}

fn value_xml(prefix: &str, v: Value) -> String {
    match v {
        Value::Real(x) => format!("<{prefix}Real value=\"{x}\"/>"),
        Value::String(s) => format!("<{prefix}String value=\"{s}\"/>"),
    }
}

/// SystemStructure.ssd. Each Component binds its own variables by their own names (Ecos reads
/// bindings on Components only). Its connectors are the connected and the recorded variables and
/// the bound parameters, each of the kind of its causality (SSP asks for that); a bound input that
/// is not connected (`speed_setpoint`) is no connector, because fmpy.ssp feeds every input
/// connector its connection's value, 0 when there is none, at every step.
pub fn ssd(rig: &Rig, mds: &BTreeMap<String, Description>) -> Result<String, String> {
    let mut s = String::new();
    writeln!(s, r#"<?xml version="1.0" encoding="UTF-8"?>"#).unwrap();
    writeln!(s, "{HEADER}").unwrap();
    writeln!(
        s,
        r#"<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations" version="1.0" name="{0}">
  <ssd:System name="{0}">
    <ssd:Elements>"#,
        rig.name
    )
    .unwrap();
    for &c in rig.components {
        let md = &mds[c];
        let mut names: Vec<&str> = Vec::new();
        let bound_parameters = rig
            .parameters
            .iter()
            .filter(|p| p.0 == c)
            .map(|p| p.1)
            .filter(|n| variable(md, n).is_ok_and(|v| v.causality == "parameter"));
        let connected = rig
            .connections
            .iter()
            .flat_map(|k| [(k.0, k.1), (k.2, k.3)])
            .filter(|e| e.0 == c)
            .map(|e| e.1);
        let recorded = rig.recorded.iter().filter(|r| r.0 == c).map(|r| r.1);
        for n in bound_parameters.chain(connected).chain(recorded) {
            if !names.contains(&n) {
                names.push(n);
            }
        }
        writeln!(
            s,
            r#"      <ssd:Component name="{c}" source="resources/{c}.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>"#
        )
        .unwrap();
        for n in names {
            let v = variable(md, n)?;
            writeln!(
                s,
                r#"          <ssd:Connector name="{n}" kind="{}"><ssc:{}/></ssd:Connector>"#,
                v.causality, v.kind
            )
            .unwrap();
        }
        writeln!(
            s,
            r#"        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="{}">
                <ssv:Parameters>"#,
            rig.operating_point
        )
        .unwrap();
        for (_, n, v) in rig.parameters.iter().filter(|p| p.0 == c) {
            writeln!(
                s,
                r#"                  <ssv:Parameter name="{n}">{}</ssv:Parameter>"#,
                value_xml("ssv:", *v)
            )
            .unwrap();
        }
        writeln!(
            s,
            r#"                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>"#
        )
        .unwrap();
    }
    writeln!(s, "    </ssd:Elements>\n    <ssd:Connections>").unwrap();
    for (a, x, b, y) in rig.connections {
        writeln!(
            s,
            r#"      <ssd:Connection startElement="{a}" startConnector="{x}" endElement="{b}" endConnector="{y}"/>"#
        )
        .unwrap();
    }
    // The annotation gives libcosim's SSP loader its algorithm; fmpy.ssp and Ecos take the step
    // from the caller (SSP 1.0 has no step size).
    writeln!(
        s,
        r#"    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="60">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{STEP}"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>"#
    )
    .unwrap();
    Ok(s)
}

/// OspSystemStructure.xml: the same operating point as initial values, the FMUs from the
/// packager's output directory (rig/..), and the coupling as one connection of the two ports.
pub fn osp() -> String {
    let mut s = String::new();
    writeln!(s, r#"<?xml version="1.0" encoding="utf-8"?>"#).unwrap();
    writeln!(s, "{HEADER}").unwrap();
    writeln!(
        s,
        r#"<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>{STEP}</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>"#
    )
    .unwrap();
    for &c in RIG.components {
        writeln!(
            s,
            r#"    <Simulator name="{c}" source="../{c}.fmu">
      <InitialValues>"#
        )
        .unwrap();
        for (_, n, v) in RIG.parameters.iter().filter(|p| p.0 == c) {
            writeln!(
                s,
                r#"        <InitialValue variable="{n}">{}</InitialValue>"#,
                value_xml("", *v)
            )
            .unwrap();
        }
        writeln!(s, "      </InitialValues>\n    </Simulator>").unwrap();
    }
    let [(a, x), (b, y)] = PORTS;
    writeln!(
        s,
        r#"  </Simulators>
  <Connections>
    <VariableGroupConnection>
      <VariableGroup simulator="{a}" name="{x}"/>
      <VariableGroup simulator="{b}" name="{y}"/>
    </VariableGroupConnection>
  </Connections>
</OspSystemStructure>"#
    )
    .unwrap();
    s
}

/// The FMU a `source` names: its file stem (resources/TopDrive.fmu, ../TopDrive.fmu).
fn fmu_of<'a>(
    source: &str,
    mds: &'a BTreeMap<String, Description>,
) -> Result<&'a Description, String> {
    let stem = std::path::Path::new(source)
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("");
    mds.get(stem)
        .ok_or_else(|| format!("source {source}: not one of the workspace's FMUs"))
}

/// A start value the engines set: a parameter or an input of the type the FMU declares.
fn settable(md: &Description, name: &str, ty: &str) -> Result<(), String> {
    let v = variable(md, name)?;
    if v.causality != "parameter" && v.causality != "input" {
        return Err(format!(
            "{}.{name}: {} cannot be set",
            md.model_identifier, v.causality
        ));
    }
    if v.kind != ty {
        return Err(format!(
            "{}.{name}: {ty} given, the FMU's is {}",
            md.model_identifier, v.kind
        ));
    }
    Ok(())
}

/// The start values a document sets, (component, variable) → (type, value), from the value
/// elements under `node` (ssv:Parameter or InitialValue, their name attribute `name_attr`).
fn values(
    node: roxmltree::Node,
    tag: &str,
    name_attr: &str,
    component: &str,
    md: &Description,
    out: &mut BTreeMap<(String, String), (String, String)>,
) -> Result<(), String> {
    for p in node.descendants().filter(|n| n.has_tag_name(tag)) {
        let name = p.attribute(name_attr).unwrap_or("");
        let ty = p.first_element_child().ok_or("a value without type")?;
        let ty_name = ty.tag_name().name();
        settable(md, name, ty_name)?;
        let value = ty.attribute("value").unwrap_or("").to_string();
        out.insert(
            (component.to_string(), name.to_string()),
            (ty_name.to_string(), value),
        );
    }
    Ok(())
}

/// The variable pairs a connection of two OSP-IS variable groups makes, as libcosim makes them:
/// the groups' variables in order, the nested groups in order; (output, input) by causality.
fn group_pairs(
    a: (&str, roxmltree::Node),
    b: (&str, roxmltree::Node),
    mds: &BTreeMap<String, Description>,
    out: &mut BTreeSet<(String, String, String, String)>,
) -> Result<(), String> {
    let vars = |g: roxmltree::Node| -> Vec<String> {
        g.children()
            .filter(|n| n.has_tag_name("Variable"))
            .map(|n| n.attribute("ref").unwrap_or("").to_string())
            .collect()
    };
    let is_group = |n: &roxmltree::Node| n.is_element() && !n.has_tag_name("Variable");
    let ga: Vec<_> = a.1.children().filter(is_group).collect();
    let gb: Vec<_> = b.1.children().filter(is_group).collect();
    let (va, vb) = (vars(a.1), vars(b.1));
    if va.len() != vb.len() || ga.len() != gb.len() {
        return Err(format!(
            "{}:{} and {}:{} have different shapes",
            a.0,
            a.1.attribute("name").unwrap_or(""),
            b.0,
            b.1.attribute("name").unwrap_or("")
        ));
    }
    for (x, y) in va.iter().zip(&vb) {
        let output = variable(&mds[a.0], x)?.causality == "output";
        out.insert(if output {
            (a.0.into(), x.clone(), b.0.into(), y.clone())
        } else {
            (b.0.into(), y.clone(), a.0.into(), x.clone())
        });
    }
    for (x, y) in ga.into_iter().zip(gb) {
        group_pairs((a.0, x), (b.0, y), mds, out)?;
    }
    Ok(())
}

fn parse<'a>(name: &str, text: &'a str) -> Result<roxmltree::Document<'a>, String> {
    roxmltree::Document::parse(text).map_err(|e| format!("{name}: {e}"))
}

/// The start values (component, variable) → (type, value) and the connections an SSD sets.
type SsdContent = (
    BTreeMap<(String, String), (String, String)>,
    BTreeSet<(String, String, String, String)>,
);

/// Checks an SSD against the FMUs' model descriptions (`mds`, by model identifier): every bound
/// parameter, connector and connection names a variable of its FMU, with its type and
/// causality; no binding sits at System level (Ecos ignores those). Returns what it sets.
pub fn check_ssd(ssd: &str, mds: &BTreeMap<String, Description>) -> Result<SsdContent, String> {
    let doc = parse("SystemStructure.ssd", ssd)?;
    let system = doc
        .root_element()
        .children()
        .find(|n| n.has_tag_name("System"))
        .ok_or("SystemStructure.ssd: no System")?;
    if system
        .children()
        .any(|n| n.has_tag_name("ParameterBindings"))
    {
        return Err(
            "SystemStructure.ssd: System-level parameter bindings (Ecos reads only a \
             Component's)"
                .into(),
        );
    }
    let mut ssp_values = BTreeMap::new();
    let mut connectors = BTreeMap::new();
    for c in system.descendants().filter(|n| n.has_tag_name("Component")) {
        let name = c.attribute("name").unwrap_or("");
        let md = fmu_of(c.attribute("source").unwrap_or(""), mds)?;
        for k in c.descendants().filter(|n| n.has_tag_name("Connector")) {
            let n = k.attribute("name").unwrap_or("");
            let v = variable(md, n)?;
            let kind = k.attribute("kind").unwrap_or("");
            let ty = k.first_element_child().map(|t| t.tag_name().name());
            if kind != v.causality || ty != Some(v.kind.as_str()) {
                return Err(format!(
                    "{name}.{n}: connector {kind} {ty:?}, the FMU's {} {}",
                    v.causality, v.kind
                ));
            }
            connectors.insert((name.to_string(), n.to_string()), kind.to_string());
        }
        values(c, "Parameter", "name", name, md, &mut ssp_values)?;
    }
    let mut ssp_pairs = BTreeSet::new();
    for k in system
        .descendants()
        .filter(|n| n.has_tag_name("Connection"))
    {
        let end = |e: &str, c: &str, kind: &str| -> Result<(String, String), String> {
            let key = (
                k.attribute(e).unwrap_or("").to_string(),
                k.attribute(c).unwrap_or("").to_string(),
            );
            match connectors.get(&key) {
                Some(x) if x == kind => Ok(key),
                _ => Err(format!(
                    "connection end {}.{}: no {kind} connector",
                    key.0, key.1
                )),
            }
        };
        let (a, x) = end("startElement", "startConnector", "output")?;
        let (b, y) = end("endElement", "endConnector", "input")?;
        ssp_pairs.insert((a, x, b, y));
    }

    Ok((ssp_values, ssp_pairs))
}

/// Checks the rig's files against the FMUs' model descriptions (`mds`, by model identifier):
/// the SSD as [`check_ssd`] does; every initial value and OSP-IS variable names a variable of
/// its FMU, with its type, causality and unit; each OSP-IS variable group a connection names
/// exists; the SSD and the OSP file set the same operating point and connect the same
/// variables. `omds` are the OSP-IS model descriptions' texts, by model identifier.
pub fn check(
    ssd: &str,
    osp: &str,
    omds: &BTreeMap<String, String>,
    mds: &BTreeMap<String, Description>,
) -> Result<(), String> {
    let (ssp_values, ssp_pairs) = check_ssd(ssd, mds)?;
    let doc = parse("OspSystemStructure.xml", osp)?;
    let mut osp_values = BTreeMap::new();
    let mut ports = BTreeMap::new();
    for s in doc.descendants().filter(|n| n.has_tag_name("Simulator")) {
        let name = s.attribute("name").unwrap_or("");
        let md = fmu_of(s.attribute("source").unwrap_or(""), mds)?;
        values(s, "InitialValue", "variable", name, md, &mut osp_values)?;
        let id = &md.model_identifier;
        let text = omds
            .get(id)
            .ok_or_else(|| format!("no {id}_OspModelDescription.xml"))?;
        ports.insert(name.to_string(), (id.clone(), text.as_str()));
    }
    if ssp_values != osp_values {
        return Err(format!(
            "the operating points differ: SystemStructure.ssd {ssp_values:?}, \
             OspSystemStructure.xml {osp_values:?}"
        ));
    }
    let omd_docs = ports
        .iter()
        .map(|(sim, (id, text))| {
            let d = parse(&format!("{id}_OspModelDescription.xml"), text)?;
            Ok((sim.clone(), (id.clone(), d)))
        })
        .collect::<Result<BTreeMap<_, _>, String>>()?;
    for (id, d) in omd_docs.values() {
        let md = &mds[id];
        for v in d.descendants().filter(|n| n.has_tag_name("Variable")) {
            let r = v.attribute("ref").unwrap_or("");
            let var = variable(md, r)?;
            if let Some(u) = v.attribute("unit").filter(|u| *u != var.unit) {
                return Err(format!("{id}.{r}: unit {u}, the FMU's is {}", var.unit));
            }
        }
    }
    let mut osp_pairs = BTreeSet::new();
    for k in doc
        .descendants()
        .filter(|n| n.has_tag_name("VariableGroupConnection"))
    {
        let mut ends = Vec::new();
        for g in k.children().filter(|n| n.has_tag_name("VariableGroup")) {
            let sim = g.attribute("simulator").unwrap_or("");
            let group = g.attribute("name").unwrap_or("");
            let (id, d) = omd_docs
                .get(sim)
                .ok_or_else(|| format!("variable group of an unknown simulator {sim}"))?;
            let node = d
                .descendants()
                .find(|n| n.has_tag_name("VariableGroups"))
                .and_then(|g| g.descendants().find(|n| n.attribute("name") == Some(group)))
                .ok_or_else(|| {
                    format!("{id}_OspModelDescription.xml: no variable group `{group}`")
                })?;
            ends.push((id.as_str(), node));
        }
        let [a, b] = ends[..] else {
            return Err("a VariableGroupConnection of other than two groups".into());
        };
        group_pairs(a, b, mds, &mut osp_pairs)?;
    }
    if ssp_pairs != osp_pairs {
        return Err(format!(
            "the connections differ: SystemStructure.ssd {ssp_pairs:?}, OspSystemStructure.xml \
             {osp_pairs:?}"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The workspace's model descriptions and OSP-IS model descriptions, by model identifier.
    fn sources() -> (BTreeMap<String, Description>, BTreeMap<String, String>) {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let mut mds = BTreeMap::new();
        let mut omds = BTreeMap::new();
        for (id, dir) in [
            ("Drillstring", "modelDescription"),
            ("TopDrive", "topdrive"),
            ("Hydraulics", "hydraulics"),
        ] {
            let text =
                std::fs::read_to_string(root.join(dir).join("modelDescription.xml")).unwrap();
            mds.insert(id.to_string(), fmi2_codegen::parse(&text).unwrap());
            let omd = root.join(format!("rig/{id}_OspModelDescription.xml"));
            if let Ok(text) = std::fs::read_to_string(omd) {
                omds.insert(id.to_string(), text);
            }
        }
        (mds, omds)
    }

    #[test]
    fn the_shipped_rig_passes() {
        let (mds, omds) = sources();
        check(&ssd(&RIG, &mds).unwrap(), &osp(), &omds, &mds).unwrap();
    }

    /// The mud rig's SSD names only variables its three FMUs have, of their types and
    /// causalities, and connects the bit flow, the motor's pressure and the ROP.
    #[test]
    fn the_shipped_mud_rig_passes() {
        let (mds, _) = sources();
        let (values, pairs) = check_ssd(&ssd(&MUD_RIG, &mds).unwrap(), &mds).unwrap();
        assert_eq!(pairs.len(), 5);
        assert!(pairs.contains(&(
            "Hydraulics".into(),
            "bit_flow_rate".into(),
            "Drillstring".into(),
            "flow_rate".into()
        )));
        assert_eq!(values.len(), MUD_RIG.parameters.len());
        let bad = ssd(&MUD_RIG, &mds)
            .unwrap()
            .replace(r#"name="pump_flow_rate""#, r#"name="pump_rate""#);
        assert!(check_ssd(&bad, &mds).unwrap_err().contains("pump_rate"));
    }

    /// Each file with one name changed to one no FMU has, or one binding moved: `check` names it.
    #[test]
    fn a_name_no_fmu_has_fails() {
        let (mds, omds) = sources();
        let (s, o) = (ssd(&RIG, &mds).unwrap(), osp());
        let err = |s: &str, o: &str, omds: &BTreeMap<String, String>| {
            check(s, o, omds, &mds).unwrap_err()
        };
        let bad = s.replace(r#"name="speed_setpoint""#, r#"name="speed_set_point""#);
        assert!(err(&bad, &o, &omds).contains("speed_set_point"));
        let bad = o.replace(r#"variable="controller""#, r#"variable="control""#);
        assert!(err(&s, &bad, &omds).contains("control"));
        let bad = o.replace(r#"name="quill""#, r#"name="shaft""#);
        assert!(err(&s, &bad, &omds).contains("shaft"));
        let mut bad = omds.clone();
        let text = bad["TopDrive"].replace(r#"ref="surface_torque""#, r#"ref="string_torque""#);
        bad.insert("TopDrive".into(), text);
        assert!(err(&s, &o, &bad).contains("string_torque"));
        // Dotted names at System level: what fmpy.ssp reads and Ecos ignores.
        let bad = s.replace(
            "    <ssd:Elements>",
            r#"    <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p"><ssv:Parameters><ssv:Parameter name="TopDrive.speed_setpoint"><ssv:Real value="1"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
    <ssd:Elements>"#,
        );
        assert!(err(&bad, &o, &omds).contains("System-level"));
        // The same names with another value in one file only.
        let bad = o.replace(r#"value="6733""#, r#"value="6000""#);
        assert!(err(&s, &bad, &omds).contains("operating points differ"));
    }
}
