//! Structural checks of the generated modelDescription.xml of the test model
//! (checklist 4-14), on the parsed XML rather than on the table that produced it.
#![allow(unsafe_code)] // FMI C ABI: calls the layer's extern "C" entry points

use std::collections::HashMap;

use fmi2_export::FmiModel;
use fmi_testmodel::TestModel;
use fmu_pack::model_description::write_model_description;
use quick_xml::events::Event;
use quick_xml::{Reader, XmlVersion};

#[derive(Debug, Default, Clone)]
struct Sv {
    attrs: HashMap<String, String>,
    ty: String,
    ty_attrs: HashMap<String, String>,
}

#[derive(Debug, Default)]
struct Md {
    root: HashMap<String, String>,
    cosim: HashMap<String, String>,
    me: HashMap<String, String>,
    /// The order of the root's children (ModelExchange must precede CoSimulation).
    children: Vec<String>,
    units: Vec<String>,
    categories: Vec<String>,
    experiment: HashMap<String, String>,
    vars: Vec<Sv>,
    outputs: Vec<HashMap<String, String>>,
    derivatives: Vec<HashMap<String, String>>,
    initial_unknowns: Vec<HashMap<String, String>>,
}

fn attrs(e: &quick_xml::events::BytesStart) -> HashMap<String, String> {
    e.attributes()
        .map(|a| {
            let a = a.unwrap();
            (a.key.as_ref().to_string(), a.normalized_value(XmlVersion::Implicit1_0).unwrap().into_owned())
        })
        .collect()
}

fn parse(xml: &str) -> Md {
    let mut r = Reader::from_str(xml);
    let mut md = Md::default();
    let mut path: Vec<String> = Vec::new();
    loop {
        let ev = r.read_event().unwrap();
        let (e, empty) = match &ev {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(_) => {
                path.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = e.name().as_ref().to_string();
        let parent = path.last().map(String::as_str).unwrap_or("");
        let a = attrs(&e);
        if parent == "fmiModelDescription" {
            md.children.push(name.clone());
        }
        match (parent, name.as_str()) {
            ("", "fmiModelDescription") => md.root = a,
            ("fmiModelDescription", "CoSimulation") => md.cosim = a,
            ("fmiModelDescription", "ModelExchange") => md.me = a,
            ("UnitDefinitions", "Unit") => md.units.push(a["name"].clone()),
            ("LogCategories", "Category") => md.categories.push(a["name"].clone()),
            ("fmiModelDescription", "DefaultExperiment") => md.experiment = a,
            ("ModelVariables", "ScalarVariable") => md.vars.push(Sv { attrs: a, ..Default::default() }),
            ("ScalarVariable", ty) => {
                let v = md.vars.last_mut().unwrap();
                v.ty = ty.to_string();
                v.ty_attrs = a;
            }
            ("Outputs", "Unknown") => md.outputs.push(a),
            ("Derivatives", "Unknown") => md.derivatives.push(a),
            ("InitialUnknowns", "Unknown") => md.initial_unknowns.push(a),
            _ => {}
        }
        if !empty {
            path.push(name);
        }
    }
    md
}

#[test]
fn model_description_is_structurally_sound() {
    let xml = write_model_description::<TestModel>();
    let md = parse(&xml);

    assert_eq!(md.root["fmiVersion"], "2.0");
    assert_eq!(md.root["guid"], TestModel::GUID);
    assert_eq!(md.root["variableNamingConvention"], "structured");
    assert_eq!(md.root["numberOfEventIndicators"], "1");
    assert_eq!(md.cosim["modelIdentifier"], TestModel::MODEL_IDENTIFIER);
    assert_eq!(md.me["modelIdentifier"], TestModel::MODEL_IDENTIFIER);
    assert_eq!(md.children[..2], ["ModelExchange", "CoSimulation"], "schema order");
    for (flag, value) in [
        ("completedIntegratorStepNotNeeded", "false"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canNotUseMemoryManagementFunctions", "true"),
    ] {
        assert_eq!(md.me[flag], value, "{flag}");
    }
    for flag in [
        "canHandleVariableCommunicationStepSize",
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
        "canNotUseMemoryManagementFunctions",
    ] {
        assert_eq!(md.cosim[flag], "true", "{flag}");
    }
    for key in ["startTime", "stopTime", "stepSize"] {
        assert!(md.experiment[key].parse::<f64>().is_ok(), "{key}");
    }
    for c in ["logStatusError", "logStatusDiscard", "logStatusWarning", "logAll", "logModel"] {
        assert!(md.categories.iter().any(|x| x == c), "{c}");
    }

    let mut vrs = std::collections::HashSet::new();
    for v in &md.vars {
        let a = &v.attrs;
        let name = &a["name"];
        assert!(vrs.insert(a["valueReference"].clone()), "{name}: duplicate vr");
        let variability = a.get("variability").unwrap_or_else(|| panic!("{name}: no variability"));
        let causality = a["causality"].as_str();
        if v.ty != "Real" {
            assert_ne!(variability, "continuous", "{name}");
        }
        if matches!(causality, "parameter") {
            assert!(matches!(variability.as_str(), "fixed" | "tunable"), "{name}");
        }
        if causality == "input" || causality == "independent" {
            assert!(!a.contains_key("initial"), "{name}: {causality} with initial");
        }
        let initial = a.get("initial").map(String::as_str);
        let start = v.ty_attrs.contains_key("start");
        let calculated = initial == Some("calculated")
            || (initial.is_none()
                && matches!(causality, "output" | "local" | "calculatedParameter")
                && variability != "constant");
        if causality == "input" || causality == "parameter" || matches!(initial, Some("exact" | "approx")) {
            assert!(start, "{name}: start missing");
        }
        if calculated || causality == "independent" {
            assert!(!start, "{name}: start present");
        }
        if let Some(u) = v.ty_attrs.get("unit") {
            assert!(md.units.contains(u), "{name}: unit {u} not declared");
        }
    }

    // Outputs: every output, 1-based, nothing else.
    let expected_outputs: Vec<String> = md
        .vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.attrs["causality"] == "output")
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    let outputs: Vec<String> = md.outputs.iter().map(|u| u["index"].clone()).collect();
    assert_eq!(outputs, expected_outputs);

    // Derivatives: v (of x) and a (of v), in this order, each with its `derivative` attribute.
    let index_of = |n: &str| md.vars.iter().position(|v| v.attrs["name"] == n).unwrap() + 1;
    let derivatives: Vec<usize> = md.derivatives.iter().map(|u| u["index"].parse().unwrap()).collect();
    assert_eq!(derivatives, [index_of("v"), index_of("a")]);
    assert_eq!(md.vars[index_of("v") - 1].ty_attrs["derivative"], index_of("x").to_string());
    assert_eq!(md.vars[index_of("a") - 1].ty_attrs["derivative"], index_of("v").to_string());
    assert_eq!(md.vars.iter().filter(|v| v.ty_attrs.contains_key("derivative")).count(), 2);
    // The model's time is a continuous local (see fmu_pack::model_description).
    let time = &md.vars[index_of("time") - 1].attrs;
    assert_eq!((time["causality"].as_str(), time["variability"].as_str()), ("local", "continuous"));
    assert!(!time.contains_key("initial"));

    // InitialUnknowns: outputs with initial approx/calculated, and calculated parameters; sorted.
    let expected_initial: Vec<usize> = md
        .vars
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            let c = v.attrs["causality"].as_str();
            let init = v.attrs.get("initial").map(String::as_str);
            (c == "output" && v.attrs["variability"] != "constant" && init != Some("exact"))
                || c == "calculatedParameter"
        })
        .map(|(i, _)| i + 1)
        .collect();
    let initial: Vec<usize> = md.initial_unknowns.iter().map(|u| u["index"].parse().unwrap()).collect();
    assert_eq!(initial, expected_initial);
    assert!(initial.windows(2).all(|w| w[0] < w[1]), "sorted, no duplicates");

    // Dependencies: x on the state x, v on the state v, steps and bounces on nothing, a on F
    // and both states (in Derivatives too); at initialization on the parameters (and a on F).
    let deps_in = |list: &[HashMap<String, String>], n: &str| {
        list.iter().find(|u| u["index"] == index_of(n).to_string()).unwrap().get("dependencies").cloned()
    };
    let deps_of = |n: &str| deps_in(&md.outputs, n);
    let joined = |names: &[&str]| names.iter().map(|n| index_of(n).to_string()).collect::<Vec<_>>().join(" ");
    assert_eq!(deps_of("x"), Some(joined(&["x"])));
    assert_eq!(deps_of("v"), Some(joined(&["v"])));
    assert_eq!(deps_of("steps").as_deref(), Some(""));
    assert_eq!(deps_of("bounces").as_deref(), Some(""));
    assert_eq!(deps_of("a"), Some(joined(&["F", "x", "v"])));
    assert_eq!(deps_in(&md.derivatives, "v"), deps_of("v"));
    assert_eq!(deps_in(&md.derivatives, "a"), deps_of("a"));
    let parameters: Vec<&str> =
        md.vars.iter().filter(|v| v.attrs["causality"] == "parameter").map(|v| v.attrs["name"].as_str()).collect();
    assert_eq!(deps_in(&md.initial_unknowns, "x"), Some(joined(&parameters)));
    let mut f_and_parameters = parameters.clone();
    f_and_parameters.push("F");
    f_and_parameters.sort_by_key(|n| index_of(n));
    assert_eq!(deps_in(&md.initial_unknowns, "a"), Some(joined(&f_and_parameters)));
    for u in md.outputs.iter().chain(&md.initial_unknowns).chain(&md.derivatives) {
        for d in u.get("dependencies").into_iter().flat_map(|d| d.split_whitespace()) {
            let i: usize = d.parse().unwrap();
            assert!(i >= 1 && i <= md.vars.len());
        }
    }
}
