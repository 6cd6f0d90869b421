//! Generates TopDrive's value-reference table and GUID from modelDescription.xml (with the
//! workspace's `fmi2-codegen`), so that the code and the XML cannot drift apart.

fn main() {
    fmi2_codegen::write_table("modelDescription.xml");
}
