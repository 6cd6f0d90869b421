//! The documentation against the code: docs/fmi.md names every variable of the model
//! description, docs/rig.md every variable of TopDrive's, the scenarios in docs/scenario.md are valid, and every relative link in README.md
//! and docs/ points at a file and heading that exist (docs/architecture.md, "Where the tests
//! live").

use drillstring::adapter::VARIABLES;
use drillstring::config::Scenario;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The names without a table row (`| \`name\` |`) in the page at `path`.
fn missing_rows(path: &str, names: impl IntoIterator<Item = String>) -> Vec<String> {
    let page = read(&root().join(path));
    names
        .into_iter()
        .filter(|name| !page.contains(&format!("| `{name}` |")))
        .collect()
}

#[test]
fn fmi_page_names_every_variable() {
    let missing = missing_rows("docs/fmi.md", VARIABLES.iter().map(|v| v.name.to_string()));
    assert!(
        missing.is_empty(),
        "docs/fmi.md has no table row for {missing:?}"
    );
}

#[test]
fn rig_page_names_every_topdrive_variable() {
    let xml = read(&root().join("topdrive/modelDescription.xml"));
    let description = fmi2_codegen::parse(&xml).expect("TopDrive's model description");
    let missing = missing_rows(
        "docs/rig.md",
        description.variables.into_iter().map(|v| v.name),
    );
    assert!(
        missing.is_empty(),
        "docs/rig.md has no table row for {missing:?}"
    );
}

#[test]
fn scenario_page_examples_are_valid() {
    let page = read(&root().join("docs/scenario.md"));
    let blocks: Vec<&str> = page
        .split("```json\n")
        .skip(1)
        .map(|rest| rest.split("```").next().unwrap_or(""))
        .collect();
    assert!(!blocks.is_empty(), "docs/scenario.md has no JSON example");
    for block in blocks {
        if let Err(e) = Scenario::from_json(block, None) {
            panic!("docs/scenario.md example: {e}\n{block}");
        }
    }
}

/// GitHub's anchor of a heading: lower case, punctuation other than `-` and `_` dropped, spaces
/// as hyphens.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, '-' | '_' | ' '))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

fn anchors(text: &str) -> Vec<String> {
    text.lines()
        .filter_map(|l| l.strip_prefix('#'))
        .map(|l| slug(l.trim_start_matches('#')))
        .collect()
}

/// The targets of the markdown links `[text](target)` in a page.
fn links(text: &str) -> Vec<String> {
    text.split("](")
        .skip(1)
        .filter_map(|rest| rest.split(')').next())
        .map(str::to_string)
        .collect()
}

#[test]
fn relative_links_resolve() {
    let root = root();
    let mut pages = vec![root.join("README.md")];
    for entry in std::fs::read_dir(root.join("docs")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "md") {
            pages.push(path);
        }
    }
    let mut broken = Vec::new();
    for page in &pages {
        let text = read(page);
        for link in links(&text) {
            if link.contains("://") {
                continue;
            }
            let (file, anchor) = link.split_once('#').unwrap_or((&link, ""));
            let target = if file.is_empty() {
                page.clone()
            } else {
                page.parent().unwrap().join(file)
            };
            if !target.exists() {
                broken.push(format!("{}: {link} (no such file)", page.display()));
            } else if !anchor.is_empty() && !anchors(&read(&target)).iter().any(|a| a == anchor) {
                broken.push(format!("{}: {link} (no such heading)", page.display()));
            }
        }
    }
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}
