//! Generates the FMI value-reference table, the GUID (with `fmi2-codegen`, shared with the other
//! FMU crates) and the model constants (the default and valid range of every input and
//! parameter, `crate::constants`) from modelDescription/modelDescription.xml, so that the code
//! and the XML cannot drift apart.

use fmi2_codegen::literal;
use std::fmt::Write as _;

fn main() {
    let path = "modelDescription/modelDescription.xml";
    println!("cargo:rerun-if-changed={path}");
    let text = std::fs::read_to_string(path).expect("read modelDescription.xml");
    let description = fmi2_codegen::parse(&text).expect("parse modelDescription.xml");
    let mut constants = String::new();
    // The inputs' and parameters' defaults and ranges: the model constants' one definition.
    for v in description
        .variables
        .iter()
        .filter(|v| matches!(v.causality.as_str(), "input" | "parameter"))
    {
        let unit = if v.unit.is_empty() {
            String::new()
        } else {
            format!(" ({})", v.unit)
        };
        writeln!(constants, "/// `{}`{unit}: {}.", v.name, v.description).unwrap();
        let name = v.name.to_uppercase();
        if v.kind == "String" {
            writeln!(constants, "pub const {name}: &str = {:?};", v.start_string).unwrap();
        } else {
            writeln!(
                constants,
                "pub const {name}: Constant = Constant {{ name: {:?}, start: {}, min: {}, max: {} }};",
                v.name,
                literal(v.start),
                literal(v.min),
                literal(v.max),
            )
            .unwrap();
        }
    }
    let dir = std::path::PathBuf::from(std::env::var("OUT_DIR").unwrap());
    std::fs::write(
        dir.join("model_description.rs"),
        fmi2_codegen::table(&description),
    )
    .expect("write the generated table");
    std::fs::write(dir.join("constants.rs"), constants).expect("write the generated constants");
}
