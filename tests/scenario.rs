//! The scenario file: the embedded default, unknown keys and out-of-range values named in the
//! error, the survey from CSV, and the model built from it (docs/scenario.md).

use drillstring::adapter::VARIABLES;
use drillstring::config::{BitLawKind, DEFAULT_SCENARIO, PARAMETER_KEYS, Scenario};
use drillstring::constants;
use drillstring::system::Model;
use fmi2::Causality;

fn with(edit: impl Fn(&mut serde_json::Value)) -> String {
    let mut v: serde_json::Value = serde_json::from_str(DEFAULT_SCENARIO).unwrap();
    edit(&mut v);
    v.to_string()
}

fn error_of(text: &str) -> String {
    Scenario::from_json(text, None).unwrap_err().to_string()
}

#[test]
fn embedded_default_is_the_paper_string() {
    let sc = Scenario::paper();
    assert_eq!(sc.string.len(), 13);
    assert!((sc.string_length() - 6245.23).abs() < 1e-9);
    let (model, _) = Model::from_scenario(&sc).unwrap();
    let (length, mass) = model.string().length_and_mass();
    assert!((length - 6245.23).abs() < 1e-9);
    // Table 1: about 2.59 MN in air.
    assert!(
        (mass * 9.80665 / 2.59e6 - 1.0).abs() < 0.01,
        "weight {} N",
        mass * 9.80665
    );
    // Element breaks at every section boundary, none longer than 47.5 m.
    assert!(model.string().elements.iter().all(|e| e.le <= 47.5 + 1e-9));
    assert_eq!(
        model
            .string()
            .element_section
            .windows(2)
            .filter(|w| w[0] != w[1])
            .count(),
        12
    );
}

#[test]
fn unknown_keys_are_named() {
    let e = error_of(&with(|v| v["bit_dept"] = 6270.0.into()));
    assert!(e.contains("bit_dept"), "{e}");
    let e = error_of(&with(|v| v["contact"]["stifness"] = 1.0.into()));
    assert!(e.contains("stifness"), "{e}");
    let e = error_of(&with(|v| v["string"][2]["OD"] = 0.1.into()));
    assert!(e.contains("OD"), "{e}");
}

#[test]
fn out_of_range_values_name_the_field() {
    type Edit = Box<dyn Fn(&mut serde_json::Value)>;
    let cases: Vec<(Edit, &str)> = vec![
        (
            Box::new(|v| v["string"][3]["od"] = (-0.2).into()),
            "string[3].od",
        ),
        (
            Box::new(|v| v["string"][0]["id"] = 0.2.into()),
            "string[0].id",
        ),
        (
            Box::new(|v| v["survey"][1]["inc_deg"] = 200.0.into()),
            "survey[1].inc_deg",
        ),
        (
            Box::new(|v| v["hole"][1]["diameter"] = 0.0.into()),
            "hole[1].diameter",
        ),
        (
            Box::new(|v| v["friction"]["slip_velocity"] = (-0.1).into()),
            "friction.slip_velocity",
        ),
        (
            Box::new(|v| v["solver"]["tolerance"] = 0.5.into()),
            "solver.tolerance",
        ),
        (
            Box::new(|v| v["mesh"]["max_element_length"] = 0.0.into()),
            "mesh.max_element_length",
        ),
        (Box::new(|v| v["bit_depth"] = 0.0.into()), "bit_depth"),
        (
            Box::new(|v| v["hole"][1]["bottom"] = 6000.0.into()),
            "above the bit",
        ),
        (
            Box::new(|v| v["hole"][1]["top"] = 5950.0.into()),
            "no section covers",
        ),
    ];
    for (edit, name) in cases {
        let e = error_of(&with(edit));
        assert!(e.contains(name), "expected '{name}' in: {e}");
    }
    let e = error_of("{ not json");
    assert!(e.starts_with("scenario:"), "{e}");
}

#[test]
fn ellipse_sections_and_csv_survey() {
    let dir = std::env::temp_dir().join(format!("drillstring-scenario-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("well.csv"),
        "md,inc,azi\n0,0,0\n3000,0.4,35\n6300,0.8,35\n",
    )
    .unwrap();
    let text = with(|v| {
        v.as_object_mut().unwrap().remove("survey");
        v["survey_csv"] = "well.csv".into();
        v["hole"] = serde_json::json!([
            {"top": 0.0, "bottom": 5900.0, "diameter": 0.3397},
            {"top": 5900.0, "bottom": 6120.0, "diameter": 0.33736},
            {"top": 6120.0, "bottom": 6270.0, "major": 0.453, "minor": 0.33736, "orientation_deg": 90.0}
        ]);
    });
    std::fs::write(dir.join("case3.json"), &text).unwrap();
    let sc = Scenario::from_file(&dir.join("case3.json")).unwrap();
    assert_eq!(sc.stations().len(), 3);
    assert_eq!(sc.stations()[1].md, 3000.0);
    let (model, _) = Model::from_scenario(&sc).unwrap();
    let hole = model.contact().unwrap().hole();
    assert!(matches!(
        hole.section_at(6200.0).unwrap().shape,
        drillstring::well::Shape::Ellipse { orientation, .. } if (orientation - std::f64::consts::FRAC_PI_2).abs() < 1e-12
    ));
    // Below the deepest section the hole is the one the bit cuts: its own diameter, as deep as
    // it drills (without it the BHA loses its wall once it has drilled past 6270 m).
    let bit_radius = sc.string.last().unwrap().od / 2.0;
    for md in [6270.5, 6400.0, 9000.0] {
        let cut = hole.section_at(md).unwrap();
        assert_eq!(cut.top, 6270.0);
        assert!(
            matches!(cut.shape, drillstring::well::Shape::Circle { radius } if radius == bit_radius)
        );
    }
    std::fs::write(dir.join("bad.csv"), "md,inc,azi\n0,0,0\n3000,x,35\n").unwrap();
    let bad = text.replace("well.csv", "bad.csv");
    std::fs::write(dir.join("bad.json"), bad).unwrap();
    let e = Scenario::from_file(&dir.join("bad.json"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("survey_csv line 3"), "{e}");
    let e = Scenario::from_file(&dir.join("missing.json"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("missing.json"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The model constants that are FMI parameters are not scenario keys (docs/fmi.md, "Parameters
/// and the scenario file"): a file that sets one is refused, naming the key and the parameter.
#[test]
fn model_constants_are_refused_naming_the_parameter() {
    for (key, parameter) in PARAMETER_KEYS {
        let (block, field) = key.split_once('.').unwrap();
        let e = error_of(&with(|v| v[block][field] = 1.0.into()));
        assert!(e.contains(key) && e.contains(parameter), "{key}: {e}");
    }
}

/// PARAMETER_KEYS names every model-constant parameter of the model description, and only those:
/// the parameters that are not model constants are the sensor depths and the two file names.
#[test]
fn parameter_keys_are_the_model_constant_parameters() {
    let others = [
        "sensor_depth_1",
        "sensor_depth_2",
        "sensor_depth_3",
        "sensor_depth_4",
        "config_file",
        "profile_file",
    ];
    let mut params: Vec<&str> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter && !others.contains(&v.name))
        .map(|v| v.name)
        .collect();
    let mut keys: Vec<&str> = PARAMETER_KEYS.iter().map(|(_, p)| *p).collect();
    params.sort_unstable();
    keys.sort_unstable();
    assert_eq!(params, keys);
}

/// The scenario's defaults are the parameters' start values, and its checks their ranges.
#[test]
fn defaults_and_ranges_are_the_parameters() {
    let sc = Scenario::paper();
    assert_eq!(BitLawKind::default().name(), constants::BIT_LAW);
    assert_eq!(sc.bit.law.name(), constants::BIT_LAW);
    assert_eq!(
        sc.friction.coefficient,
        constants::FRICTION_COEFFICIENT.start
    );
    assert_eq!(sc.solver.internal_step, constants::INTERNAL_STEP.start);
    assert_eq!(f64::from(sc.bit.blades), constants::BLADES.start);
    let mut bad = sc.clone();
    bad.solver.internal_step = constants::INTERNAL_STEP.max * 2.0;
    let e = bad.validate().unwrap_err().to_string();
    assert!(
        e.contains("solver.internal_step") && e.contains("0.01"),
        "{e}"
    );
    let mut edge = sc.clone();
    edge.contact.stiffness = constants::CONTACT_STIFFNESS.max;
    edge.validate().unwrap();
}
