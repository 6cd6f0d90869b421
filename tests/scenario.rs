//! The scenario file: the embedded default, unknown keys and out-of-range values named in the
//! error, the survey from CSV, and the model built from it (docs/scenario.md).

use drillstring::adapter::VARIABLES;
use drillstring::config::{BitLawKind, DEFAULT_SCENARIO, MODEL_CONSTANTS, Scenario};
use drillstring::constants;
use drillstring::system::Model;
use fmi2::{Causality, Kind};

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
    for m in MODEL_CONSTANTS {
        let (block, field) = m.key.split_once('.').unwrap();
        let e = error_of(&with(|v| v[block][field] = 1.0.into()));
        assert!(
            e.contains(m.key) && e.contains(m.parameter),
            "{}: {e}",
            m.key
        );
    }
}

/// The autodriller was a scenario key and a parameter; it is an input now, and the old key is
/// refused naming it. The stick law's keys are validated by name.
#[test]
fn an_input_is_not_a_scenario_key_and_the_stick_keys_are_checked() {
    let e = error_of(&with(|v| v["feed"]["autodriller"] = false.into()));
    assert!(
        e.contains("feed.autodriller") && e.contains("FMI input autodriller"),
        "{e}"
    );
    let e = error_of(&with(|v| v["friction"]["static_ratio"] = 0.9.into()));
    assert!(e.contains("friction.static_ratio must be ≥ 1"), "{e}");
    let e = error_of(&with(|v| v["friction"]["stick_distance"] = 0.0.into()));
    assert!(e.contains("friction.stick_distance must be > 0"), "{e}");
    let e = error_of(&with(|v| v["friction"]["law"] = "sticky".into()));
    assert!(e.contains("sticky") && e.contains("stick"), "{e}");
}

/// MODEL_CONSTANTS names every model-constant parameter of the model description, and only
/// those: the parameters that are not model constants are the sensor depths and the two file
/// names.
#[test]
fn the_table_is_the_model_constant_parameters() {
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
    let mut keys: Vec<&str> = MODEL_CONSTANTS.iter().map(|m| m.parameter).collect();
    params.sort_unstable();
    keys.sort_unstable();
    assert_eq!(params, keys);
}

/// Every numeric entry, checked against the model description and the scenario's own parse:
/// its constant is its variable's start and range; its key, read by serde into a scenario, is
/// the field it gets and sets; the scenario's default is the start; and a value outside the
/// range is refused naming the key.
#[test]
fn every_model_constant_is_its_variable_its_key_and_its_range() {
    let numbers: Vec<_> = MODEL_CONSTANTS
        .iter()
        .filter_map(|m| m.number.map(|n| (m, n)))
        .collect();
    assert_eq!(
        numbers.len(),
        MODEL_CONSTANTS.len() - 1,
        "all but the bit law"
    );
    let defaults = Scenario::paper();
    for (m, n) in numbers {
        let var = VARIABLES.iter().find(|v| v.name == m.parameter).unwrap();
        let c = n.constant;
        assert_eq!(
            (c.start, c.min, c.max),
            (var.start, var.min, var.max),
            "{}",
            m.key
        );
        assert_eq!(
            (n.get)(&defaults),
            c.start,
            "{}: the scenario's default",
            m.key
        );
        // A valid value other than the default, typed as the variable is.
        let (lo, hi) = (c.min.max(-1e6), c.max.min(c.min.max(0.0) + 1e6));
        let mut x = lo + 0.37 * (hi - lo);
        let json = match var.kind {
            Kind::Boolean => {
                x = 1.0 - c.start;
                serde_json::Value::from(x != 0.0)
            }
            Kind::Integer => {
                x = x.round();
                serde_json::Value::from(x as u32)
            }
            _ => serde_json::Value::from(x),
        };
        assert!(c.admits(x) && x != c.start, "{}: {x}", m.key);
        let (block, field) = m.key.split_once('.').unwrap();
        let mut v: serde_json::Value = serde_json::from_str(DEFAULT_SCENARIO).unwrap();
        if v.get(block).is_none() {
            v[block] = serde_json::json!({});
        }
        v[block][field] = json;
        let parsed: Scenario = serde_json::from_value(v).unwrap();
        assert_eq!((n.get)(&parsed), x, "{}: the key is the field", m.key);
        let mut set = defaults.clone();
        (n.set)(&mut set, x);
        assert_eq!(set, parsed, "{}: set writes the key's field", m.key);
        assert!(set.validate().is_ok());
        if var.kind != Kind::Boolean {
            let outside = if c.max.is_finite() {
                c.max * 2.0 + 1.0
            } else {
                c.min - 1.0
            };
            (n.set)(&mut set, outside);
            let e = set.validate().unwrap_err().to_string();
            assert!(e.contains(m.key), "{}: {e}", m.key);
        }
    }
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
