//! The parser against whole files: a third-party-style file with every optional part, each
//! FMU's own file, and malformed variants that must fail naming element, attribute and line.

use model_description::{parse, Causality, Start, VarType};

const BALL: &str = include_str!("fixtures/bouncing_ball_like.xml");

#[test]
fn accepts_a_third_party_file_with_every_optional_part() {
    let md = parse(BALL).expect("a valid FMI 2.0 file");
    assert_eq!(md.model_name, "BouncingBall");
    assert_eq!(
        md.model_exchange_identifier.as_deref(),
        Some("BouncingBall")
    );
    assert_eq!(md.model_variables.len(), 11);
    let h = md.variable("h").expect("h");
    assert_eq!(
        h.unit.as_deref(),
        Some("m"),
        "unit resolved through declaredType"
    );
    assert_eq!(
        md.variable("g").and_then(|g| g.min),
        Some(f64::NEG_INFINITY)
    );
    assert_eq!(
        md.variable("mode").map(|m| m.var_type),
        Some(VarType::Enumeration)
    );
    assert_eq!(
        md.variable("label").and_then(|l| l.start.clone()),
        Some(Start::String("a & b <c>".into()))
    );
    assert_eq!(
        md.variable("time").map(|t| t.causality),
        Some(Causality::Independent)
    );
    assert_eq!(md.model_structure.outputs[2].dependencies, Some(vec![]));
    assert_eq!(md.model_structure.outputs[0].dependencies, None);
    assert_eq!(md.default_experiment.and_then(|d| d.step_size), Some(1e-2));
}

/// Each case: (what to replace, replacement, expected element, attribute, line).
#[test]
fn rejects_missing_or_invalid_required_parts_naming_where() {
    let cases: &[(&str, &str, &str, Option<&str>, usize)] = &[
        (
            "guid=\"{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}\"",
            "",
            "fmiModelDescription",
            Some("guid"),
            4,
        ),
        (
            "fmiVersion=\"2.0\"",
            "fmiVersion=\"3.0\"",
            "fmiModelDescription",
            Some("fmiVersion"),
            4,
        ),
        (
            "name=\"e\" valueReference=\"6\"",
            "name=\"e\"",
            "ScalarVariable",
            Some("valueReference"),
            58,
        ),
        (
            "name=\"v\" valueReference=\"3\"",
            "valueReference=\"3\"",
            "ScalarVariable",
            Some("name"),
            49,
        ),
        (
            "<CoSimulation modelIdentifier=\"BouncingBall\"",
            "<CoSimulation",
            "CoSimulation",
            Some("modelIdentifier"),
            18,
        ),
        (
            "<Unknown index=\"4\"/>\n      <Unknown index=\"9\"",
            "<Unknown/>\n      <Unknown index=\"9\"",
            "Unknown",
            Some("index"),
            77,
        ),
        (
            "causality=\"input\" variability=\"discrete\"",
            "causality=\"input\" variability=\"sometimes\"",
            "ScalarVariable",
            Some("variability"),
            70,
        ),
        (
            "<Real start=\"0.7\" min=\"0.5\" max=\"1\"/>",
            "<Real start=\"zero\" min=\"0.5\" max=\"1\"/>",
            "Real",
            Some("start"),
            59,
        ),
        (
            "<Boolean start=\"true\"/>",
            "<Boolean/>",
            "ScalarVariable",
            Some("start"),
            70,
        ),
        (
            "<Unknown index=\"3\" dependencies=\"4\"/>",
            "<Unknown index=\"3\" dependencies=\"40\"/>",
            "Unknown",
            Some("dependencies"),
            81,
        ),
    ];
    for (from, to, element, attribute, line) in cases {
        assert!(BALL.contains(from), "fixture lost {from}");
        let xml = BALL.replacen(from, to, 1);
        let e = parse(&xml).expect_err(&format!("replacing {from} must fail"));
        assert_eq!(e.element.as_deref(), Some(*element), "{e}");
        assert_eq!(e.attribute.as_deref(), *attribute, "{e}");
        assert_eq!(e.line, Some(*line), "{e}");
    }
}

#[test]
fn rejects_non_xml_and_wrong_roots() {
    for bad in [
        "",
        "not xml at all",
        "<a><b></a>",
        "<fmiModelDescription",
        "<other/>",
    ] {
        assert!(parse(bad).is_err(), "{bad:?} must be rejected");
    }
}

#[test]
fn an_output_missing_from_model_structure_is_reported() {
    let xml = BALL.replacen(
        "<Unknown index=\"4\"/>\n      <Unknown index=\"9\"",
        "<Unknown index=\"9\"",
        1,
    );
    let e = parse(&xml).expect_err("v is an output");
    assert!(e.message.contains("output 'v'"), "{e}");
}

/// Deterministic mutation fuzzing (the cargo-fuzz target explores further): the parser must
/// return, never panic, on byte-level corruptions of a valid file.
#[test]
fn survives_ten_thousand_mutations() {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let base = BALL.as_bytes();
    let alphabet = b"<>/=\"' &;!?-[]abcXYZ019\n";
    for _ in 0..10_000 {
        let mut bytes = base.to_vec();
        for _ in 0..(1 + next() % 8) {
            let pos = (next() % bytes.len() as u64) as usize;
            match next() % 3 {
                0 => bytes[pos] = alphabet[(next() % alphabet.len() as u64) as usize],
                1 => {
                    bytes.remove(pos);
                }
                _ => bytes.insert(pos, alphabet[(next() % alphabet.len() as u64) as usize]),
            }
        }
        if let Ok(text) = std::str::from_utf8(&bytes) {
            let _ = parse(text);
        }
    }
}

/// Every unit our own modelDescriptions use is a `<Unit>` of their `<UnitDefinitions>` (FMI
/// 2.0, 2.2.3): FMPy refuses a file whose variable names an undefined unit, so one slip here
/// stops the FMU loading in FMPy at all.
#[test]
fn every_unit_our_fmus_use_is_defined() {
    fn used<'a>(e: &'a model_description::xml::Element, out: &mut Vec<(&'a str, usize)>) {
        if e.name != "Unit" && e.name != "BaseUnit" && e.name != "DisplayUnit" {
            if let Some(u) = e.attr("unit") {
                out.push((u, e.line));
            }
        }
        for c in &e.children {
            used(c, out);
        }
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut checked = 0;
    for entry in std::fs::read_dir(dir).expect("modelDescription/") {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|x| x != "xml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("readable");
        let root = model_description::xml::read_tree(&text).expect("well-formed");
        let defined: Vec<&str> = root
            .children_named("UnitDefinitions")
            .flat_map(|u| u.children_named("Unit"))
            .filter_map(|u| u.attr("name"))
            .collect();
        let mut units = Vec::new();
        used(&root, &mut units);
        for (u, line) in units {
            assert!(
                defined.contains(&u),
                "{}:{line}: unit '{u}' is not in <UnitDefinitions>",
                path.display()
            );
        }
        checked += 1;
    }
    assert!(checked >= 4, "the FMUs' files were found");
}
