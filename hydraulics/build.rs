//! Generates Hydraulics' value-reference table and GUID from modelDescription.xml (with the
//! workspace's `fmi2-codegen`), so that the code and the XML cannot drift apart.

fn main() {
    // The drillstring crate (the scenario reader) is also Drillstring.so and exports the 34 FMI
    // functions for its own model; linked into this cdylib they would clash with ours. The
    // linker keeps the first definition, and rustc puts this crate's objects before its
    // dependencies' (tests/python/test_hydraulics.py instantiates Hydraulics.so by its GUID).
    println!("cargo:rustc-cdylib-link-arg=-Wl,--allow-multiple-definition");
    let path = "modelDescription.xml";
    println!("cargo:rerun-if-changed={path}");
    let text = std::fs::read_to_string(path).expect("read modelDescription.xml");
    let description = fmi2_codegen::parse(&text).expect("parse modelDescription.xml");
    let dir = std::path::PathBuf::from(std::env::var("OUT_DIR").unwrap());
    std::fs::write(
        dir.join("model_description.rs"),
        fmi2_codegen::table(&description),
    )
    .expect("write the generated table");
}
