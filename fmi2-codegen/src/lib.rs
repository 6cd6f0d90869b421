//! Reads a `modelDescription.xml` at build time and writes its variable table as Rust source,
//! so that an FMU crate's code and its XML cannot drift apart. Each FMU crate's `build.rs`
//! calls [`parse`] and [`table`] (or [`write_table`], both at once) and `include!`s the result;
//! the table's types are those of the `fmi2` layer crate (`fmi2::Variable`).

use std::fmt::Write as _;

/// One `ScalarVariable` as the XML gives it.
#[derive(Clone, Debug, PartialEq)]
pub struct Var {
    /// The variable's name.
    pub name: String,
    /// Its value reference.
    pub vr: u32,
    /// `Real`, `Integer`, `Boolean` or `String`.
    pub kind: String,
    /// `input`, `output`, `parameter`, … (`local` if absent).
    pub causality: String,
    /// `fixed`, `tunable`, `continuous`, … (`continuous` if absent).
    pub variability: String,
    /// The start value of a number (a Boolean as 1 or 0), NaN if none.
    pub start: f64,
    /// The start value of a String (empty if none).
    pub start_string: String,
    /// The declared minimum (−∞ if none).
    pub min: f64,
    /// The declared maximum (+∞ if none).
    pub max: f64,
    /// The `description` attribute.
    pub description: String,
    /// The `unit` attribute of the type element.
    pub unit: String,
}

/// What a model description declares.
#[derive(Clone, Debug, PartialEq)]
pub struct Description {
    /// The `guid` attribute.
    pub guid: String,
    /// The `modelIdentifier` of the CoSimulation element.
    pub model_identifier: String,
    /// Every scalar variable, in the XML's order.
    pub variables: Vec<Var>,
}

/// Parses the text of a model description.
pub fn parse(text: &str) -> Result<Description, String> {
    let doc = roxmltree::Document::parse(text).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    let guid = root.attribute("guid").ok_or("no guid")?.to_string();
    let model_identifier = root
        .descendants()
        .find(|n| n.has_tag_name("CoSimulation"))
        .and_then(|n| n.attribute("modelIdentifier"))
        .ok_or("no CoSimulation modelIdentifier")?
        .to_string();
    let mut variables = Vec::new();
    for v in root
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
    {
        let name = v.attribute("name").ok_or("a variable without name")?;
        let vr = v
            .attribute("valueReference")
            .and_then(|s| s.parse().ok())
            .ok_or_else(|| format!("{name}: no valid valueReference"))?;
        let ty = v
            .children()
            .find(|c| c.is_element())
            .ok_or_else(|| format!("{name}: no type element"))?;
        let kind = ty.tag_name().name().to_string();
        let number = |a: &str, default: f64| -> Result<f64, String> {
            ty.attribute(a).map_or(Ok(default), |s| {
                s.parse()
                    .map_err(|_| format!("{name}: {a}={s} is not a number"))
            })
        };
        let start_attr = ty.attribute("start").unwrap_or("");
        // Numbers, integers and booleans (1 or 0) as f64; strings as text.
        let (start, start_string) = match kind.as_str() {
            "Real" | "Integer" => (number("start", f64::NAN)?, String::new()),
            "Boolean" => (
                match start_attr {
                    "true" | "1" => 1.0,
                    "false" | "0" => 0.0,
                    _ => f64::NAN,
                },
                String::new(),
            ),
            _ => (f64::NAN, start_attr.to_string()),
        };
        variables.push(Var {
            name: name.to_string(),
            vr,
            kind,
            causality: v.attribute("causality").unwrap_or("local").to_string(),
            variability: v
                .attribute("variability")
                .unwrap_or("continuous")
                .to_string(),
            start,
            start_string,
            min: number("min", f64::NEG_INFINITY)?,
            max: number("max", f64::INFINITY)?,
            description: v.attribute("description").unwrap_or("").to_string(),
            unit: ty.attribute("unit").unwrap_or("").to_string(),
        });
    }
    Ok(Description {
        guid,
        model_identifier,
        variables,
    })
}

/// The Rust source of the table: `GUID`, `MODEL_IDENTIFIER`, `VARIABLES` (of
/// `fmi2::Variable`) and a module `vr` with one `u32` constant per variable, its name in
/// upper case.
pub fn table(d: &Description) -> String {
    let mut out = String::new();
    writeln!(out, "/// The GUID of modelDescription.xml.").unwrap();
    writeln!(out, "pub const GUID: &str = {:?};", d.guid).unwrap();
    writeln!(out, "/// The modelIdentifier of modelDescription.xml.").unwrap();
    writeln!(
        out,
        "pub const MODEL_IDENTIFIER: &str = {:?};",
        d.model_identifier
    )
    .unwrap();
    writeln!(
        out,
        "/// Every scalar variable of modelDescription.xml, in its order."
    )
    .unwrap();
    writeln!(out, "pub const VARIABLES: &[::fmi2::Variable] = &[").unwrap();
    let mut consts = String::new();
    for v in &d.variables {
        writeln!(
            out,
            "    ::fmi2::Variable {{ name: {:?}, vr: {}, kind: ::fmi2::Kind::{}, causality: \
             ::fmi2::Causality::{}, variability: ::fmi2::Variability::{}, start: {}, \
             start_string: {:?}, min: {}, max: {} }},",
            v.name,
            v.vr,
            v.kind,
            pascal(&v.causality),
            pascal(&v.variability),
            literal(v.start),
            v.start_string,
            literal(v.min),
            literal(v.max),
        )
        .unwrap();
        writeln!(consts, "    /// Value reference of `{}`.", v.name).unwrap();
        writeln!(
            consts,
            "    pub const {}: u32 = {};",
            v.name.to_uppercase(),
            v.vr
        )
        .unwrap();
    }
    writeln!(out, "];").unwrap();
    writeln!(out, "/// Value references by variable name.").unwrap();
    writeln!(out, "pub mod vr {{").unwrap();
    out.push_str(&consts);
    writeln!(out, "}}").unwrap();
    out
}

/// A build script's whole work for an FMU crate: reads the model description at `path`, has
/// cargo rerun the script when it changes, and writes its [`table`] to
/// `$OUT_DIR/model_description.rs`. Panics (failing the build) if any of it fails.
pub fn write_table(path: &str) {
    println!("cargo:rerun-if-changed={path}");
    let text = std::fs::read_to_string(path).expect("read modelDescription.xml");
    let description = parse(&text).expect("parse modelDescription.xml");
    let dir = std::path::PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR, set by cargo"));
    std::fs::write(dir.join("model_description.rs"), table(&description))
        .expect("write the generated table");
}

/// `calculatedParameter` → `CalculatedParameter`.
fn pascal(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map_or(String::new(), |f| f.to_uppercase().chain(c).collect())
}

/// An f64 as a Rust literal (NaN and the infinities by name).
pub fn literal(x: f64) -> String {
    if x.is_nan() {
        "f64::NAN".into()
    } else if x == f64::INFINITY {
        "f64::INFINITY".into()
    } else if x == f64::NEG_INFINITY {
        "f64::NEG_INFINITY".into()
    } else {
        format!("{x:?}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{1}">
      <CoSimulation modelIdentifier="M"/>
      <ModelVariables>
        <ScalarVariable name="u" valueReference="1" causality="input" description="an input">
          <Real unit="m" min="0" max="2" start="1.5"/></ScalarVariable>
        <ScalarVariable name="on" valueReference="2" causality="parameter" variability="fixed">
          <Boolean start="true"/></ScalarVariable>
        <ScalarVariable name="law" valueReference="3" causality="parameter" variability="fixed">
          <String start="stiff"/></ScalarVariable>
      </ModelVariables></fmiModelDescription>"#;

    #[test]
    fn reads_every_attribute() {
        let d = parse(XML).unwrap();
        assert_eq!((d.guid.as_str(), d.model_identifier.as_str()), ("{1}", "M"));
        let u = &d.variables[0];
        assert_eq!(
            (u.vr, u.kind.as_str(), u.causality.as_str()),
            (1, "Real", "input")
        );
        assert_eq!((u.start, u.min, u.max), (1.5, 0.0, 2.0));
        assert_eq!((u.unit.as_str(), u.description.as_str()), ("m", "an input"));
        assert_eq!(d.variables[1].start, 1.0);
        assert_eq!(d.variables[1].max, f64::INFINITY);
        assert_eq!(d.variables[2].start_string, "stiff");
        let t = table(&d);
        assert!(t.contains("pub const LAW: u32 = 3;"), "{t}");
        assert!(t.contains("causality: ::fmi2::Causality::Parameter"), "{t}");
        assert!(t.contains("min: f64::NEG_INFINITY"), "{t}");
    }

    #[test]
    fn refuses_a_bad_number() {
        let bad = XML.replace("max=\"2\"", "max=\"two\"");
        assert_eq!(parse(&bad).unwrap_err(), "u: max=two is not a number");
    }
}
