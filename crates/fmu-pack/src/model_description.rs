//! Generates `modelDescription.xml` (FMI 2.0) from a model's [`FmiModel`] metadata and
//! variable table, with quick-xml: `<CoSimulation>` for every model, and `<ModelExchange>`
//! before it (with `numberOfEventIndicators`, the `derivative` attributes and
//! `<Derivatives>`) for a model whose [`FmiModel::MODEL_EXCHANGE`] is `Some`.
//!
//! `ModelStructure` (checklist 8, 9; FMI 2.0.5 section 2.2.8):
//! - `Outputs`: every variable with causality output, in table order, by 1-based index,
//!   with `dependencies` as the 1-based indices of the declared knowns (inputs, and for
//!   Model Exchange the continuous states; `dependencies=""` when the table says
//!   `Some(vec![])`, no attribute when `None`).
//! - `Derivatives`: every variable with a `derivative` attribute, in table order (the order
//!   of the state vector), with the declared dependencies of an output, none otherwise.
//! - `InitialUnknowns`: exactly the outputs whose effective `initial` is approx or
//!   calculated, the calculated parameters, and the continuous states and their
//!   derivatives whose initial is approx or calculated, sorted, without duplicates. An
//!   output with declared dependencies depends at initialization on its declared inputs
//!   and on the parameters (the knowns of Initialization Mode; the states are unknowns
//!   there); otherwise no attribute is written.
//!
//! The independent variable (`causality="independent"` in the table, the model's time) is
//! written as `causality="local"`: the FMI Library up to 2.0.3 (libcosim, OMSimulator, the
//! FMU Compliance Checker) gives the independent variable no default `initial` and so
//! demands a `start` attribute the standard forbids for it ("Start attribute is required
//! for this causality, variability and initial combination", modelon-community/fmi-library
//! issue 21, fixed in its pull request 129), while fmpy's validation refuses the `start`
//! and any `initial` on it. A continuous local without `initial` (calculated) is read the
//! same by every importer: not settable, its value the model's time; the name and value
//! reference stay, and time is the implicit independent variable (FMI 2.0.5 section 2.2.7:
//! "If no variable is defined as independent, it is implicitly present with name = time
//! and unit = s").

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

/// The `<Unknown>` lists of `<ModelStructure>`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelStructure {
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
}

/// The `<ModelStructure>` lists of a table (see the module documentation).
pub fn model_structure(vars: &[Variable]) -> ModelStructure {
    let index_of = |vr: u32| vars.iter().position(|v| v.value_reference == vr).map(|i| i + 1);
    let sorted = |mut ix: Vec<usize>| {
        ix.sort_unstable();
        ix.dedup();
        ix
    };
    let deps_of = |v: &Variable| -> Option<Vec<usize>> {
        v.dependencies.as_ref().map(|d| sorted(d.iter().filter_map(|&vr| index_of(vr)).collect()))
    };
    let is_input = |vr: u32| vars.iter().any(|w| w.value_reference == vr && w.causality == Causality::Input);
    let parameters: Vec<usize> =
        vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Parameter).map(|(i, _)| i + 1).collect();
    let calculated = |v: &Variable| matches!(v.effective_initial(), Some(Initial::Approx | Initial::Calculated));
    let mut ms = ModelStructure::default();
    for (i, v) in vars.iter().enumerate() {
        match v.causality {
            Causality::Output => {
                ms.outputs.push((i + 1, deps_of(v)));
                if calculated(v) {
                    let d = v.dependencies.as_ref().map(|d| {
                        let inputs = d.iter().filter(|&&vr| is_input(vr)).filter_map(|&vr| index_of(vr));
                        sorted(inputs.chain(parameters.iter().copied()).collect())
                    });
                    ms.initial_unknowns.push((i + 1, d));
                }
            }
            Causality::CalculatedParameter => ms.initial_unknowns.push((i + 1, None)),
            _ => {}
        }
        if let Some(state) = v.derivative {
            ms.derivatives.push((i + 1, deps_of(v)));
            // The state and its derivative are initial unknowns when calculated (the
            // outputs among them are listed already).
            for (k, w) in [(index_of(state), vars.iter().find(|w| w.value_reference == state)), (Some(i + 1), Some(v))]
            {
                if let (Some(k), Some(w)) = (k, w) {
                    if calculated(w)
                        && w.causality != Causality::Output
                        && !ms.initial_unknowns.iter().any(|u| u.0 == k)
                    {
                        ms.initial_unknowns.push((k, None));
                    }
                }
            }
        }
    }
    ms.initial_unknowns.sort_by_key(|(i, _)| *i);
    ms
}

/// The `causality` attribute written for a variable: its own, but `local` for the
/// independent variable (see the module documentation).
pub fn xml_causality(v: &Variable) -> &'static str {
    match v.causality {
        Causality::Independent => Causality::Local.name(),
        c => c.name(),
    }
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

    let me = M::MODEL_EXCHANGE;
    let n_events = me.map_or(0, |i| i.event_indicators).to_string();
    let root = BytesStart::new("fmiModelDescription").with_attributes([
        ("fmiVersion", "2.0"),
        ("modelName", M::MODEL_NAME),
        ("guid", M::GUID),
        ("description", M::DESCRIPTION),
        ("generationTool", M::GENERATION_TOOL),
        ("variableNamingConvention", "structured"),
        ("numberOfEventIndicators", n_events.as_str()),
    ]);
    w.write_event(Event::Start(root))?;

    if let Some(info) = me {
        w.write_event(Event::Empty(BytesStart::new("ModelExchange").with_attributes([
            ("modelIdentifier", M::MODEL_IDENTIFIER),
            ("completedIntegratorStepNotNeeded", if info.completed_integrator_step_needed { "false" } else { "true" }),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("canNotUseMemoryManagementFunctions", "true"),
        ])))?;
    }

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
        sv.push_attribute(("causality", xml_causality(v)));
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
        if let Some(state) = v.derivative {
            let ix = vars.iter().position(|w| w.value_reference == state).map_or(0, |i| i + 1);
            ty.push_attribute(("derivative", ix.to_string().as_str()));
        }
        if let Some(s) = &start {
            ty.push_attribute(("start", s.as_str()));
        }
        w.write_event(Event::Empty(ty))?;
        w.write_event(Event::End(BytesEnd::new("ScalarVariable")))?;
    }
    w.write_event(Event::End(BytesEnd::new("ModelVariables")))?;

    let ms = model_structure(&vars);
    w.write_event(Event::Start(BytesStart::new("ModelStructure")))?;
    for (tag, list) in
        [("Outputs", &ms.outputs), ("Derivatives", &ms.derivatives), ("InitialUnknowns", &ms.initial_unknowns)]
    {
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
        let ms = model_structure(&vars);
        assert_eq!(ms.outputs, vec![(4, Some(vec![2])), (5, Some(vec![])), (6, Some(vec![])), (8, None)]);
        assert_eq!(ms.initial_unknowns, vec![(4, Some(vec![2, 3])), (5, Some(vec![3])), (7, None), (8, None)]);
        assert!(ms.derivatives.is_empty());
    }

    #[test]
    fn structure_lists_of_model_exchange() {
        // States s1 (an output) and s2 (a local), derivatives ds1 (output) and ds2 (local).
        let vars = vec![
            Variable::real("time", 0).independent(),
            Variable::real("u", 1).input().start_real(0.0),
            Variable::real("p", 2).parameter().start_real(1.0),
            Variable::real("s1", 3).output(&[3]),
            Variable::real("s2", 4).local(),
            Variable::real("ds1", 5).output(&[1, 4]).derivative_of(3),
            Variable::real("ds2", 6).derivative_of(4),
        ];
        validate_variables(&vars).unwrap();
        let ms = model_structure(&vars);
        assert_eq!(ms.outputs, vec![(4, Some(vec![4])), (6, Some(vec![2, 5]))]);
        assert_eq!(ms.derivatives, vec![(6, Some(vec![2, 5])), (7, None)]);
        // s1 at initialization: the parameters only; ds1: u and the parameters; s2, ds2: all.
        assert_eq!(ms.initial_unknowns, vec![(4, Some(vec![3])), (5, None), (6, Some(vec![2, 3])), (7, None)]);
        assert_eq!(xml_causality(&vars[0]), "local");
        assert_eq!(xml_causality(&vars[1]), "input");
    }
}
