//! Generates the FMI 3.0 `modelDescription.xml` (Co-Simulation, and Model Exchange where
//! declared) from a model's FMI 3.0
//! variable table ([`fmi3_export::view::build`] over its FMI 2.0 table and its
//! [`Fmi3Model`] declarations), with quick-xml, and the FMI 3.0 FMU's documentation page.
//!
//! Differences from the FMI 2.0 writer ([`crate::model_description`]):
//! - `instantiationToken` (the GUID), the variable elements by type (`<Float64>`, `<Int32>`,
//!   `<UInt64>`, `<Boolean>`, `<String>` with a `<Start value>` child), arrays with their
//!   `<Dimension>`s and start lists (row-major), structural parameters;
//! - `<ModelStructure>` by value reference: `<Output valueReference dependencies>` (the
//!   inputs' value references; `""` when the table declares none) and `<InitialUnknown>` for
//!   the same variables as in FMI 2.0 (outputs with initial approx/calculated, calculated
//!   parameters), without `dependencies` (depends on every known: conservative and legal);
//! - `<CoSimulation>` declares no Event Mode, no intermediate update, no early return;
//! - for a model whose [`fmi2_export::FmiModel::MODEL_EXCHANGE`] is `Some` (exported with
//!   `export_fmi3!(M, model_exchange)`): `<ModelExchange>` before it, the `derivative`
//!   attribute (the state's value reference) on each derivative variable,
//!   `<ContinuousStateDerivative>` for each (in table order, i.e. the state vector's order,
//!   with the table's dependencies), the states and derivatives with initial approx or
//!   calculated among the `<InitialUnknown>`s, and one `<EventIndicator>` for the
//!   event-indicator array the layer adds (`fmi3_export::view::with_event_indicators`: the
//!   FMI 2.0 table has no variable per indicator).

use std::io::Cursor;

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

use fmi2_export::logging::STANDARD_CATEGORIES;
use fmi2_export::variables::{base_unit, unit_factor, Initial, Variability};
use fmi3_export::view::{build_for, Backing, Causality3, Dim, Kind3, Start3, Var3};
use fmi3_export::Fmi3Model;

use crate::model_description::{fmt_real, XmlError};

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

/// The FMI 3.0 variable table of `M` (the same for the XML and the layer; with the
/// event-indicator array of a Model Exchange model).
pub fn variables3<M: Fmi3Model>() -> Result<Vec<Var3>, XmlError> {
    build_for::<M>()
        .map_err(|e| XmlError::Io(std::io::Error::other(format!("FMI 3.0 table of {}: {e}", M::MODEL_NAME))))
}

/// Whether the variable is an initial unknown (FMI 3.0 section 2.4.8: outputs and, for Model
/// Exchange, continuous-time states and their derivatives, each with initial approx or
/// calculated; calculated parameters).
fn initial_unknown(v: &Var3, vars: &[Var3]) -> bool {
    let calculated = matches!(v.fmi2.effective_initial(), Some(Initial::Approx | Initial::Calculated));
    let is_state = vars.iter().any(|w| w.fmi2.derivative == Some(v.value_reference));
    match v.causality {
        Causality3::Output => calculated,
        Causality3::CalculatedParameter => true,
        _ => calculated && (v.fmi2.derivative.is_some() || is_state),
    }
}

/// A `dependencies` attribute (sorted value references) on `e`, when the table gives them.
fn push_dependencies(e: &mut BytesStart, deps: &Option<Vec<u32>>) {
    if let Some(d) = deps {
        let mut d = d.clone();
        d.sort_unstable();
        d.dedup();
        let text = d.iter().map(|r| r.to_string()).collect::<Vec<_>>().join(" ");
        e.push_attribute(("dependencies", text.as_str()));
    }
}

/// Writes the FMI 3.0 `modelDescription.xml` of `M`.
pub fn try_write_model_description3<M: Fmi3Model>() -> Result<String, XmlError> {
    fmi2_export::variables::validate_variables(&M::variables())?;
    let vars = variables3::<M>()?;
    let exp = M::default_experiment();
    let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.write_event(Event::Start(BytesStart::new("fmiModelDescription").with_attributes([
        ("fmiVersion", "3.0"),
        ("modelName", M::MODEL_NAME),
        ("instantiationToken", M::GUID),
        ("description", M::DESCRIPTION),
        ("generationTool", M::GENERATION_TOOL),
        ("variableNamingConvention", "structured"),
    ])))?;
    if let Some(info) = M::MODEL_EXCHANGE {
        w.write_event(Event::Empty(BytesStart::new("ModelExchange").with_attributes([
            ("modelIdentifier", M::MODEL_IDENTIFIER),
            ("needsCompletedIntegratorStep", if info.completed_integrator_step_needed { "true" } else { "false" }),
            ("canGetAndSetFMUState", "true"),
            ("canSerializeFMUState", "true"),
        ])))?;
    }
    w.write_event(Event::Empty(BytesStart::new("CoSimulation").with_attributes([
        ("modelIdentifier", M::MODEL_IDENTIFIER),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        ("hasEventMode", "false"),
        ("providesIntermediateUpdate", "false"),
        ("canReturnEarlyAfterIntermediateUpdate", "false"),
    ])))?;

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
            for (name, e) in [
                ("kg", b.kg),
                ("m", b.m),
                ("s", b.s),
                ("A", b.a),
                ("K", b.k),
                ("mol", b.mol),
                ("cd", b.cd),
                ("rad", b.rad),
            ] {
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
    for v in &vars {
        let mut e = BytesStart::new(v.kind.name());
        e.push_attribute(("name", v.name.as_ref()));
        e.push_attribute(("valueReference", v.value_reference.to_string().as_str()));
        if !v.description.is_empty() {
            e.push_attribute(("description", v.description.as_ref()));
        }
        e.push_attribute(("causality", v.causality.name()));
        e.push_attribute(("variability", variability_str(v.variability)));
        if let Some(i) = v.initial {
            e.push_attribute(("initial", initial_str(i)));
        }
        if let Some(u) = v.unit {
            e.push_attribute(("unit", u));
        }
        if let (Some(state), Backing::Scalar) = (v.fmi2.derivative, &v.backing) {
            e.push_attribute(("derivative", state.to_string().as_str()));
        }
        let integer = matches!(v.kind, Kind3::Int32 | Kind3::UInt64);
        let bound = |x: f64| if integer { format!("{}", x as i64) } else { fmt_real(x) };
        if let Some(lo) = v.min {
            e.push_attribute(("min", bound(lo).as_str()));
        }
        if let Some(hi) = v.max {
            e.push_attribute(("max", bound(hi).as_str()));
        }
        let start = match &v.start {
            Start3::None | Start3::String(_) => None,
            Start3::Float64(x) => Some(x.iter().map(|x| fmt_real(*x)).collect::<Vec<_>>().join(" ")),
            Start3::Int32(i) => Some(i.to_string()),
            Start3::UInt64(n) => Some(n.to_string()),
            Start3::Boolean(b) => Some(b.to_string()),
        };
        if let Some(s) = &start {
            e.push_attribute(("start", s.as_str()));
        }
        let string_start = match &v.start {
            Start3::String(s) => Some(s),
            _ => None,
        };
        if v.dims.is_empty() && string_start.is_none() {
            w.write_event(Event::Empty(e))?;
            continue;
        }
        w.write_event(Event::Start(e))?;
        if let Some(s) = string_start {
            w.write_event(Event::Empty(BytesStart::new("Start").with_attributes([("value", s.as_ref())])))?;
        }
        for d in &v.dims {
            let mut de = BytesStart::new("Dimension");
            match d {
                Dim::Fixed(n) => de.push_attribute(("start", n.to_string().as_str())),
                Dim::Param(vr) => de.push_attribute(("valueReference", vr.to_string().as_str())),
            }
            w.write_event(Event::Empty(de))?;
        }
        w.write_event(Event::End(BytesEnd::new(v.kind.name())))?;
    }
    w.write_event(Event::End(BytesEnd::new("ModelVariables")))?;

    w.write_event(Event::Start(BytesStart::new("ModelStructure")))?;
    for v in vars.iter().filter(|v| v.causality == Causality3::Output) {
        let mut u = BytesStart::new("Output");
        u.push_attribute(("valueReference", v.value_reference.to_string().as_str()));
        push_dependencies(&mut u, &v.dependencies);
        w.write_event(Event::Empty(u))?;
    }
    if M::MODEL_EXCHANGE.is_some() {
        for v in vars.iter().filter(|v| v.fmi2.derivative.is_some() && v.backing == Backing::Scalar) {
            let mut u = BytesStart::new("ContinuousStateDerivative");
            u.push_attribute(("valueReference", v.value_reference.to_string().as_str()));
            push_dependencies(&mut u, &v.dependencies);
            w.write_event(Event::Empty(u))?;
        }
    }
    for v in vars.iter().filter(|v| initial_unknown(v, &vars)) {
        w.write_event(Event::Empty(
            BytesStart::new("InitialUnknown")
                .with_attributes([("valueReference", v.value_reference.to_string().as_str())]),
        ))?;
    }
    for v in vars.iter().filter(|v| matches!(v.backing, Backing::EventIndicators { .. })) {
        w.write_event(Event::Empty(
            BytesStart::new("EventIndicator")
                .with_attributes([("valueReference", v.value_reference.to_string().as_str())]),
        ))?;
    }
    w.write_event(Event::End(BytesEnd::new("ModelStructure")))?;
    w.write_event(Event::End(BytesEnd::new("fmiModelDescription")))?;
    let mut s = String::from_utf8(w.into_inner().into_inner())?;
    s.push('\n');
    Ok(s)
}

/// [`try_write_model_description3`] for the packer.
///
/// # Panics
/// If the model's tables are illegal (a programming error caught by the tests).
pub fn write_model_description3<M: Fmi3Model>() -> String {
    match try_write_model_description3::<M>() {
        Ok(s) => s,
        Err(e) => panic!("FMI 3.0 modelDescription.xml of {}: {e}", M::MODEL_NAME),
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// `documentation/index.html` of the FMI 3.0 FMU: what it is, how it differs from the FMI 2.0
/// one (arrays, structural parameters), and its variables.
pub fn documentation3<M: Fmi3Model>(summary: &str) -> String {
    let vars = variables3::<M>().unwrap_or_default();
    let exp = M::default_experiment();
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    h.push_str(&format!("<title>{} (FMI 3.0)</title>\n", esc(M::MODEL_NAME)));
    h.push_str("<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:2px 6px;text-align:left;vertical-align:top}th{background:#eee}</style>\n</head>\n<body>\n");
    h.push_str(&format!(
        "<h1>{} (FMI 3.0)</h1>\n<p>{}</p>\n<p>{}</p>\n",
        esc(M::MODEL_NAME),
        esc(M::DESCRIPTION),
        esc(summary)
    ));
    h.push_str(&format!(
        "<ul>\n<li>Standard: FMI 3.0, {} (no Event Mode in Co-Simulation, no clocks); platform <code>x86_64-linux</code></li>\n<li>modelIdentifier: <code>{}</code>, instantiationToken <code>{}</code></li>\n<li>Default experiment: start {} s, stop {} s, step {} s (the communication step both models were made for; the controller samples once per step)</li>\n<li>Tables are <code>Float64</code> arrays whose row count is a <code>UInt64</code> structural parameter, set in Configuration Mode (fmi3EnterConfigurationMode .. fmi3ExitConfigurationMode)</li>\n</ul>\n",
        if M::MODEL_EXCHANGE.is_some() {
            "Co-Simulation and Model Exchange (the event indicators as the array <code>event_indicators</code>)"
        } else {
            "Co-Simulation only"
        },
        esc(M::MODEL_IDENTIFIER),
        esc(M::GUID),
        exp.start_time,
        exp.stop_time,
        exp.step_size
    ));
    h.push_str("<table>\n<tr><th>name</th><th>valueReference</th><th>type</th><th>dimensions</th><th>causality</th><th>variability</th><th>unit</th><th>description</th></tr>\n");
    for v in &vars {
        let dims: Vec<String> = v
            .dims
            .iter()
            .map(|d| match d {
                Dim::Fixed(n) => n.to_string(),
                Dim::Param(r) => {
                    vars.iter().find(|x| x.value_reference == *r).map_or(r.to_string(), |x| x.name.to_string())
                }
            })
            .collect();
        h.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&v.name),
            v.value_reference,
            v.kind.name(),
            esc(&dims.join(" x ")),
            v.causality.name(),
            variability_str(v.variability),
            esc(v.unit.unwrap_or("")),
            esc(&v.description)
        ));
    }
    h.push_str("</table>\n</body>\n</html>\n");
    h
}
