//! Builds the release libraries and writes the FMUs of the workspace:
//!
//! - Drillstring.fmu: modelDescription/modelDescription.xml, binaries/linux64/Drillstring.so,
//!   resources/ (the scenarios) and documentation/index.html;
//! - TopDrive.fmu: topdrive/modelDescription.xml, binaries/linux64/TopDrive.so and
//!   documentation/index.html;
//! - Hydraulics.fmu: hydraulics/modelDescription.xml, binaries/linux64/Hydraulics.so,
//!   resources/ (the same scenarios: its geometry is the string's) and documentation/index.html.
//!
//! Each documentation page is the FMU's prose (documentation.html next to its
//! modelDescription.xml) and its variable table, generated from the XML. Then the rig, from the
//! one description in rig.rs, checked against its FMUs' model descriptions before anything is
//! written: rig/SystemStructure.ssd, rig/rig.ssp (that SSD with its FMUs in its resources/),
//! rig/rig_mud.ssp (the rig with mud's SSD with its three FMUs),
//! rig/OspSystemStructure.xml and next to it the OSP-IS model descriptions
//! (`rig/<Model>_OspModelDescription.xml`, hand-written in the workspace's rig/).
//!
//! cargo run --release -p fmu [output directory, default the workspace root]

mod rig;

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// One FMU of the workspace: its crate, its model description and prose, its resources.
struct Fmu {
    package: &'static str,
    identifier: &'static str,
    /// The folder of modelDescription.xml and documentation.html, from the workspace root.
    description_dir: &'static str,
    /// The folder whose .json and .csv files go into resources/, if any.
    resources: Option<&'static str>,
}

const FMUS: [Fmu; 3] = [
    Fmu {
        package: "drillstring",
        identifier: "Drillstring",
        description_dir: "modelDescription",
        resources: Some("resources"),
    },
    Fmu {
        package: "topdrive",
        identifier: "TopDrive",
        description_dir: "topdrive",
        resources: None,
    },
    Fmu {
        package: "hydraulics",
        identifier: "Hydraulics",
        description_dir: "hydraulics",
        resources: Some("resources"),
    },
];

fn main() {
    if let Err(e) = run() {
        eprintln!("package-fmu: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let root = manifest
        .parent()
        .ok_or("the packager lives in the workspace")?
        .to_path_buf();
    let out_dir = std::env::args()
        .nth(1)
        .map_or_else(|| root.clone(), PathBuf::from);
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut build = Command::new(cargo);
    build.args(["build", "--release", "--lib"]);
    for f in &FMUS {
        build.args(["-p", f.package]);
    }
    let status = build
        .current_dir(&root)
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err("building the libraries failed".into());
    }
    let target =
        std::env::var("CARGO_TARGET_DIR").map_or_else(|_| root.join("target"), PathBuf::from);
    let mut mds = BTreeMap::new();
    let mut omds = BTreeMap::new();
    for f in &FMUS {
        let xml = read(&root.join(f.description_dir).join("modelDescription.xml"))?;
        mds.insert(f.identifier.to_string(), fmi2_codegen::parse(&xml)?);
        if rig::RIG.components.contains(&f.identifier) {
            let omd = format!("rig/{}_OspModelDescription.xml", f.identifier);
            omds.insert(f.identifier.to_string(), read(&root.join(omd))?);
        }
    }
    let ssd = rig::ssd(&rig::RIG, &mds)?;
    let osp = rig::osp();
    rig::check(&ssd, &osp, &omds, &mds).map_err(|e| format!("the rig's files: {e}"))?;
    let mud_ssd = rig::ssd(&rig::MUD_RIG, &mds)?;
    rig::check_ssd(&mud_ssd, &mds).map_err(|e| format!("the mud rig's SSD: {e}"))?;
    let mut fmus = BTreeMap::new();
    for f in &FMUS {
        let out = out_dir.join(format!("{}.fmu", f.identifier));
        let files = contents(f, &root, &target)?;
        write_zip(&out, &files)?;
        println!("wrote {} ({} files)", out.display(), files.len());
        let fmu = std::fs::read(&out).map_err(|e| format!("{}: {e}", out.display()))?;
        fmus.insert(f.identifier, fmu);
    }
    let dir = out_dir.join("rig");
    std::fs::create_dir_all(&dir).map_err(|e| format!("rig/: {e}"))?;
    for (r, ssd) in [(&rig::RIG, &ssd), (&rig::MUD_RIG, &mud_ssd)] {
        let mut archive = vec![("SystemStructure.ssd".to_string(), ssd.clone().into_bytes())];
        for &c in r.components {
            archive.push((format!("resources/{c}.fmu"), fmus[c].clone()));
        }
        write_zip(&dir.join(format!("{}.ssp", r.name)), &archive)?;
    }
    let mut files = vec![
        ("SystemStructure.ssd".to_string(), ssd),
        ("OspSystemStructure.xml".to_string(), osp),
    ];
    // libcosim looks for <Model>_OspModelDescription.xml next to the FMU, then next to the
    // OspSystemStructure.xml.
    files.extend(
        omds.into_iter()
            .map(|(id, text)| (format!("{id}_OspModelDescription.xml"), text)),
    );
    for (name, text) in files {
        let p = dir.join(name);
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))?;
    }
    println!(
        "wrote {}: rig.ssp, its SSD, the OSP files, rig_mud.ssp",
        dir.display()
    );
    Ok(())
}

/// The files of one FMU: (path in the archive, bytes).
fn contents(f: &Fmu, root: &Path, target: &Path) -> Result<Vec<(String, Vec<u8>)>, String> {
    let library = target.join(format!("release/lib{}.so", f.package));
    let dir = root.join(f.description_dir);
    let xml = read(&dir.join("modelDescription.xml"))?;
    let prose = read(&dir.join("documentation.html"))?;
    let page = documentation(&xml, &prose)?;
    let mut files: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), xml.into_bytes()),
        (
            format!("binaries/linux64/{}.so", f.identifier),
            std::fs::read(&library).map_err(|e| format!("{}: {e}", library.display()))?,
        ),
        ("documentation/index.html".into(), page.into_bytes()),
    ];
    if let Some(res) = f.resources {
        let mut scenarios: Vec<PathBuf> = std::fs::read_dir(root.join(res))
            .map_err(|e| format!("{res}/: {e}"))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "json" || x == "csv"))
            .collect();
        scenarios.sort();
        for p in scenarios {
            let name = p
                .file_name()
                .and_then(|n| n.to_str())
                .ok_or("bad resource file name")?;
            files.push((
                format!("resources/{name}"),
                std::fs::read(&p).map_err(|e| format!("{}: {e}", p.display()))?,
            ));
        }
    }
    Ok(files)
}

fn read(p: &Path) -> Result<String, String> {
    std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))
}

fn write_zip(out: &Path, files: &[(String, Vec<u8>)]) -> Result<(), String> {
    let file = std::fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, data) in files {
        zip.start_file(name.as_str(), opts)
            .map_err(|e| e.to_string())?;
        zip.write_all(data).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// documentation/index.html: the title and description, the FMU's prose, and every variable
/// of its modelDescription.xml.
fn documentation(xml: &str, prose: &str) -> Result<String, String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    let mut rows = String::new();
    for v in root
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
    {
        let ty = v
            .children()
            .find(|c| c.is_element())
            .ok_or("variable without type")?;
        let attr = |n: roxmltree::Node, a: &str| n.attribute(a).unwrap_or("").to_string();
        let unit = match (ty.attribute("unit"), ty.attribute("displayUnit")) {
            (Some(u), Some(d)) => format!("{u} ({d})"),
            (Some(u), None) => u.to_string(),
            _ => String::new(),
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            attr(v, "name"),
            attr(v, "valueReference"),
            attr(v, "causality"),
            ty.tag_name().name(),
            escape(&unit),
            escape(&attr(ty, "start")),
            escape(&attr(ty, "min")),
            escape(&attr(ty, "max")),
            escape(&attr(v, "description")),
        ));
    }
    let name = escape(root.attribute("modelName").unwrap_or(""));
    Ok(format!(
        r#"<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>{name} FMU</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}td,th{{border:1px solid #ccc;padding:.2em .5em}}table{{border-collapse:collapse}}</style>
</head><body>
<h1>{name} (FMI 2.0 Co-Simulation)</h1>
<p>{description}</p>
{prose}
<h2>Variables</h2>
<table><tr><th>name</th><th>vr</th><th>causality</th><th>type</th><th>unit (display)</th><th>start</th><th>min</th><th>max</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        description = escape(root.attribute("description").unwrap_or("")),
    ))
}
