//! FMI 3.0 Co-Simulation for the runner: the FMI 3.0 `modelDescription.xml` read into the
//! same [`ModelDescription`] as FMI 2.0's, and [`Fmi3`], the [`Api`] that drives an
//! instance through the `fmi3` functions of `binaries/x86_64-linux/<modelIdentifier>.so`.
//!
//! # The model description
//!
//! `fmiModelDescription fmiVersion="3.0"` with `instantiationToken` (kept as the GUID),
//! `<CoSimulation modelIdentifier>`, `<LogCategories>`, `<DefaultExperiment stepSize>`, the
//! variables by type element under `<ModelVariables>` (`<Float64>` -> Real, `<Int32>` ->
//! Integer, `<Boolean>`, `<String>`, `<UInt64>`; any other type is refused by name),
//! `causality` (`structuralParameter` read as a parameter), their `<Dimension>`s (an array:
//! known by name, never connected, read or set) and `<ModelStructure><Output
//! valueReference dependencies>` (value references, not indices, in FMI 3.0) for the
//! direct feedthrough.
//!
//! # The calls
//!
//! `fmi3InstantiateCoSimulation` (no Event Mode, no early return, no intermediate update;
//! `resourcePath` the absolute path of `resources/` with a trailing `/`),
//! `fmi3EnterInitializationMode` (start and stop time: FMI 3.0 has no `SetupExperiment`),
//! `fmi3ExitInitializationMode`, `fmi3Get/SetFloat64`, `Int32`, `Boolean` (C `bool`, one
//! byte: converted from and to the runner's `fmi2Boolean` buffers), `String`, `fmi3DoStep`
//! (a step that returns OK but asks `terminateSimulation` is reported as `fmi3Discard`: the
//! flight cannot go on), `fmi3Terminate`, `fmi3FreeInstance`, `fmi3SetDebugLogging`.
//! The log callback `fmi3LogMessageCallback(instanceEnvironment, status, category,
//! message)` is not variadic (the message is text): it is [`log_message`], in Rust.

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::Path;

use fmi2_export::types::*;
use quick_xml::events::Event;
use quick_xml::Reader;

use crate::fmu::{
    attributes, c_str_or, symbol, Api, CallNames, Causality, FmuError, LogLine, LoggerEnv, ModelDescription,
    ModelDescriptionError, ScalarVariable, VarType,
};

// ---- The model description ------------------------------------------------------------

impl ModelDescription {
    /// Parses the text of an FMI 3.0 `modelDescription.xml` (module documentation).
    pub fn parse3(xml: &str) -> Result<ModelDescription, ModelDescriptionError> {
        let mut r = Reader::from_str(xml);
        let mut md = ModelDescription::default();
        let mut path: Vec<String> = Vec::new();
        // The variable whose element is open (its index), for its <Dimension> and <Start>.
        let mut open_variable: Option<usize> = None;
        // ModelStructure/Output: each output's `dependencies` (value references; `None`:
        // the attribute is absent).
        let mut output_dependencies: Vec<Option<Vec<u32>>> = Vec::new();
        loop {
            let ev = r
                .read_event()
                .map_err(|e| ModelDescriptionError::Xml { position: r.buffer_position(), message: e.to_string() })?;
            let (e, empty) = match &ev {
                Event::Start(e) => (e.clone(), false),
                Event::Empty(e) => (e.clone(), true),
                Event::End(_) => {
                    path.pop();
                    if path.last().map(String::as_str) == Some("ModelVariables") {
                        open_variable = None;
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let name = e.name().as_ref().to_string();
            let parent = path.last().map(String::as_str).unwrap_or("");
            let a = attributes(&e)?;
            let missing = |element: &'static str, attribute: &'static str| ModelDescriptionError::MissingAttribute {
                element,
                attribute,
            };
            match (parent, name.as_str()) {
                ("", "fmiModelDescription") => {
                    md.fmi_version = a.get("fmiVersion").cloned().unwrap_or_default();
                    if md.fmi_version != "3.0" {
                        return Err(ModelDescriptionError::FmiVersion { found: md.fmi_version, expected: "3.0" });
                    }
                    md.model_name = a.get("modelName").cloned().unwrap_or_default();
                    md.guid = a
                        .get("instantiationToken")
                        .cloned()
                        .ok_or(missing("fmiModelDescription", "instantiationToken"))?;
                }
                ("fmiModelDescription", "CoSimulation") => {
                    md.model_identifier =
                        a.get("modelIdentifier").cloned().ok_or(missing("CoSimulation", "modelIdentifier"))?;
                }
                ("LogCategories", "Category") => md.log_categories.extend(a.get("name").cloned()),
                ("fmiModelDescription", "DefaultExperiment") => {
                    md.default_step = a.get("stepSize").and_then(|s| s.parse().ok())
                }
                ("ModelStructure", "Output") => {
                    let deps = match a.get("dependencies") {
                        None => None,
                        Some(text) => Some(
                            text.split_whitespace()
                                .map(|i| i.parse::<u32>().map_err(|_| ModelDescriptionError::BadDependency(i.into())))
                                .collect::<Result<Vec<_>, _>>()?,
                        ),
                    };
                    output_dependencies.push(deps);
                }
                ("ModelVariables", element) => {
                    let var_name = a.get("name").cloned().ok_or(missing("ModelVariables", "name"))?;
                    let ty = match element {
                        "Float64" => VarType::Real,
                        "Int32" => VarType::Integer,
                        "Boolean" => VarType::Boolean,
                        "String" => VarType::String,
                        "UInt64" => VarType::UInt64,
                        other => {
                            return Err(ModelDescriptionError::UnsupportedType {
                                variable: var_name,
                                element: other.to_string(),
                            })
                        }
                    };
                    let vr = a
                        .get("valueReference")
                        .and_then(|v| v.parse().ok())
                        .ok_or_else(|| ModelDescriptionError::BadValueReference { variable: var_name.clone() })?;
                    let causality_text = a.get("causality").map_or("local", String::as_str);
                    let causality = match causality_text {
                        "structuralParameter" => Some(Causality::Parameter),
                        other => Causality::parse(other),
                    }
                    .ok_or_else(|| ModelDescriptionError::UnknownCausality {
                        variable: var_name.clone(),
                        causality: causality_text.to_string(),
                    })?;
                    let default_variability = if ty == VarType::Real { "continuous" } else { "discrete" };
                    md.variables.push(ScalarVariable {
                        name: var_name,
                        value_reference: vr,
                        ty,
                        causality,
                        variability: a.get("variability").cloned().unwrap_or_else(|| default_variability.into()),
                        start: a.get("start").cloned(),
                        unit: a.get("unit").cloned(),
                        dimensions: 0,
                    });
                    if !empty {
                        open_variable = Some(md.variables.len() - 1);
                    }
                }
                (_, "Dimension") => {
                    if let Some(v) = open_variable.and_then(|i| md.variables.get_mut(i)) {
                        v.dimensions += 1;
                    }
                }
                (_, "Start") => {
                    if let Some(v) = open_variable.and_then(|i| md.variables.get_mut(i)) {
                        v.start = a.get("value").cloned();
                    }
                }
                _ => {}
            }
            if !empty {
                path.push(name);
            }
        }
        if md.fmi_version.is_empty() {
            return Err(ModelDescriptionError::MissingAttribute {
                element: "fmiModelDescription",
                attribute: "fmiVersion",
            });
        }
        if md.model_identifier.is_empty() {
            return Err(ModelDescriptionError::NotCoSimulation);
        }
        md.index_names()?;
        let inputs: Vec<u32> = md.with_causality(Causality::Input).map(|v| v.value_reference).collect();
        md.feedthrough = output_dependencies.iter().any(|d| match d {
            None => !inputs.is_empty(),
            Some(list) => list.iter().any(|vr| inputs.contains(vr)),
        });
        Ok(md)
    }
}

// ---- The fmi3 functions -----------------------------------------------------------------

/// `fmi3Boolean`: C `bool`, one byte.
type Bool3 = u8;
/// `fmi3Status` as the int a C enum is (read as an int: a value out of the enum's range is
/// then defined, and reported as an error).
type Status3 = c_int;
type Inst = *mut c_void;
type Vr = *const u32;

/// `fmi3LogMessageCallback`.
type LogMessage3 = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

type FnVersion = unsafe extern "C" fn() -> *const c_char;
type FnInstantiateCs = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    Bool3,
    Bool3,
    Bool3,
    Bool3,
    Vr,
    usize,
    *mut c_void,
    Option<LogMessage3>,
    // fmi3IntermediateUpdateCallback: always NULL here.
    *const c_void,
) -> Inst;
type FnFree = unsafe extern "C" fn(Inst);
type FnDebugLogging = unsafe extern "C" fn(Inst, Bool3, usize, *const *const c_char) -> Status3;
type FnEnterInit = unsafe extern "C" fn(Inst, Bool3, f64, f64, Bool3, f64) -> Status3;
type FnInst = unsafe extern "C" fn(Inst) -> Status3;
type FnGet<T> = unsafe extern "C" fn(Inst, Vr, usize, *mut T, usize) -> Status3;
type FnSet<T> = unsafe extern "C" fn(Inst, Vr, usize, *const T, usize) -> Status3;
type FnDoStep = unsafe extern "C" fn(Inst, f64, f64, Bool3, *mut Bool3, *mut Bool3, *mut Bool3, *mut f64) -> Status3;

/// The `fmi3` functions the runner calls (each one required), kept with their library by
/// the [`crate::fmu::Fmu`] that holds them.
pub struct Functions3 {
    get_version: FnVersion,
    instantiate: FnInstantiateCs,
    free_instance: FnFree,
    set_debug_logging: FnDebugLogging,
    enter_initialization_mode: FnEnterInit,
    exit_initialization_mode: FnInst,
    terminate: FnInst,
    get_float64: FnGet<f64>,
    get_int32: FnGet<i32>,
    get_boolean: FnGet<Bool3>,
    get_string: FnGet<*const c_char>,
    set_float64: FnSet<f64>,
    set_int32: FnSet<i32>,
    set_boolean: FnSet<Bool3>,
    set_string: FnSet<*const c_char>,
    do_step: FnDoStep,
}

/// An FMI 3.0 status as the `fmi2Status` of the same number (an out-of-range value as an
/// error).
#[inline(always)]
fn status(s: Status3) -> fmi2Status {
    match s {
        0 => fmi2Status::fmi2OK,
        1 => fmi2Status::fmi2Warning,
        2 => fmi2Status::fmi2Discard,
        4 => fmi2Status::fmi2Fatal,
        _ => fmi2Status::fmi2Error,
    }
}

fn status3_name(s: c_int) -> &'static str {
    match s {
        0 => "fmi3OK",
        1 => "fmi3Warning",
        2 => "fmi3Discard",
        3 => "fmi3Error",
        4 => "fmi3Fatal",
        _ => "fmi3Status(?)",
    }
}

/// The runner's `fmi3LogMessageCallback`: the message into the [`LoggerEnv`] `env`'s buffer,
/// under the instance name the environment keeps.
///
/// # Safety
/// `env` is NULL or a live [`LoggerEnv`]; the strings are NULL or NUL-terminated.
unsafe extern "C" fn log_message(env: *mut c_void, status: c_int, category: *const c_char, message: *const c_char) {
    if env.is_null() {
        return;
    }
    // SAFETY: see the function's contract; the instance was given this environment.
    let env = unsafe { &*(env as *const LoggerEnv) };
    env.buffer.push(LogLine {
        instance: env.instance.clone(),
        status: status3_name(status),
        category: c_str_or(category, ""),
        message: c_str_or(message, ""),
    });
}

/// The `resourcePath` of FMI 3.0: the absolute path of `dir/resources` with a trailing
/// separator (`None` without one).
fn resource_path(dir: &Path) -> Option<CString> {
    let abs = std::fs::canonicalize(dir.join("resources")).ok()?;
    let mut bytes = abs.into_os_string().into_encoded_bytes();
    bytes.push(b'/');
    CString::new(bytes).ok()
}

/// Up to this many Booleans are converted on the stack (the mission has one).
const STACK_BOOLEANS: usize = 16;

/// FMI 3.0 Co-Simulation (`binaries/x86_64-linux/`, the `fmi3` functions of
/// [`Functions3`]).
#[derive(Clone, Copy, Debug)]
pub struct Fmi3;

impl Api for Fmi3 {
    const FMI_VERSION: &'static str = "3.0";
    const PLATFORM_DIR: &'static str = "x86_64-linux";
    const NAMES: CallNames = CallNames {
        instantiate: "fmi3InstantiateCoSimulation",
        set_debug_logging: "fmi3SetDebugLogging",
        setup_experiment: "(none in FMI 3.0)",
        enter_initialization_mode: "fmi3EnterInitializationMode",
        exit_initialization_mode: "fmi3ExitInitializationMode",
        terminate: "fmi3Terminate",
        do_step: "fmi3DoStep",
        get_real: "fmi3GetFloat64",
        get_integer: "fmi3GetInt32",
        get_boolean: "fmi3GetBoolean",
        get_string: "fmi3GetString",
        set_real: "fmi3SetFloat64",
        set_integer: "fmi3SetInt32",
        set_boolean: "fmi3SetBoolean",
        set_string: "fmi3SetString",
    };
    type Functions = Functions3;

    fn parse_model_description(xml: &str) -> Result<ModelDescription, ModelDescriptionError> {
        ModelDescription::parse3(xml)
    }

    fn load(lib: &libloading::Library, path: &Path) -> Result<Functions3, FmuError> {
        // SAFETY: every type above is the one of fmi3FunctionTypes.h for that name (statuses
        // as int, fmi3Boolean as a byte); the pointers are kept with the library.
        unsafe {
            Ok(Functions3 {
                get_version: symbol(lib, path, "fmi3GetVersion\0")?,
                instantiate: symbol(lib, path, "fmi3InstantiateCoSimulation\0")?,
                free_instance: symbol(lib, path, "fmi3FreeInstance\0")?,
                set_debug_logging: symbol(lib, path, "fmi3SetDebugLogging\0")?,
                enter_initialization_mode: symbol(lib, path, "fmi3EnterInitializationMode\0")?,
                exit_initialization_mode: symbol(lib, path, "fmi3ExitInitializationMode\0")?,
                terminate: symbol(lib, path, "fmi3Terminate\0")?,
                get_float64: symbol(lib, path, "fmi3GetFloat64\0")?,
                get_int32: symbol(lib, path, "fmi3GetInt32\0")?,
                get_boolean: symbol(lib, path, "fmi3GetBoolean\0")?,
                get_string: symbol(lib, path, "fmi3GetString\0")?,
                set_float64: symbol(lib, path, "fmi3SetFloat64\0")?,
                set_int32: symbol(lib, path, "fmi3SetInt32\0")?,
                set_boolean: symbol(lib, path, "fmi3SetBoolean\0")?,
                set_string: symbol(lib, path, "fmi3SetString\0")?,
                do_step: symbol(lib, path, "fmi3DoStep\0")?,
            })
        }
    }

    fn check_library(fns: &Functions3, path: &Path) -> Result<(), FmuError> {
        // SAFETY: returns a static NUL-terminated string.
        let version = c_str_or(unsafe { (fns.get_version)() }, "");
        if version != "3.0" {
            return Err(FmuError::Version {
                path: path.to_path_buf(),
                function: "fmi3GetVersion",
                version,
                expected: "3.0",
            });
        }
        Ok(())
    }

    fn status_name(s: fmi2Status) -> &'static str {
        status3_name(s as c_int)
    }

    unsafe fn instantiate(
        fns: &Functions3,
        name: &CStr,
        token: &CStr,
        fmu_dir: &Path,
        env: *mut c_void,
        logging_on: bool,
    ) -> *mut c_void {
        let resources = resource_path(fmu_dir);
        // SAFETY: valid strings (the FMU copies them), no required intermediate variables,
        // the environment lives as long as the instance.
        unsafe {
            (fns.instantiate)(
                name.as_ptr(),
                token.as_ptr(),
                resources.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                0,
                logging_on as Bool3,
                0,
                0,
                std::ptr::null(),
                0,
                env,
                Some(log_message),
                std::ptr::null(),
            )
        }
    }
    unsafe fn free_instance(fns: &Functions3, comp: *mut c_void) {
        unsafe { (fns.free_instance)(comp) }
    }
    unsafe fn set_debug_logging(fns: &Functions3, comp: *mut c_void, on: bool, cats: &[fmi2String]) -> fmi2Status {
        status(unsafe { (fns.set_debug_logging)(comp, on as Bool3, cats.len(), cats.as_ptr()) })
    }
    unsafe fn setup_experiment(_: &Functions3, _: *mut c_void, _: f64, _: Option<f64>) -> Option<fmi2Status> {
        None
    }
    unsafe fn enter_initialization_mode(
        fns: &Functions3,
        comp: *mut c_void,
        start: f64,
        stop: Option<f64>,
    ) -> fmi2Status {
        status(unsafe {
            (fns.enter_initialization_mode)(comp, 0, 0.0, start, stop.is_some() as Bool3, stop.unwrap_or(0.0))
        })
    }
    unsafe fn exit_initialization_mode(fns: &Functions3, comp: *mut c_void) -> fmi2Status {
        status(unsafe { (fns.exit_initialization_mode)(comp) })
    }
    unsafe fn terminate(fns: &Functions3, comp: *mut c_void) -> fmi2Status {
        status(unsafe { (fns.terminate)(comp) })
    }
    #[inline(always)]
    unsafe fn do_step(fns: &Functions3, comp: *mut c_void, t: f64, h: f64) -> fmi2Status {
        let (mut event, mut terminate, mut early, mut last) = (0, 0, 0, t);
        let s = status(unsafe { (fns.do_step)(comp, t, h, 1, &mut event, &mut terminate, &mut early, &mut last) });
        if terminate != 0 && crate::fmu::call_succeeded(s) {
            // The FMU cannot go on: the flight stops here as on a discarded step.
            return fmi2Status::fmi2Discard;
        }
        s
    }
    #[inline(always)]
    unsafe fn get_real(fns: &Functions3, comp: *mut c_void, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        status(unsafe { (fns.get_float64)(comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) })
    }
    #[inline(always)]
    unsafe fn get_integer(fns: &Functions3, comp: *mut c_void, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        status(unsafe { (fns.get_int32)(comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) })
    }
    unsafe fn get_boolean(fns: &Functions3, comp: *mut c_void, vrs: &[u32], out: &mut [fmi2Boolean]) -> fmi2Status {
        let mut stack = [0u8; STACK_BOOLEANS];
        let mut heap = Vec::new();
        let buf: &mut [u8] = if out.len() <= STACK_BOOLEANS {
            &mut stack[..out.len()]
        } else {
            heap.resize(out.len(), 0);
            &mut heap
        };
        let s = status(unsafe { (fns.get_boolean)(comp, vrs.as_ptr(), vrs.len(), buf.as_mut_ptr(), buf.len()) });
        for (o, &b) in out.iter_mut().zip(buf.iter()) {
            *o = (b != 0) as fmi2Boolean;
        }
        s
    }
    unsafe fn get_string(fns: &Functions3, comp: *mut c_void, vrs: &[u32], out: &mut [fmi2String]) -> fmi2Status {
        status(unsafe { (fns.get_string)(comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) })
    }
    #[inline(always)]
    unsafe fn set_real(fns: &Functions3, comp: *mut c_void, vrs: &[u32], v: &[f64]) -> fmi2Status {
        status(unsafe { (fns.set_float64)(comp, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) })
    }
    #[inline(always)]
    unsafe fn set_integer(fns: &Functions3, comp: *mut c_void, vrs: &[u32], v: &[i32]) -> fmi2Status {
        status(unsafe { (fns.set_int32)(comp, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) })
    }
    unsafe fn set_boolean(fns: &Functions3, comp: *mut c_void, vrs: &[u32], v: &[fmi2Boolean]) -> fmi2Status {
        let mut stack = [0u8; STACK_BOOLEANS];
        let heap: Vec<u8>;
        let buf: &[u8] = if v.len() <= STACK_BOOLEANS {
            for (b, &x) in stack.iter_mut().zip(v) {
                *b = (x != 0) as u8;
            }
            &stack[..v.len()]
        } else {
            heap = v.iter().map(|&x| (x != 0) as u8).collect();
            &heap
        };
        status(unsafe { (fns.set_boolean)(comp, vrs.as_ptr(), vrs.len(), buf.as_ptr(), buf.len()) })
    }
    unsafe fn set_string(fns: &Functions3, comp: *mut c_void, vrs: &[u32], v: &[fmi2String]) -> fmi2Status {
        status(unsafe { (fns.set_string)(comp, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::open_library;

    /// A small FMI 3.0 description with Float64 input `u`, outputs `y` (dependencies
    /// `deps`) and an array parameter.
    fn doc(deps: &str) -> String {
        format!(
            r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{{t}}">
<CoSimulation modelIdentifier="M"/><LogCategories><Category name="logEvents"/></LogCategories>
<DefaultExperiment stepSize="0.02"/>
<ModelVariables>
<Float64 name="u" valueReference="1" causality="input" start="0"/>
<Float64 name="y" valueReference="2" causality="output"/>
<Int32 name="n" valueReference="3" causality="output" variability="discrete"/>
<Boolean name="b" valueReference="4" causality="input" start="false"/>
<UInt64 name="rows" valueReference="5" causality="structuralParameter" variability="fixed" start="2"/>
<Float64 name="table" valueReference="6" causality="parameter" variability="fixed" start="1 2"><Dimension valueReference="5"/></Float64>
<String name="file" valueReference="7" causality="parameter" variability="fixed"><Start value="a.json"/></String>
</ModelVariables>
<ModelStructure><Output valueReference="2" {deps}/><Output valueReference="3" dependencies=""/></ModelStructure>
</fmiModelDescription>"#
        )
    }

    #[test]
    fn an_fmi3_description_is_read_by_type_element_and_value_reference() {
        let md = ModelDescription::parse3(&doc(r#"dependencies="""#)).unwrap();
        assert_eq!((md.fmi_version.as_str(), md.guid.as_str(), md.model_identifier.as_str()), ("3.0", "{t}", "M"));
        assert_eq!((md.default_step, md.log_categories.clone()), (Some(0.02), vec!["logEvents".to_string()]));
        let v = |n: &str| md.variable(n).unwrap().clone();
        assert_eq!((v("u").ty, v("u").causality, v("u").value_reference), (VarType::Real, Causality::Input, 1));
        assert_eq!((v("n").ty, v("b").ty, v("rows").ty), (VarType::Integer, VarType::Boolean, VarType::UInt64));
        assert_eq!(v("rows").causality, Causality::Parameter, "a structural parameter is a parameter");
        assert_eq!((v("table").dimensions, v("y").dimensions), (1, 0));
        assert!(!v("table").is_scalar_value() && !v("rows").is_scalar_value() && v("y").is_scalar_value());
        assert_eq!(v("file").start.as_deref(), Some("a.json"));
        assert_eq!(v("y").variability, "continuous");
        assert!(!md.feedthrough, "y depends on no input");
        // dependencies are value references in FMI 3.0: 1 is the input u
        assert!(ModelDescription::parse3(&doc(r#"dependencies="1""#)).unwrap().feedthrough);
        assert!(ModelDescription::parse3(&doc("")).unwrap().feedthrough, "no attribute: every known");
        assert!(!ModelDescription::parse3(&doc(r#"dependencies="6""#)).unwrap().feedthrough, "a parameter");
    }

    #[test]
    fn a_wrong_version_or_type_or_missing_element_is_named() {
        let e = ModelDescription::parse3(&doc("").replace(r#"fmiVersion="3.0""#, r#"fmiVersion="2.0""#)).unwrap_err();
        assert_eq!(e, ModelDescriptionError::FmiVersion { found: "2.0".into(), expected: "3.0" });
        assert_eq!(e.to_string(), r#"fmiVersion "2.0", this master was asked to read FMI 3.0"#);
        let e = ModelDescription::parse3(
            &doc("").replace("<Int32 name=\"n\"", "<Float32 name=\"n\"").replace("</Int32>", "</Float32>"),
        )
        .unwrap_err();
        assert_eq!(e, ModelDescriptionError::UnsupportedType { variable: "n".into(), element: "Float32".into() });
        let e = ModelDescription::parse3(&doc("").replace(r#"instantiationToken="{t}""#, "")).unwrap_err();
        assert_eq!(e.to_string(), "fmiModelDescription has no instantiationToken");
        let e = ModelDescription::parse3(&doc("").replace(r#"<CoSimulation modelIdentifier="M"/>"#, "")).unwrap_err();
        assert_eq!(e, ModelDescriptionError::NotCoSimulation);
        let e = ModelDescription::parse3(&doc("").replace(r#"causality="input" start="0""#, r#"causality="sideways""#))
            .unwrap_err();
        assert_eq!(e, ModelDescriptionError::UnknownCausality { variable: "u".into(), causality: "sideways".into() });
        let e = ModelDescription::parse3(
            &doc("").replace(r#"name="n" valueReference="3""#, r#"name="y" valueReference="3""#),
        )
        .unwrap_err();
        assert_eq!(e, ModelDescriptionError::DuplicateVariable("y".into()));
    }

    #[test]
    fn a_library_without_the_fmi3_functions_is_an_error_naming_the_first_missing_one() {
        let path = Path::new("libm.so.6");
        let lib = open_library(path).unwrap();
        let e = Fmi3::load(&lib, path).err().expect("libm has no fmi3 functions");
        assert_eq!(e.to_string(), "libm.so.6: symbol fmi3GetVersion not found");
    }

    #[test]
    fn statuses_keep_their_numbers_and_take_fmi3_names() {
        for (n, name) in [(0, "fmi3OK"), (1, "fmi3Warning"), (2, "fmi3Discard"), (3, "fmi3Error"), (4, "fmi3Fatal")] {
            assert_eq!(status(n) as c_int, n);
            assert_eq!(Fmi3::status_name(status(n)), name);
        }
        assert_eq!(status(17), fmi2Status::fmi2Error, "an out-of-range status is an error");
        assert!(!crate::fmu::call_succeeded(status(17)));
    }

    #[test]
    fn the_log_callback_files_the_message_under_the_instance_name() {
        let env = LoggerEnv::new(false, "LauncherPlant");
        // SAFETY: a live LoggerEnv and NUL-terminated strings; NULLs as a faulty FMU sends them.
        unsafe {
            log_message(env.as_env(), 3, c"logStatusError".as_ptr(), c"fmi3SetFloat64: 100% wrong".as_ptr());
            log_message(env.as_env(), 9, std::ptr::null(), std::ptr::null());
            log_message(std::ptr::null_mut(), 0, c"x".as_ptr(), c"lost".as_ptr());
        }
        let lines = env.buffer.take();
        assert_eq!(lines.len(), 2);
        assert_eq!(lines[0].to_string(), "[LauncherPlant] fmi3Error logStatusError: fmi3SetFloat64: 100% wrong");
        assert_eq!((lines[1].status, lines[1].category.as_str(), lines[1].message.as_str()), ("fmi3Status(?)", "", ""));
    }
}
