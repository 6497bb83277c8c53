//! The SSP package `LauncherSystem.ssp` (System Structure and Parameterization 1.0):
//! `SystemStructure.ssd` with the two FMUs as components and every plant-controller
//! connection (by equal names), the default experiment, and one SSV parameter set per
//! component (`resources/<Id>.ssv`, bound on the component) with the reference mission's
//! main parameters. The FMUs themselves go to `resources/<Id>.fmu` (added by `fmu-pack`).
//!
//! Written for the readers actually used (besides the SSP 1.0 schemas, which the Python
//! tests validate against):
//! - libcosim (`CosimExecution.from_ssp_file`) reads the literal prefixes `ssd:`, `ssc:`,
//!   `ssv:`, wants a type child (`ssc:Real` ...) in every connector, reads parameter
//!   bindings on components only (a `source` relative to the SSD, names relative to the
//!   component) and takes its step size from the OSP annotation of `ssd:DefaultExperiment`;
//! - fmpy (`fmpy.ssp.simulate_ssp`) needs a connection for every input connector.
//!
//! Connectors: every output of both FMUs (connected or not, so a master can observe or
//! connect them), every connected input, and the bound parameters (kind `parameter`).

use std::io::Cursor;

use crate::model_description::{fmt_real, XmlError};
use fmi2_export::{Causality, FmiModel, Start, VarKind, Variable};
use launcher_models::attitude_controller::AttitudeControllerFmu;
use launcher_models::launcher_plant::LauncherPlantFmu;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// The Open Simulation Platform's annotation namespace (libcosim's step size).
pub const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// Name of the SSP archive (below the output directory) and of its system.
pub const SYSTEM_NAME: &str = "LauncherSystem";
/// Name of the parameter set in both SSV files.
pub const PARAMETER_SET_NAME: &str = "ReferenceMission";
/// Default experiment of the system: the end of mission is near 673 s.
pub const START_TIME: f64 = 0.0;
pub const STOP_TIME: f64 = 700.0;
/// The communication step the SSP asks for (`baseStepSize`, the OSP annotation): 10 ms, since
/// the SSP runners it is made for step Jacobi (libcosim's fixed-step algorithm, fmpy's
/// `simulate_ssp`), where the controller's command is one step late; the main job's
/// Gauss-Seidel coupling flies at 20 ms (`microlauncher::mission::REFERENCE_STEP_S`).
pub const STEP_SIZE: f64 = 0.01;

/// One connection `start.connector -> end.connector`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Connection {
    pub start_element: &'static str,
    pub start_connector: String,
    pub end_element: &'static str,
    pub end_connector: String,
}

/// One component of the system: its name, its variables, and the parameter prefixes bound
/// in its SSV file.
struct Component {
    name: &'static str,
    vars: Vec<Variable>,
    bound_prefixes: &'static [&'static str],
}

fn components() -> [Component; 2] {
    [
        Component {
            name: LauncherPlantFmu::MODEL_IDENTIFIER,
            vars: LauncherPlantFmu::variables(),
            bound_prefixes: &["initial."],
        },
        Component {
            name: AttitudeControllerFmu::MODEL_IDENTIFIER,
            vars: AttitudeControllerFmu::variables(),
            bound_prefixes: &["guidance.", "control."],
        },
    ]
}

/// Every input of one component fed by the output of the same name of the other (both
/// directions, plant -> controller first), in variable-table order.
pub fn connections() -> Vec<Connection> {
    let comps = components();
    let mut out = Vec::new();
    for (src, dst) in [(&comps[0], &comps[1]), (&comps[1], &comps[0])] {
        for i in dst.vars.iter().filter(|v| v.causality == Causality::Input) {
            if src.vars.iter().any(|o| o.causality == Causality::Output && o.name == i.name && o.kind == i.kind) {
                out.push(Connection {
                    start_element: src.name,
                    start_connector: i.name.to_string(),
                    end_element: dst.name,
                    end_connector: i.name.to_string(),
                });
            }
        }
    }
    out
}

/// The parameters of `c` written to its SSV file: the Real and Integer parameters whose
/// names start with one of the bound prefixes, with their start values.
fn bound_parameters(c: &Component) -> Vec<&Variable> {
    c.vars
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .filter(|v| c.bound_prefixes.iter().any(|p| v.name.starts_with(p)))
        .filter(|v| matches!(v.start, Start::Real(_) | Start::Integer(_)))
        .collect()
}

type W = Writer<Cursor<Vec<u8>>>;

fn start(w: &mut W, e: BytesStart) -> Result<(), XmlError> {
    Ok(w.write_event(Event::Start(e))?)
}
fn end(w: &mut W, name: &str) -> Result<(), XmlError> {
    Ok(w.write_event(Event::End(BytesEnd::new(name)))?)
}
fn empty(w: &mut W, e: BytesStart) -> Result<(), XmlError> {
    Ok(w.write_event(Event::Empty(e))?)
}

fn type_element(kind: VarKind, prefix: &str) -> BytesStart<'static> {
    let t = match kind {
        VarKind::Real => "Real",
        VarKind::Integer => "Integer",
        VarKind::Boolean => "Boolean",
        VarKind::String => "String",
    };
    BytesStart::new(format!("{prefix}:{t}"))
}

fn finish(w: W) -> Result<String, XmlError> {
    let mut s = String::from_utf8(w.into_inner().into_inner())?;
    s.push('\n');
    Ok(s)
}

/// `SystemStructure.ssd`.
pub fn system_structure() -> Result<String, XmlError> {
    let comps = components();
    let conns = connections();
    let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    start(
        &mut w,
        BytesStart::new("ssd:SystemStructureDescription").with_attributes([
            ("xmlns:ssd", NS_SSD),
            ("xmlns:ssc", NS_SSC),
            ("xmlns:ssv", NS_SSV),
            ("xmlns:osp", NS_OSP),
            ("version", "1.0"),
            ("name", SYSTEM_NAME),
            ("description", "The micro-launcher: the LauncherPlant and AttitudeController FMUs coupled by equal variable names, with the reference mission's parameters"),
            ("generationTool", concat!("fmu-pack ", env!("CARGO_PKG_VERSION"), " (microlauncher)")),
        ]),
    )?;
    start(
        &mut w,
        BytesStart::new("ssd:System").with_attributes([
            ("name", SYSTEM_NAME),
            ("description", "Plant and controller in a closed loop; every controller output is held from the last sample, so the loop has no algebraic part"),
        ]),
    )?;
    start(&mut w, BytesStart::new("ssd:Elements"))?;
    for c in &comps {
        let source = format!("resources/{}.fmu", c.name);
        start(
            &mut w,
            BytesStart::new("ssd:Component").with_attributes([
                ("name", c.name),
                ("type", "application/x-fmu-sharedlibrary"),
                ("source", source.as_str()),
                ("implementation", "CoSimulation"),
            ]),
        )?;
        start(&mut w, BytesStart::new("ssd:Connectors"))?;
        let bound = bound_parameters(c);
        for v in &c.vars {
            let kind = match v.causality {
                Causality::Output => "output",
                Causality::Input if conns.iter().any(|k| k.end_element == c.name && k.end_connector == v.name) => {
                    "input"
                }
                Causality::Parameter if bound.iter().any(|b| b.name == v.name) => "parameter",
                _ => continue,
            };
            start(
                &mut w,
                BytesStart::new("ssd:Connector").with_attributes([("name", v.name.as_ref()), ("kind", kind)]),
            )?;
            empty(&mut w, type_element(v.kind, "ssc"))?;
            end(&mut w, "ssd:Connector")?;
        }
        end(&mut w, "ssd:Connectors")?;
        start(&mut w, BytesStart::new("ssd:ParameterBindings"))?;
        let ssv = format!("resources/{}.ssv", c.name);
        empty(
            &mut w,
            BytesStart::new("ssd:ParameterBinding")
                .with_attributes([("type", "application/x-ssp-parameter-set"), ("source", ssv.as_str())]),
        )?;
        end(&mut w, "ssd:ParameterBindings")?;
        end(&mut w, "ssd:Component")?;
    }
    end(&mut w, "ssd:Elements")?;
    start(&mut w, BytesStart::new("ssd:Connections"))?;
    for k in &conns {
        empty(
            &mut w,
            BytesStart::new("ssd:Connection").with_attributes([
                ("startElement", k.start_element),
                ("startConnector", k.start_connector.as_str()),
                ("endElement", k.end_element),
                ("endConnector", k.end_connector.as_str()),
            ]),
        )?;
    }
    end(&mut w, "ssd:Connections")?;
    end(&mut w, "ssd:System")?;

    let (t0, t1, h) = (fmt_real(START_TIME), fmt_real(STOP_TIME), fmt_real(STEP_SIZE));
    start(
        &mut w,
        BytesStart::new("ssd:DefaultExperiment")
            .with_attributes([("startTime", t0.as_str()), ("stopTime", t1.as_str())]),
    )?;
    start(&mut w, BytesStart::new("ssd:Annotations"))?;
    start(&mut w, BytesStart::new("ssc:Annotation").with_attributes([("type", "com.opensimulationplatform")]))?;
    start(&mut w, BytesStart::new("osp:Algorithm"))?;
    empty(&mut w, BytesStart::new("osp:FixedStepAlgorithm").with_attributes([("baseStepSize", h.as_str())]))?;
    end(&mut w, "osp:Algorithm")?;
    end(&mut w, "ssc:Annotation")?;
    end(&mut w, "ssd:Annotations")?;
    end(&mut w, "ssd:DefaultExperiment")?;
    end(&mut w, "ssd:SystemStructureDescription")?;
    finish(w)
}

/// The SSV files: (archive name, contents), one per component.
pub fn parameter_sets() -> Result<Vec<(String, String)>, XmlError> {
    let mut out = Vec::new();
    for c in &components() {
        let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        let description = format!(
            "The reference mission's {} parameters of {} (the FMU's start values): edit them here to tune the mission",
            c.bound_prefixes.iter().map(|p| format!("{p}*")).collect::<Vec<_>>().join(", "),
            c.name
        );
        start(
            &mut w,
            BytesStart::new("ssv:ParameterSet").with_attributes([
                ("xmlns:ssv", NS_SSV),
                ("xmlns:ssc", NS_SSC),
                ("version", "1.0"),
                ("name", PARAMETER_SET_NAME),
                ("description", description.as_str()),
            ]),
        )?;
        start(&mut w, BytesStart::new("ssv:Parameters"))?;
        for v in bound_parameters(c) {
            let mut p = BytesStart::new("ssv:Parameter");
            p.push_attribute(("name", v.name.as_ref()));
            if !v.description.is_empty() {
                p.push_attribute(("description", v.description.as_ref()));
            }
            start(&mut w, p)?;
            let value = match &v.start {
                Start::Real(x) => fmt_real(*x),
                Start::Integer(i) => i.to_string(),
                _ => unreachable!("bound_parameters keeps Real and Integer only"),
            };
            empty(&mut w, type_element(v.kind, "ssv").with_attributes([("value", value.as_str())]))?;
            end(&mut w, "ssv:Parameter")?;
        }
        end(&mut w, "ssv:Parameters")?;
        end(&mut w, "ssv:ParameterSet")?;
        out.push((format!("resources/{}.ssv", c.name), finish(w)?));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_input_is_connected_once() {
        let conns = connections();
        for c in &components() {
            for v in c.vars.iter().filter(|v| v.causality == Causality::Input) {
                let n = conns.iter().filter(|k| k.end_element == c.name && k.end_connector == v.name).count();
                assert_eq!(n, 1, "{}.{}", c.name, v.name);
            }
        }
        assert!(conns.iter().any(|k| k.start_element == "AttitudeController" && k.end_connector == "engine.cutoff"));
    }

    #[test]
    fn parameter_sets_hold_the_main_parameters() {
        let sets = parameter_sets().unwrap();
        assert_eq!(sets.len(), 2);
        assert!(sets[0].1.contains("name=\"initial.azimuth\""));
        assert!(sets[1].1.contains("name=\"guidance.k3\""));
        assert!(sets[1].1.contains("name=\"control.stage_gain_scale[2]\""));
        let ssd = system_structure().unwrap();
        assert!(ssd.contains("source=\"resources/LauncherPlant.ssv\""));
        assert!(ssd.contains("stopTime=\"700\""));
    }
}
