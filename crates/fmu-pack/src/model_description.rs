//! Generates `modelDescription.xml` (FMI 2.0, Co-Simulation only) from a model's
//! [`FmiModel`] metadata and variable table, with quick-xml.
//!
//! `ModelStructure` (checklist 8, 9):
//! - `Outputs`: every variable with causality output, in table order, by 1-based index,
//!   with `dependencies` as the 1-based indices of the declared input value references
//!   (`dependencies=""` when the table says `Some(vec![])`, no attribute when `None`).
//! - `InitialUnknowns`: exactly the outputs whose effective `initial` is approx or
//!   calculated, and the calculated parameters, sorted, without duplicates. An output with
//!   declared dependencies depends at initialization on those inputs and on the parameters
//!   (the knowns of Initialization Mode); otherwise no attribute is written.

use std::io::Cursor;

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

use fmi2_export::logging::STANDARD_CATEGORIES;
use fmi2_export::model::FmiModel;
use fmi2_export::variables::{
    base_unit, unit_factor, validate_variables, Causality, Initial, Start, VarKind, Variability, Variable,
};

/// Formats a real for XML (`xs:double`), round-trip exact.
pub fn fmt_real(x: f64) -> String {
    if x == 0.0 || (1e-5..1e15).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

fn variability_str(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial_str(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

fn join(ix: &[usize]) -> String {
    ix.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" ")
}

/// One `<Unknown>`: 1-based index, and dependencies as 1-based indices (None: no attribute).
pub type Unknown = (usize, Option<Vec<usize>>);

/// The `<Unknown>` lists `(Outputs, InitialUnknowns)`.
pub fn model_structure(vars: &[Variable]) -> (Vec<Unknown>, Vec<Unknown>) {
    let index_of = |vr: u32| vars.iter().position(|v| v.value_reference == vr).map(|i| i + 1);
    let deps_of = |v: &Variable| -> Option<Vec<usize>> {
        v.dependencies.as_ref().map(|d| {
            let mut ix: Vec<usize> = d.iter().filter_map(|&vr| index_of(vr)).collect();
            ix.sort_unstable();
            ix.dedup();
            ix
        })
    };
    let parameters: Vec<usize> =
        vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Parameter).map(|(i, _)| i + 1).collect();
    let mut outputs = Vec::new();
    let mut initial = Vec::new();
    for (i, v) in vars.iter().enumerate() {
        match v.causality {
            Causality::Output => {
                outputs.push((i + 1, deps_of(v)));
                if matches!(v.effective_initial(), Some(Initial::Approx | Initial::Calculated)) {
                    let d = deps_of(v).map(|mut d| {
                        d.extend(&parameters);
                        d.sort_unstable();
                        d.dedup();
                        d
                    });
                    initial.push((i + 1, d));
                }
            }
            Causality::CalculatedParameter => initial.push((i + 1, None)),
            _ => {}
        }
    }
    initial.sort_by_key(|(i, _)| *i);
    (outputs, initial)
}

/// Why an XML document could not be written.
#[derive(Debug, thiserror::Error)]
pub enum XmlError {
    #[error("XML writer: {0}")]
    Io(#[from] std::io::Error),
    #[error("XML writer: {0}")]
    Utf8(#[from] std::string::FromUtf8Error),
    /// The model's variable table breaks an FMI rule (each problem names the variable).
    #[error("{0}")]
    Table(#[from] fmi2_export::variables::TableError),
    #[error("unit {0} undeclared")]
    UndeclaredUnit(String),
}

/// Writes `modelDescription.xml` for `M`. Fails if the variable table is illegal.
pub fn try_write_model_description<M: FmiModel>() -> Result<String, XmlError> {
    let vars = M::variables();
    validate_variables(&vars)?;
    let exp = M::default_experiment();
    let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;

    let n_events = "0";
    let root = BytesStart::new("fmiModelDescription").with_attributes([
        ("fmiVersion", "2.0"),
        ("modelName", M::MODEL_NAME),
        ("guid", M::GUID),
        ("description", M::DESCRIPTION),
        ("generationTool", M::GENERATION_TOOL),
        ("variableNamingConvention", "structured"),
        ("numberOfEventIndicators", n_events),
    ]);
    w.write_event(Event::Start(root))?;

    w.write_event(Event::Empty(BytesStart::new("CoSimulation").with_attributes([
        ("modelIdentifier", M::MODEL_IDENTIFIER),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canNotUseMemoryManagementFunctions", "true"),
    ])))?;

    // Units actually used, in first-use order.
    let mut units: Vec<&str> = Vec::new();
    for u in vars.iter().filter_map(|v| v.unit) {
        if !units.contains(&u) {
            units.push(u);
        }
    }
    if !units.is_empty() {
        w.write_event(Event::Start(BytesStart::new("UnitDefinitions")))?;
        for u in &units {
            let b = base_unit(u).ok_or_else(|| XmlError::UndeclaredUnit(u.to_string()))?;
            w.write_event(Event::Start(BytesStart::new("Unit").with_attributes([("name", *u)])))?;
            let mut bu = BytesStart::new("BaseUnit");
            let exps = [
                ("kg", b.kg),
                ("m", b.m),
                ("s", b.s),
                ("A", b.a),
                ("K", b.k),
                ("mol", b.mol),
                ("cd", b.cd),
                ("rad", b.rad),
            ];
            for (name, e) in exps {
                if e != 0 {
                    bu.push_attribute((name, e.to_string().as_str()));
                }
            }
            let f = unit_factor(u);
            if f != 1.0 {
                bu.push_attribute(("factor", fmt_real(f).as_str()));
            }
            w.write_event(Event::Empty(bu))?;
            w.write_event(Event::End(BytesEnd::new("Unit")))?;
        }
        w.write_event(Event::End(BytesEnd::new("UnitDefinitions")))?;
    }

    w.write_event(Event::Start(BytesStart::new("LogCategories")))?;
    for (name, desc) in STANDARD_CATEGORIES.iter().chain(M::log_categories()) {
        w.write_event(Event::Empty(
            BytesStart::new("Category").with_attributes([("name", *name), ("description", *desc)]),
        ))?;
    }
    w.write_event(Event::End(BytesEnd::new("LogCategories")))?;

    let mut de = BytesStart::new("DefaultExperiment");
    de.push_attribute(("startTime", fmt_real(exp.start_time).as_str()));
    de.push_attribute(("stopTime", fmt_real(exp.stop_time).as_str()));
    if let Some(t) = exp.tolerance {
        de.push_attribute(("tolerance", fmt_real(t).as_str()));
    }
    de.push_attribute(("stepSize", fmt_real(exp.step_size).as_str()));
    w.write_event(Event::Empty(de))?;

    w.write_event(Event::Start(BytesStart::new("ModelVariables")))?;
    for (i, v) in vars.iter().enumerate() {
        w.write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(" index {} ", i + 1))))?;
        let mut sv = BytesStart::new("ScalarVariable");
        sv.push_attribute(("name", v.name.as_ref()));
        sv.push_attribute(("valueReference", v.value_reference.to_string().as_str()));
        if !v.description.is_empty() {
            sv.push_attribute(("description", v.description.as_ref()));
        }
        sv.push_attribute(("causality", v.causality.name()));
        sv.push_attribute(("variability", variability_str(v.variability)));
        if let Some(init) = v.initial {
            sv.push_attribute(("initial", initial_str(init)));
        }
        w.write_event(Event::Start(sv))?;
        let (tag, start) = match (&v.kind, &v.start) {
            (VarKind::Real, Start::Real(x)) => ("Real", Some(fmt_real(*x))),
            (VarKind::Integer, Start::Integer(x)) => ("Integer", Some(x.to_string())),
            (VarKind::Boolean, Start::Boolean(x)) => ("Boolean", Some(x.to_string())),
            (VarKind::String, Start::String(x)) => ("String", Some(x.to_string())),
            (VarKind::Real, _) => ("Real", None),
            (VarKind::Integer, _) => ("Integer", None),
            (VarKind::Boolean, _) => ("Boolean", None),
            (VarKind::String, _) => ("String", None),
        };
        let mut ty = BytesStart::new(tag);
        if let Some(u) = v.unit {
            ty.push_attribute(("unit", u));
        }
        let bound = |x: f64| if v.kind == VarKind::Integer { format!("{}", x as i64) } else { fmt_real(x) };
        if let Some(lo) = v.min {
            ty.push_attribute(("min", bound(lo).as_str()));
        }
        if let Some(hi) = v.max {
            ty.push_attribute(("max", bound(hi).as_str()));
        }
        if let Some(s) = &start {
            ty.push_attribute(("start", s.as_str()));
        }
        w.write_event(Event::Empty(ty))?;
        w.write_event(Event::End(BytesEnd::new("ScalarVariable")))?;
    }
    w.write_event(Event::End(BytesEnd::new("ModelVariables")))?;

    let (outputs, initial) = model_structure(&vars);
    w.write_event(Event::Start(BytesStart::new("ModelStructure")))?;
    for (tag, list) in [("Outputs", &outputs), ("InitialUnknowns", &initial)] {
        if list.is_empty() {
            continue;
        }
        w.write_event(Event::Start(BytesStart::new(tag)))?;
        for (ix, deps) in list {
            let mut u = BytesStart::new("Unknown");
            u.push_attribute(("index", ix.to_string().as_str()));
            if let Some(d) = deps {
                u.push_attribute(("dependencies", join(d).as_str()));
            }
            w.write_event(Event::Empty(u))?;
        }
        w.write_event(Event::End(BytesEnd::new(tag)))?;
    }
    w.write_event(Event::End(BytesEnd::new("ModelStructure")))?;
    w.write_event(Event::End(BytesEnd::new("fmiModelDescription")))?;

    let mut s = String::from_utf8(w.into_inner().into_inner())?;
    s.push('\n');
    Ok(s)
}

/// Writes `modelDescription.xml` for `M` (for the FMU packer).
///
/// # Panics
/// If the model's variable table is illegal (a programming error caught by the tests).
pub fn write_model_description<M: FmiModel>() -> String {
    match try_write_model_description::<M>() {
        Ok(s) => s,
        Err(e) => panic!("modelDescription.xml of {}: {e}", M::MODEL_NAME),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_round_trip() {
        for x in [0.0, 1.0, -2.5, 1e-7, 6.02214076e23, 0.1, 1e300, -1e-300, 123456.789] {
            let s = fmt_real(x);
            assert_eq!(s.parse::<f64>().unwrap(), x, "{s}");
        }
        assert_eq!(fmt_real(2.0), "2");
    }

    #[test]
    fn structure_lists() {
        let vars = vec![
            Variable::real("time", 0).independent(),
            Variable::real("u", 1).input().start_real(0.0),
            Variable::real("p", 2).parameter().start_real(1.0),
            Variable::real("y1", 3).output(&[1]),
            Variable::real("y2", 4).output(&[]),
            Variable::real("y3", 5).output(&[]).initial(Initial::Exact).start_real(0.0),
            Variable::real("q", 6).calculated_parameter(),
            Variable::real("y4", 7).output_depending_on_all(),
        ];
        let (o, i) = model_structure(&vars);
        assert_eq!(o, vec![(4, Some(vec![2])), (5, Some(vec![])), (6, Some(vec![])), (8, None)]);
        assert_eq!(i, vec![(4, Some(vec![2, 3])), (5, Some(vec![3])), (7, None), (8, None)]);
    }
}
