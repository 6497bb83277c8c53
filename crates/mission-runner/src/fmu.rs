//! One FMU as a master sees it: the `.fmu` archive extracted into a temporary directory
//! (or an already extracted directory), `modelDescription.xml` parsed into
//! name -> (value reference, type, causality), `binaries/linux64/<modelIdentifier>.so`
//! opened with `dlopen`, every `fmi2` function looked up with `dlsym`, and one
//! Co-Simulation instance driven through those pointers only.
//!
//! # The logger
//!
//! `fmi2CallbackLogger` is a C variadic function; stable Rust cannot define one. The FMI
//! layer of this project always calls it as `logger(env, name, status, category, "%s",
//! message)` (one variadic argument, a string), so [`logger_callback`] is an ordinary
//! six-argument `extern "C"` function transmuted to the variadic pointer type, as the
//! layer's own tests do. On x86_64 System V (and AArch64 Linux) a variadic call with this
//! argument shape puts the arguments in the same registers as the non-variadic call, so
//! the callback reads them correctly; the format is checked to be `"%s"` before the sixth
//! argument is read as a string. An FMU from another tool that formats its messages with
//! other conversions would need a real C variadic logger.

use std::collections::HashMap;
use std::ffi::{c_char, c_void, CStr, CString};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use microlauncher::fmi::types::*;
use quick_xml::events::Event;
use quick_xml::{Reader, XmlVersion};

// ---- Temporary directory --------------------------------------------------------------

/// A directory removed (with its content) when dropped.
#[derive(Debug)]
pub struct TempDir(PathBuf);

impl TempDir {
    pub fn new(prefix: &str) -> Result<TempDir, String> {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static COUNTER: AtomicUsize = AtomicUsize::new(0);
        let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.subsec_nanos());
        for _ in 0..100 {
            let n = COUNTER.fetch_add(1, Ordering::Relaxed);
            let p = std::env::temp_dir().join(format!("{prefix}-{}-{n}-{nanos}", std::process::id()));
            match std::fs::create_dir(&p) {
                Ok(()) => return Ok(TempDir(p)),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => return Err(format!("cannot create {}: {e}", p.display())),
            }
        }
        Err("cannot create a temporary directory".into())
    }
    pub fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

// ---- Model description ----------------------------------------------------------------

/// The type of a scalar variable (the element inside `ScalarVariable`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl fmt::Display for VarType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Enumeration => "Enumeration",
        })
    }
}

/// `causality` of a scalar variable: the FMI layer's own type.
pub use microlauncher::fmi::Causality;

fn causality_of(s: &str) -> Result<Causality, String> {
    Causality::parse(s).ok_or_else(|| format!("unknown causality {s:?}"))
}

/// One `ScalarVariable`.
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: fmi2ValueReference,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: String,
    pub start: Option<String>,
    pub unit: Option<String>,
}

/// What the master needs of `modelDescription.xml`.
#[derive(Clone, Debug, Default)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    /// `CoSimulation/@modelIdentifier`.
    pub model_identifier: String,
    pub log_categories: Vec<String>,
    pub default_step: Option<f64>,
    pub variables: Vec<ScalarVariable>,
    /// Some output depends on an input at the same communication point (direct
    /// feedthrough): `ModelStructure/Outputs/Unknown` lists an input in `dependencies`, or
    /// has no `dependencies` attribute (depends on all knowns) while the FMU has inputs.
    pub feedthrough: bool,
    by_name: HashMap<String, usize>,
}

fn attributes(e: &quick_xml::events::BytesStart) -> Result<HashMap<String, String>, String> {
    let mut m = HashMap::new();
    for a in e.attributes() {
        let a = a.map_err(|err| format!("bad attribute: {err}"))?;
        let v = a.normalized_value(XmlVersion::Implicit1_0).map_err(|err| format!("bad attribute value: {err}"))?;
        m.insert(a.key.as_ref().to_string(), v.into_owned());
    }
    Ok(m)
}

impl ModelDescription {
    /// Parses the text of a `modelDescription.xml`.
    pub fn parse(xml: &str) -> Result<ModelDescription, String> {
        let mut r = Reader::from_str(xml);
        let mut md = ModelDescription::default();
        let mut path: Vec<String> = Vec::new();
        // The ScalarVariable being read (its attributes) until its type element arrives.
        let mut pending: Option<HashMap<String, String>> = None;
        // ModelStructure/Outputs: each output's `dependencies` (1-based variable indices;
        // `None`: the attribute is absent).
        let mut output_dependencies: Vec<Option<Vec<usize>>> = Vec::new();
        loop {
            let ev = r.read_event().map_err(|e| format!("XML error at byte {}: {e}", r.buffer_position()))?;
            let (e, empty) = match &ev {
                Event::Start(e) => (e.clone(), false),
                Event::Empty(e) => (e.clone(), true),
                Event::End(_) => {
                    if path.pop().as_deref() == Some("ScalarVariable") {
                        if let Some(a) = pending.take() {
                            return Err(format!("ScalarVariable {:?} has no type element", a.get("name")));
                        }
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let name = e.name().as_ref().to_string();
            let parent = path.last().map(String::as_str).unwrap_or("");
            let a = attributes(&e)?;
            match (parent, name.as_str()) {
                ("", "fmiModelDescription") => {
                    md.fmi_version = a.get("fmiVersion").cloned().unwrap_or_default();
                    md.model_name = a.get("modelName").cloned().unwrap_or_default();
                    md.guid = a.get("guid").cloned().ok_or("fmiModelDescription has no guid")?;
                }
                ("fmiModelDescription", "CoSimulation") => {
                    md.model_identifier = a.get("modelIdentifier").cloned().ok_or("CoSimulation has no modelIdentifier")?;
                }
                ("LogCategories", "Category") => md.log_categories.extend(a.get("name").cloned()),
                ("fmiModelDescription", "DefaultExperiment") => md.default_step = a.get("stepSize").and_then(|s| s.parse().ok()),
                ("Outputs", "Unknown") if path.iter().rev().nth(1).map(String::as_str) == Some("ModelStructure") => {
                    let deps = match a.get("dependencies") {
                        None => None,
                        Some(text) => Some(
                            text.split_whitespace()
                                .map(|i| i.parse::<usize>().map_err(|_| format!("ModelStructure: bad dependency index {i:?}")))
                                .collect::<Result<Vec<_>, _>>()?,
                        ),
                    };
                    output_dependencies.push(deps);
                }
                ("ModelVariables", "ScalarVariable") => {
                    if empty {
                        return Err(format!("ScalarVariable {:?} has no type element", a.get("name")));
                    }
                    pending = Some(a);
                }
                ("ScalarVariable", ty) => {
                    let ty = match ty {
                        "Real" => VarType::Real,
                        "Integer" => VarType::Integer,
                        "Boolean" => VarType::Boolean,
                        "String" => VarType::String,
                        "Enumeration" => VarType::Enumeration,
                        other => return Err(format!("unknown variable type element {other:?}")),
                    };
                    let sv = pending.take().ok_or("two type elements in one ScalarVariable")?;
                    let var_name = sv.get("name").cloned().ok_or("ScalarVariable without a name")?;
                    let vr = sv
                        .get("valueReference")
                        .and_then(|v| v.parse().ok())
                        .ok_or_else(|| format!("{var_name}: missing or bad valueReference"))?;
                    let causality = causality_of(sv.get("causality").map_or("local", String::as_str))
                        .map_err(|e| format!("{var_name}: {e}"))?;
                    md.variables.push(ScalarVariable {
                        name: var_name,
                        value_reference: vr,
                        ty,
                        causality,
                        variability: sv.get("variability").cloned().unwrap_or_else(|| "continuous".into()),
                        start: a.get("start").cloned(),
                        unit: a.get("unit").cloned(),
                    });
                }
                _ => {}
            }
            if !empty {
                path.push(name);
            }
        }
        if md.model_identifier.is_empty() {
            return Err("not a Co-Simulation FMU (no CoSimulation element)".into());
        }
        if md.fmi_version != "2.0" {
            return Err(format!("fmiVersion {:?}, this master reads FMI 2.0", md.fmi_version));
        }
        for (i, v) in md.variables.iter().enumerate() {
            if md.by_name.insert(v.name.clone(), i).is_some() {
                return Err(format!("variable {:?} is declared twice", v.name));
            }
        }
        let has_inputs = md.with_causality(Causality::Input).next().is_some();
        let is_input = |i: &usize| md.variables.get(i.wrapping_sub(1)).is_some_and(|v| v.causality == Causality::Input);
        md.feedthrough = output_dependencies.iter().any(|d| match d {
            None => has_inputs,
            Some(list) => list.iter().any(is_input),
        });
        Ok(md)
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }

    /// The variables of one causality, in declaration order.
    pub fn with_causality(&self, c: Causality) -> impl Iterator<Item = &ScalarVariable> {
        self.variables.iter().filter(move |v| v.causality == c)
    }
}

// ---- The fmi2 functions -----------------------------------------------------------------

type FnStr = unsafe extern "C" fn() -> *const c_char;
type FnSetDebugLogging = unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status;
type FnInstantiate =
    unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component;
type FnFree = unsafe extern "C" fn(fmi2Component);
type FnSetup = unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status;
type FnComp = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type FnGetReal = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status;
type FnGetInteger = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Integer) -> fmi2Status;
type FnGetBoolean = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Boolean) -> fmi2Status;
type FnGetString = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2String) -> fmi2Status;
type FnSetReal = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Real) -> fmi2Status;
type FnSetInteger = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer) -> fmi2Status;
type FnSetBoolean = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Boolean) -> fmi2Status;
type FnSetString = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2String) -> fmi2Status;
type FnGetState = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
type FnSetState = unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status;
type FnFreeState = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
type FnStateSize = unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status;
type FnSerialize = unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
type FnDeserialize = unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;
type FnDirDeriv = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2ValueReference,
    usize,
    *const fmi2Real,
    *mut fmi2Real,
) -> fmi2Status;
type FnSetInputDerivs =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer, *const fmi2Real) -> fmi2Status;
type FnGetOutputDerivs =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer, *mut fmi2Real) -> fmi2Status;
type FnDoStep = unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
type FnGetStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Status) -> fmi2Status;
type FnGetRealStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Real) -> fmi2Status;
type FnGetIntegerStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status;
type FnGetBooleanStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status;
type FnGetStringStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2String) -> fmi2Status;

/// Every function of the FMI 2.0 Co-Simulation interface (common and CS-specific), looked
/// up in the shared library. The master uses a subset; all are required to exist, as the
/// standard requires of a Co-Simulation FMU.
#[allow(dead_code)]
#[derive(Clone, Copy)]
pub struct Functions {
    pub get_types_platform: FnStr,
    pub get_version: FnStr,
    pub set_debug_logging: FnSetDebugLogging,
    pub instantiate: FnInstantiate,
    pub free_instance: FnFree,
    pub setup_experiment: FnSetup,
    pub enter_initialization_mode: FnComp,
    pub exit_initialization_mode: FnComp,
    pub terminate: FnComp,
    pub reset: FnComp,
    pub get_real: FnGetReal,
    pub get_integer: FnGetInteger,
    pub get_boolean: FnGetBoolean,
    pub get_string: FnGetString,
    pub set_real: FnSetReal,
    pub set_integer: FnSetInteger,
    pub set_boolean: FnSetBoolean,
    pub set_string: FnSetString,
    pub get_fmu_state: FnGetState,
    pub set_fmu_state: FnSetState,
    pub free_fmu_state: FnFreeState,
    pub serialized_fmu_state_size: FnStateSize,
    pub serialize_fmu_state: FnSerialize,
    pub deserialize_fmu_state: FnDeserialize,
    pub get_directional_derivative: FnDirDeriv,
    pub set_real_input_derivatives: FnSetInputDerivs,
    pub get_real_output_derivatives: FnGetOutputDerivs,
    pub do_step: FnDoStep,
    pub cancel_step: FnComp,
    pub get_status: FnGetStatus,
    pub get_real_status: FnGetRealStatus,
    pub get_integer_status: FnGetIntegerStatus,
    pub get_boolean_status: FnGetBooleanStatus,
    pub get_string_status: FnGetStringStatus,
}

/// An open shared library, closed when dropped.
struct Library {
    handle: *mut c_void,
    path: PathBuf,
}

impl Library {
    fn open(path: &Path) -> Result<Library, String> {
        let c = CString::new(path.as_os_str().as_encoded_bytes()).map_err(|_| format!("{}: NUL in path", path.display()))?;
        // SAFETY: a valid NUL-terminated path; dlerror is read right after on failure.
        let handle = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            return Err(format!("dlopen {}: {}", path.display(), dl_error()));
        }
        Ok(Library { handle, path: path.to_path_buf() })
    }

    /// The address of `name`, as the function pointer type `T`.
    ///
    /// # Safety
    /// `T` must be the C type of the symbol.
    unsafe fn sym<T: Copy>(&self, name: &str) -> Result<T, String> {
        assert_eq!(std::mem::size_of::<T>(), std::mem::size_of::<*mut c_void>());
        let n = CString::new(name).expect("symbol names have no NUL");
        // SAFETY: handle is open; n is NUL-terminated.
        let p = unsafe { libc::dlsym(self.handle, n.as_ptr()) };
        if p.is_null() {
            return Err(format!("{}: symbol {name} not found", self.path.display()));
        }
        // SAFETY: the caller guarantees T is the function pointer type of the symbol.
        Ok(unsafe { std::mem::transmute_copy(&p) })
    }

    fn functions(&self) -> Result<Functions, String> {
        // SAFETY: every type below is the one of fmi2FunctionTypes.h for that name.
        unsafe {
            Ok(Functions {
                get_types_platform: self.sym("fmi2GetTypesPlatform")?,
                get_version: self.sym("fmi2GetVersion")?,
                set_debug_logging: self.sym("fmi2SetDebugLogging")?,
                instantiate: self.sym("fmi2Instantiate")?,
                free_instance: self.sym("fmi2FreeInstance")?,
                setup_experiment: self.sym("fmi2SetupExperiment")?,
                enter_initialization_mode: self.sym("fmi2EnterInitializationMode")?,
                exit_initialization_mode: self.sym("fmi2ExitInitializationMode")?,
                terminate: self.sym("fmi2Terminate")?,
                reset: self.sym("fmi2Reset")?,
                get_real: self.sym("fmi2GetReal")?,
                get_integer: self.sym("fmi2GetInteger")?,
                get_boolean: self.sym("fmi2GetBoolean")?,
                get_string: self.sym("fmi2GetString")?,
                set_real: self.sym("fmi2SetReal")?,
                set_integer: self.sym("fmi2SetInteger")?,
                set_boolean: self.sym("fmi2SetBoolean")?,
                set_string: self.sym("fmi2SetString")?,
                get_fmu_state: self.sym("fmi2GetFMUstate")?,
                set_fmu_state: self.sym("fmi2SetFMUstate")?,
                free_fmu_state: self.sym("fmi2FreeFMUstate")?,
                serialized_fmu_state_size: self.sym("fmi2SerializedFMUstateSize")?,
                serialize_fmu_state: self.sym("fmi2SerializeFMUstate")?,
                deserialize_fmu_state: self.sym("fmi2DeSerializeFMUstate")?,
                get_directional_derivative: self.sym("fmi2GetDirectionalDerivative")?,
                set_real_input_derivatives: self.sym("fmi2SetRealInputDerivatives")?,
                get_real_output_derivatives: self.sym("fmi2GetRealOutputDerivatives")?,
                do_step: self.sym("fmi2DoStep")?,
                cancel_step: self.sym("fmi2CancelStep")?,
                get_status: self.sym("fmi2GetStatus")?,
                get_real_status: self.sym("fmi2GetRealStatus")?,
                get_integer_status: self.sym("fmi2GetIntegerStatus")?,
                get_boolean_status: self.sym("fmi2GetBooleanStatus")?,
                get_string_status: self.sym("fmi2GetStringStatus")?,
            })
        }
    }
}

impl Drop for Library {
    fn drop(&mut self) {
        // SAFETY: the handle came from dlopen and every instance was freed before.
        unsafe { libc::dlclose(self.handle) };
    }
}

fn dl_error() -> String {
    // SAFETY: dlerror returns NULL or a NUL-terminated string.
    let e = unsafe { libc::dlerror() };
    if e.is_null() {
        "unknown error".into()
    } else {
        // SAFETY: see above.
        unsafe { CStr::from_ptr(e) }.to_string_lossy().into_owned()
    }
}

// ---- Logger ---------------------------------------------------------------------------

/// Whether a call with this status did what it was asked: `fmi2OK` and `fmi2Warning` (FMI 2.0
/// section 2.1.3: a warning says something is not quite right but the computation can go on;
/// its message has gone to the logger, which prints it, see [`LogBuffer`]). The others stop the
/// run with a [`CallError`].
#[inline(always)]
pub fn call_succeeded(status: fmi2Status) -> bool {
    matches!(status, fmi2Status::fmi2OK | fmi2Status::fmi2Warning)
}

/// Name of an `fmi2Status` value.
pub fn status_name(s: fmi2Status) -> &'static str {
    match s {
        fmi2Status::fmi2OK => "fmi2OK",
        fmi2Status::fmi2Warning => "fmi2Warning",
        fmi2Status::fmi2Discard => "fmi2Discard",
        fmi2Status::fmi2Error => "fmi2Error",
        fmi2Status::fmi2Fatal => "fmi2Fatal",
        fmi2Status::fmi2Pending => "fmi2Pending",
    }
}

fn status_from_i32(s: i32) -> &'static str {
    match s {
        0 => "fmi2OK",
        1 => "fmi2Warning",
        2 => "fmi2Discard",
        3 => "fmi2Error",
        4 => "fmi2Fatal",
        5 => "fmi2Pending",
        _ => "fmi2Status(?)",
    }
}

/// One message the FMU sent to the logger.
#[derive(Clone, Debug)]
pub struct LogLine {
    pub instance: String,
    pub status: &'static str,
    pub category: String,
    pub message: String,
}

impl fmt::Display for LogLine {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}] {} {}: {}", self.instance, self.status, self.category, self.message)
    }
}

/// Where the logger callback puts the messages of one instance (its component
/// environment). Keeps the last [`LogBuffer::KEEP`] lines; echoes every line to stderr
/// as it arrives with `echo` (`--verbose`), and every warning always.
#[derive(Default)]
pub struct LogBuffer {
    lines: Mutex<std::collections::VecDeque<LogLine>>,
    pub echo: bool,
}

impl LogBuffer {
    pub const KEEP: usize = 1000;
    /// The kept lines, oldest first, and empties the buffer.
    pub fn take(&self) -> Vec<LogLine> {
        self.lines.lock().map(|mut l| l.drain(..).collect()).unwrap_or_default()
    }
    fn push(&self, line: LogLine) {
        // Warnings are printed whatever `echo` says: the call that logged one succeeds
        // ([`call_succeeded`]), so no error report would show it.
        if self.echo || line.status == "fmi2Warning" {
            eprintln!("{line}");
        }
        if let Ok(mut l) = self.lines.lock() {
            if l.len() == Self::KEEP {
                l.pop_front();
            }
            l.push_back(line);
        }
    }
}

fn c_str_or(p: *const c_char, default: &str) -> String {
    if p.is_null() {
        default.to_string()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The logger, as a six-argument non-variadic function (see the module documentation).
extern "C" fn logger_callback(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: i32,
    category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: env is the LogBuffer this module registered; it outlives the instance.
    let buf = unsafe { &*(env as *const LogBuffer) };
    let fmt = c_str_or(format, "");
    // Only a "%s" format tells that the sixth argument is a string; any other format
    // is shown as it is (its arguments cannot be read without a variadic function).
    let message = if fmt == "%s" { c_str_or(arg, "<NULL>") } else { fmt };
    buf.push(LogLine { instance: c_str_or(instance, "?"), status: status_from_i32(status), category: c_str_or(category, ""), message });
}

type LoggerFn = extern "C" fn(fmi2ComponentEnvironment, fmi2String, i32, fmi2String, fmi2String, *const c_char);

fn logger_pointer() -> fmi2CallbackLogger {
    // SAFETY: x86_64 System V / AArch64 Linux pass the fixed arguments and the one
    // pointer-sized variadic argument in the same registers as this six-argument
    // function (see the module documentation); fmi2Status is a C int like i32.
    unsafe { std::mem::transmute::<LoggerFn, fmi2CallbackLogger>(logger_callback as LoggerFn) }
}

// ---- A loaded FMU -----------------------------------------------------------------------

/// An FMU opened from a `.fmu` archive or an extracted directory: model description,
/// library and functions. Holds the temporary directory (if any) until dropped.
pub struct Fmu {
    pub md: ModelDescription,
    pub dir: PathBuf,
    pub fns: Functions,
    // Field order: the library is closed before the temporary directory is removed.
    _lib: Library,
    _tmp: Option<TempDir>,
}

fn percent_encode_path(p: &Path) -> String {
    let mut s = String::from("file://");
    for &b in p.as_os_str().as_encoded_bytes() {
        if b.is_ascii_alphanumeric() || b"/-_.~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

impl Fmu {
    /// Opens `path`: a `.fmu` file (extracted into a temporary directory) or a directory
    /// with the extracted layout (`modelDescription.xml`, `binaries/linux64/<Id>.so`,
    /// `resources/`).
    pub fn open(path: &Path) -> Result<Fmu, String> {
        let (dir, tmp) = if path.is_dir() {
            (path.to_path_buf(), None)
        } else {
            let stem = path.file_stem().map_or("fmu".into(), |s| s.to_string_lossy().into_owned());
            let tmp = TempDir::new(&format!("mission-runner-{stem}"))?;
            let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
            let mut archive = zip::ZipArchive::new(file).map_err(|e| format!("{}: not a zip archive: {e}", path.display()))?;
            archive.extract(tmp.path()).map_err(|e| format!("{}: cannot extract: {e}", path.display()))?;
            (tmp.path().to_path_buf(), Some(tmp))
        };
        let md_path = dir.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&md_path).map_err(|e| format!("{}: {e}", md_path.display()))?;
        let md = ModelDescription::parse(&xml).map_err(|e| format!("{}: {e}", md_path.display()))?;
        let so = dir.join("binaries").join("linux64").join(format!("{}.so", md.model_identifier));
        let lib = Library::open(&so)?;
        let fns = lib.functions()?;
        // SAFETY: both return static NUL-terminated strings.
        let (platform, version) = unsafe { (c_str_or((fns.get_types_platform)(), ""), c_str_or((fns.get_version)(), "")) };
        if platform != "default" || version != "2.0" {
            return Err(format!("{}: types platform {platform:?}, version {version:?} (expected \"default\", \"2.0\")", so.display()));
        }
        Ok(Fmu { md, dir, fns, _lib: lib, _tmp: tmp })
    }

    /// The `fmuResourceLocation` URI of the FMU's `resources/` directory.
    pub fn resource_uri(&self) -> Option<String> {
        let r = self.dir.join("resources");
        let abs = std::fs::canonicalize(&r).ok()?;
        Some(percent_encode_path(&abs))
    }
}

/// The error of an FMI call that did not return `fmi2OK`, with the messages the FMU
/// logged meanwhile.
#[derive(Clone, Debug)]
pub struct CallError {
    pub call: String,
    pub status: fmi2Status,
    pub log: Vec<LogLine>,
}

impl fmt::Display for CallError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} returned {}", self.call, status_name(self.status))?;
        for l in &self.log {
            write!(f, "\n    {l}")?;
        }
        Ok(())
    }
}

/// A value of a scalar variable.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// One Co-Simulation instance of an [`Fmu`].
pub struct Instance {
    pub fmu: Fmu,
    pub name: String,
    comp: fmi2Component,
    log: Box<LogBuffer>,
}

impl Instance {
    /// `fmi2Instantiate` (Co-Simulation, not visible) with the real logger.
    pub fn new(fmu: Fmu, name: &str, logging_on: bool, echo_log: bool) -> Result<Instance, String> {
        let log = Box::new(LogBuffer { echo: echo_log, ..Default::default() });
        let callbacks = fmi2CallbackFunctions {
            logger: Some(logger_pointer()),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*log as *const LogBuffer as *mut c_void,
        };
        let n = CString::new(name).map_err(|_| "NUL in instance name")?;
        let guid = CString::new(fmu.md.guid.as_str()).map_err(|_| "NUL in GUID")?;
        let uri = fmu.resource_uri().map(|u| CString::new(u).expect("encoded URI has no NUL"));
        let uri_ptr = uri.as_ref().map_or(std::ptr::null(), |u| u.as_ptr());
        // SAFETY: valid strings and callbacks; the FMU copies what it keeps (the layer
        // copies the callback struct; the LogBuffer box lives as long as the instance).
        let comp = unsafe {
            (fmu.fns.instantiate)(n.as_ptr(), fmi2CoSimulation, guid.as_ptr(), uri_ptr, &callbacks, fmi2False, if logging_on { fmi2True } else { fmi2False })
        };
        if comp.is_null() {
            let lines: Vec<String> = log.take().iter().map(|l| format!("\n    {l}")).collect();
            return Err(format!("fmi2Instantiate of {} returned NULL{}", fmu.md.model_identifier, lines.concat()));
        }
        Ok(Instance { fmu, name: name.to_string(), comp, log })
    }

    pub fn md(&self) -> &ModelDescription {
        &self.fmu.md
    }

    /// The messages logged since the last call, and empties the buffer.
    pub fn take_log(&self) -> Vec<LogLine> {
        self.log.take()
    }

    #[inline(always)]
    fn check(&self, call: impl FnOnce() -> String, status: fmi2Status) -> Result<fmi2Status, Box<CallError>> {
        if call_succeeded(status) {
            Ok(status)
        } else {
            Err(self.call_error(call, status))
        }
    }

    /// The error of a call that did not return `fmi2OK` (off the path of the calls that do).
    #[cold]
    #[inline(never)]
    fn call_error(&self, call: impl FnOnce() -> String, status: fmi2Status) -> Box<CallError> {
        // Boxed: a `Result<(), Box<CallError>>` is one register, which the calls of every
        // step return and test.
        Box::new(CallError { call: format!("{}: {}", self.name, call()), status, log: self.log.take() })
    }

    /// `fmi2SetDebugLogging(on, categories)`.
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Result<(), Box<CallError>> {
        let c: Vec<CString> = categories.iter().map(|s| CString::new(*s).expect("category without NUL")).collect();
        let p: Vec<fmi2String> = c.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: a live instance and an array of valid strings.
        let s = unsafe { (self.fmu.fns.set_debug_logging)(self.comp, on as fmi2Boolean, p.len(), p.as_ptr()) };
        self.check(|| "fmi2SetDebugLogging".into(), s).map(|_| ())
    }

    pub fn setup_experiment(&self, start: f64, stop: Option<f64>) -> Result<(), Box<CallError>> {
        // SAFETY: a live instance.
        let s = unsafe { (self.fmu.fns.setup_experiment)(self.comp, fmi2False, 0.0, start, stop.is_some() as fmi2Boolean, stop.unwrap_or(0.0)) };
        self.check(|| "fmi2SetupExperiment".into(), s).map(|_| ())
    }

    pub fn enter_initialization_mode(&self) -> Result<(), Box<CallError>> {
        // SAFETY: a live instance.
        let s = unsafe { (self.fmu.fns.enter_initialization_mode)(self.comp) };
        self.check(|| "fmi2EnterInitializationMode".into(), s).map(|_| ())
    }

    pub fn exit_initialization_mode(&self) -> Result<(), Box<CallError>> {
        // SAFETY: a live instance.
        let s = unsafe { (self.fmu.fns.exit_initialization_mode)(self.comp) };
        self.check(|| "fmi2ExitInitializationMode".into(), s).map(|_| ())
    }

    pub fn terminate(&self) -> Result<(), Box<CallError>> {
        // SAFETY: a live instance.
        let s = unsafe { (self.fmu.fns.terminate)(self.comp) };
        self.check(|| "fmi2Terminate".into(), s).map(|_| ())
    }

    /// `fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)`.
    #[inline]
    pub fn do_step(&self, t: f64, h: f64) -> Result<(), Box<CallError>> {
        // SAFETY: a live instance.
        let s = unsafe { (self.fmu.fns.do_step)(self.comp, t, h, fmi2True) };
        self.check(|| format!("fmi2DoStep(t = {t}, h = {h})"), s).map(|_| ())
    }

    #[inline]
    pub fn get_real(&self, vrs: &[fmi2ValueReference], out: &mut [f64]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: arrays of the given length.
        let s = unsafe { (self.fmu.fns.get_real)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check(|| "fmi2GetReal".into(), s).map(|_| ())
    }

    #[inline]
    pub fn get_integer(&self, vrs: &[fmi2ValueReference], out: &mut [i32]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: arrays of the given length.
        let s = unsafe { (self.fmu.fns.get_integer)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check(|| "fmi2GetInteger".into(), s).map(|_| ())
    }

    #[inline]
    pub fn get_boolean(&self, vrs: &[fmi2ValueReference], out: &mut [fmi2Boolean]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: arrays of the given length.
        let s = unsafe { (self.fmu.fns.get_boolean)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check(|| "fmi2GetBoolean".into(), s).map(|_| ())
    }

    pub fn get_string(&self, vrs: &[fmi2ValueReference]) -> Result<Vec<String>, Box<CallError>> {
        let mut p: Vec<fmi2String> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: arrays of the given length; the strings are copied right away.
        let s = unsafe { (self.fmu.fns.get_string)(self.comp, vrs.as_ptr(), vrs.len(), p.as_mut_ptr()) };
        self.check(|| "fmi2GetString".into(), s)?;
        Ok(p.iter().map(|&q| c_str_or(q, "")).collect())
    }

    #[inline]
    pub fn set_real(&self, vrs: &[fmi2ValueReference], v: &[f64]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), v.len());
        // SAFETY: arrays of the given length.
        let s = unsafe { (self.fmu.fns.set_real)(self.comp, vrs.as_ptr(), vrs.len(), v.as_ptr()) };
        self.check(|| "fmi2SetReal".into(), s).map(|_| ())
    }

    #[inline]
    pub fn set_integer(&self, vrs: &[fmi2ValueReference], v: &[i32]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), v.len());
        // SAFETY: arrays of the given length.
        let s = unsafe { (self.fmu.fns.set_integer)(self.comp, vrs.as_ptr(), vrs.len(), v.as_ptr()) };
        self.check(|| "fmi2SetInteger".into(), s).map(|_| ())
    }

    #[inline]
    pub fn set_boolean(&self, vrs: &[fmi2ValueReference], v: &[fmi2Boolean]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), v.len());
        // SAFETY: arrays of the given length.
        let s = unsafe { (self.fmu.fns.set_boolean)(self.comp, vrs.as_ptr(), vrs.len(), v.as_ptr()) };
        self.check(|| "fmi2SetBoolean".into(), s).map(|_| ())
    }

    pub fn set_string(&self, vrs: &[fmi2ValueReference], v: &[&str]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), v.len());
        let c: Vec<CString> = v.iter().map(|s| CString::new(*s).unwrap_or_default()).collect();
        let p: Vec<fmi2String> = c.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: arrays of the given length of valid strings.
        let s = unsafe { (self.fmu.fns.set_string)(self.comp, vrs.as_ptr(), vrs.len(), p.as_ptr()) };
        self.check(|| "fmi2SetString".into(), s).map(|_| ())
    }

    /// Reads one variable by name.
    pub fn get(&self, name: &str) -> Result<Value, String> {
        let v = self.md().variable(name).ok_or_else(|| format!("{}: no variable {name:?}", self.name))?.clone();
        let r = [v.value_reference];
        Ok(match v.ty {
            VarType::Real => {
                let mut x = [0.0];
                self.get_real(&r, &mut x).map_err(|e| e.to_string())?;
                Value::Real(x[0])
            }
            VarType::Integer | VarType::Enumeration => {
                let mut x = [0];
                self.get_integer(&r, &mut x).map_err(|e| e.to_string())?;
                Value::Integer(x[0])
            }
            VarType::Boolean => {
                let mut x = [0];
                self.get_boolean(&r, &mut x).map_err(|e| e.to_string())?;
                Value::Boolean(x[0] != 0)
            }
            VarType::String => Value::String(self.get_string(&r).map_err(|e| e.to_string())?.remove(0)),
        })
    }

    /// Sets one variable by name from its text (parsed by the variable's type).
    pub fn set_from_text(&self, name: &str, text: &str) -> Result<(), String> {
        let v = self.md().variable(name).ok_or_else(|| format!("{}: no variable {name:?}", self.name))?.clone();
        let r = [v.value_reference];
        let bad = |what: &str| format!("{name} is {} {}: cannot read {text:?} as {what}", v.ty, v.causality.name());
        match v.ty {
            VarType::Real => {
                let x: f64 = text.trim().parse().map_err(|_| bad("a number"))?;
                self.set_real(&r, &[x]).map_err(|e| e.to_string())
            }
            VarType::Integer | VarType::Enumeration => {
                let x: i32 = text.trim().parse().map_err(|_| bad("an integer"))?;
                self.set_integer(&r, &[x]).map_err(|e| e.to_string())
            }
            VarType::Boolean => {
                let x = match text.trim() {
                    "true" | "1" => fmi2True,
                    "false" | "0" => fmi2False,
                    _ => return Err(bad("a Boolean (true/false/1/0)")),
                };
                self.set_boolean(&r, &[x]).map_err(|e| e.to_string())
            }
            VarType::String => self.set_string(&r, &[text]).map_err(|e| e.to_string()),
        }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: the component is live and freed exactly once; the library (in self.fmu)
        // is closed only after this (fields drop after the body).
        unsafe { (self.fmu.fns.free_instance)(self.comp) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ok_and_warning_are_success_and_the_other_statuses_stop_the_run() {
        assert!(call_succeeded(fmi2Status::fmi2OK));
        assert!(call_succeeded(fmi2Status::fmi2Warning));
        for s in [fmi2Status::fmi2Discard, fmi2Status::fmi2Error, fmi2Status::fmi2Fatal, fmi2Status::fmi2Pending] {
            assert!(!call_succeeded(s), "{}", status_name(s));
        }
    }
}
