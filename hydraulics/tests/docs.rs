//! docs/hydraulics.md names every variable of Hydraulics' model description in a table row.

use hydraulics::VARIABLES;

#[test]
fn hydraulics_page_names_every_variable() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/hydraulics.md");
    let page = std::fs::read_to_string(path).expect("docs/hydraulics.md");
    let missing: Vec<&str> = VARIABLES
        .iter()
        .map(|v| v.name)
        .filter(|name| !page.contains(&format!("| `{name}` |")))
        .collect();
    assert!(
        missing.is_empty(),
        "docs/hydraulics.md has no table row for {missing:?}"
    );
}
