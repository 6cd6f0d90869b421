//! Generates Hydraulics' value-reference table and GUID from modelDescription.xml (with the
//! workspace's `fmi2-codegen`), so that the code and the XML cannot drift apart.

fn main() {
    fmi2_codegen::write_table("modelDescription.xml");
    // The drillstring crate (the scenario reader) is also Drillstring.so and exports the 34 FMI
    // functions for its own model; linked into this cdylib they would clash with ours. The
    // linker keeps the first definition, and rustc puts this crate's objects before its
    // dependencies' (tests/python/test_hydraulics.py instantiates Hydraulics.so by its GUID).
    println!("cargo:rustc-cdylib-link-arg=-Wl,--allow-multiple-definition");
}
