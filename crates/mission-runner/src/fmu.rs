//! One FMU as a master sees it: the `.fmu` archive extracted into a temporary directory
//! (or an already extracted directory), `modelDescription.xml` parsed into
//! name -> (value reference, type, causality), `binaries/linux64/<modelIdentifier>.so`
//! opened with [`libloading`], every `fmi2` function looked up as a typed symbol, and one
//! Co-Simulation instance driven through those pointers only.
//!
//! # FMI 2.0 and FMI 3.0
//!
//! [`Fmu`], [`Instance`] (and the master over them) are generic over the FMI version's C
//! API, an [`Api`]: [`Fmi2`] (the default: `Fmu::open`, `Instance::new`) and
//! [`crate::fmi3::Fmi3`] (FMI 3.0 Co-Simulation, `binaries/x86_64-linux/`,
//! `Fmu::<Fmi3>::load`). The version is a type, resolved once when the runner starts; every
//! call of the stepping loop is the plain call through the version's function pointer
//! (the FMI 2.0 loop's code is what it was before FMI 3.0 existed).
//!
//! # The logger
//!
//! `fmi2CallbackLogger` is a C variadic function (FMI 2.0, section 2.1.5); stable Rust can
//! call one but cannot define one. The runner's logger is `src/logger_shim.c` (compiled by
//! `build.rs`): it formats the message with `vsnprintf` and calls [`forward_log_message`]
//! with the formatted text, through the function pointer at the start of the instance's
//! component environment ([`LoggerEnv`]). Any format an FMU sends (`"%s"` as this project's
//! FMI layer does, or `"%s %d %g"`) is so read as the standard defines it.
//!
//! # Errors
//!
//! [`FmuError`] for opening, instantiating and addressing variables by name;
//! [`CallError`] for an FMI call that did not succeed: the call, its `fmi2Status` and the
//! messages the FMU logged meanwhile.

use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::fmt;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use fmi2_export::types::*;
use quick_xml::events::Event;
use quick_xml::{Reader, XmlVersion};

// ---- Errors -----------------------------------------------------------------------------

/// Why an FMU could not be opened or instantiated, or a variable not read or set by name.
/// The `Display` text is this error's own part; the cause, when there is one, is its
/// [`std::error::Error::source`] (the binary prints the chain as `outer: cause`).
#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    #[error("cannot create {}", path.display())]
    CreateTempDir { path: PathBuf, source: std::io::Error },
    #[error("cannot create a temporary directory")]
    NoTempDir,
    #[error("{}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
    #[error("{}: not a zip archive", path.display())]
    NotZip { path: PathBuf, source: zip::result::ZipError },
    #[error("{}: cannot extract", path.display())]
    Extract { path: PathBuf, source: zip::result::ZipError },
    #[error("{}", path.display())]
    ModelDescription { path: PathBuf, source: ModelDescriptionError },
    #[error("dlopen {}", path.display())]
    Load { path: PathBuf, source: libloading::Error },
    #[error("{}: symbol {symbol} not found", path.display())]
    MissingSymbol { path: PathBuf, symbol: &'static str, source: libloading::Error },
    #[error("{}: types platform {platform:?}, version {version:?} (expected \"default\", \"2.0\")", path.display())]
    Platform { path: PathBuf, platform: String, version: String },
    #[error("{}: {function}() returned {version:?} (expected {expected:?})", path.display())]
    Version { path: PathBuf, function: &'static str, version: String, expected: &'static str },
    #[error("{name} is {what}: the runner cannot {action} it")]
    Unsupported { name: String, what: &'static str, action: &'static str },
    #[error("NUL in the {what} {text:?}")]
    Nul { what: &'static str, text: String },
    #[error("{function} of {model_identifier} returned NULL{}", log_text(log))]
    InstantiateFailed { function: &'static str, model_identifier: String, log: Vec<LogLine> },
    #[error("{instance}: no variable {name:?}")]
    NoVariable { instance: String, name: String },
    #[error("{name} is {ty} {causality}: cannot read {text:?} as {expected}")]
    BadValue { name: String, ty: VarType, causality: &'static str, text: String, expected: &'static str },
    #[error(transparent)]
    Call(#[from] Box<CallError>),
}

/// The log lines of an error message, each on its own indented line.
fn log_text(log: &[LogLine]) -> String {
    log.iter().map(|l| format!("\n    {l}")).collect()
}

/// What is wrong with a `modelDescription.xml`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelDescriptionError {
    #[error("XML error at byte {position}: {message}")]
    Xml { position: u64, message: String },
    #[error("bad attribute: {0}")]
    Attribute(String),
    #[error("bad attribute value: {0}")]
    AttributeValue(String),
    #[error("{element} has no {attribute}")]
    MissingAttribute { element: &'static str, attribute: &'static str },
    #[error("ScalarVariable {0:?} has no type element")]
    NoTypeElement(Option<String>),
    #[error("two type elements in one ScalarVariable")]
    TwoTypeElements,
    #[error("unknown variable type element {0:?}")]
    UnknownType(String),
    #[error("{variable}: missing or bad valueReference")]
    BadValueReference { variable: String },
    #[error("{variable}: unknown causality {causality:?}")]
    UnknownCausality { variable: String, causality: String },
    #[error("ModelStructure: bad dependency index {0:?}")]
    BadDependency(String),
    #[error("not a Co-Simulation FMU (no CoSimulation element)")]
    NotCoSimulation,
    #[error("fmiVersion {found:?}, this master was asked to read FMI {expected}")]
    FmiVersion { found: String, expected: &'static str },
    #[error("variable {variable:?}: its type {element} is not one this master reads (FMI 3.0: Float64, Int32, UInt64, Boolean, String)")]
    UnsupportedType { variable: String, element: String },
    #[error("variable {0:?} is declared twice")]
    DuplicateVariable(String),
}

// ---- Temporary directory --------------------------------------------------------------

/// A directory removed (with its content) when dropped.
#[derive(Debug)]
pub struct TempDir(PathBuf);

impl TempDir {
    pub fn new(prefix: &str) -> Result<TempDir, FmuError> {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static COUNTER: AtomicUsize = AtomicUsize::new(0);
        let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.subsec_nanos());
        for _ in 0..100 {
            let n = COUNTER.fetch_add(1, Ordering::Relaxed);
            let p = std::env::temp_dir().join(format!("{prefix}-{}-{n}-{nanos}", std::process::id()));
            match std::fs::create_dir(&p) {
                Ok(()) => return Ok(TempDir(p)),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => return Err(FmuError::CreateTempDir { path: p, source: e }),
            }
        }
        Err(FmuError::NoTempDir)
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
    /// FMI 3.0 `UInt64` (the plant's structural row counts): read from the description, never
    /// connected, read or set by the runner.
    UInt64,
}

impl fmt::Display for VarType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Enumeration => "Enumeration",
            VarType::UInt64 => "UInt64",
        })
    }
}

/// `causality` of a scalar variable: the FMI layer's own type.
pub use fmi2_export::Causality;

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
    /// The number of `<Dimension>`s of an FMI 3.0 array variable (0: a scalar, always in
    /// FMI 2.0). The runner connects, reads and sets scalars only.
    pub dimensions: usize,
}

impl ScalarVariable {
    /// Whether the runner can connect, read and set it: a scalar of a type it calls.
    pub fn is_scalar_value(&self) -> bool {
        self.dimensions == 0 && self.ty != VarType::UInt64
    }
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

pub(crate) fn attributes(e: &quick_xml::events::BytesStart) -> Result<HashMap<String, String>, ModelDescriptionError> {
    let mut m = HashMap::new();
    for a in e.attributes() {
        let a = a.map_err(|err| ModelDescriptionError::Attribute(err.to_string()))?;
        let v = a
            .normalized_value(XmlVersion::Implicit1_0)
            .map_err(|err| ModelDescriptionError::AttributeValue(err.to_string()))?;
        m.insert(a.key.as_ref().to_string(), v.into_owned());
    }
    Ok(m)
}

impl ModelDescription {
    /// Parses the text of a `modelDescription.xml`.
    pub fn parse(xml: &str) -> Result<ModelDescription, ModelDescriptionError> {
        let mut r = Reader::from_str(xml);
        let mut md = ModelDescription::default();
        let mut path: Vec<String> = Vec::new();
        // The ScalarVariable being read (its attributes) until its type element arrives.
        let mut pending: Option<HashMap<String, String>> = None;
        // ModelStructure/Outputs: each output's `dependencies` (1-based variable indices;
        // `None`: the attribute is absent).
        let mut output_dependencies: Vec<Option<Vec<usize>>> = Vec::new();
        loop {
            let ev = r
                .read_event()
                .map_err(|e| ModelDescriptionError::Xml { position: r.buffer_position(), message: e.to_string() })?;
            let (e, empty) = match &ev {
                Event::Start(e) => (e.clone(), false),
                Event::Empty(e) => (e.clone(), true),
                Event::End(_) => {
                    if path.pop().as_deref() == Some("ScalarVariable") {
                        if let Some(a) = pending.take() {
                            return Err(ModelDescriptionError::NoTypeElement(a.get("name").cloned()));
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
                    if md.fmi_version != "2.0" {
                        return Err(ModelDescriptionError::FmiVersion { found: md.fmi_version, expected: "2.0" });
                    }
                    md.model_name = a.get("modelName").cloned().unwrap_or_default();
                    md.guid = a.get("guid").cloned().ok_or(ModelDescriptionError::MissingAttribute {
                        element: "fmiModelDescription",
                        attribute: "guid",
                    })?;
                }
                ("fmiModelDescription", "CoSimulation") => {
                    md.model_identifier =
                        a.get("modelIdentifier").cloned().ok_or(ModelDescriptionError::MissingAttribute {
                            element: "CoSimulation",
                            attribute: "modelIdentifier",
                        })?;
                }
                ("LogCategories", "Category") => md.log_categories.extend(a.get("name").cloned()),
                ("fmiModelDescription", "DefaultExperiment") => {
                    md.default_step = a.get("stepSize").and_then(|s| s.parse().ok())
                }
                ("Outputs", "Unknown") if path.iter().rev().nth(1).map(String::as_str) == Some("ModelStructure") => {
                    let deps = match a.get("dependencies") {
                        None => None,
                        Some(text) => Some(
                            text.split_whitespace()
                                .map(|i| {
                                    i.parse::<usize>().map_err(|_| ModelDescriptionError::BadDependency(i.to_string()))
                                })
                                .collect::<Result<Vec<_>, _>>()?,
                        ),
                    };
                    output_dependencies.push(deps);
                }
                ("ModelVariables", "ScalarVariable") => {
                    if empty {
                        return Err(ModelDescriptionError::NoTypeElement(a.get("name").cloned()));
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
                        other => return Err(ModelDescriptionError::UnknownType(other.to_string())),
                    };
                    let sv = pending.take().ok_or(ModelDescriptionError::TwoTypeElements)?;
                    let var_name = sv.get("name").cloned().ok_or(ModelDescriptionError::MissingAttribute {
                        element: "ScalarVariable",
                        attribute: "name",
                    })?;
                    let vr = sv
                        .get("valueReference")
                        .and_then(|v| v.parse().ok())
                        .ok_or_else(|| ModelDescriptionError::BadValueReference { variable: var_name.clone() })?;
                    let causality_text = sv.get("causality").map_or("local", String::as_str);
                    let causality =
                        Causality::parse(causality_text).ok_or_else(|| ModelDescriptionError::UnknownCausality {
                            variable: var_name.clone(),
                            causality: causality_text.to_string(),
                        })?;
                    md.variables.push(ScalarVariable {
                        name: var_name,
                        value_reference: vr,
                        ty,
                        causality,
                        variability: sv.get("variability").cloned().unwrap_or_else(|| "continuous".into()),
                        start: a.get("start").cloned(),
                        unit: a.get("unit").cloned(),
                        dimensions: 0,
                    });
                }
                _ => {}
            }
            if !empty {
                path.push(name);
            }
        }
        if md.model_identifier.is_empty() {
            return Err(ModelDescriptionError::NotCoSimulation);
        }
        md.index_names()?;
        let has_inputs = md.with_causality(Causality::Input).next().is_some();
        let is_input = |i: &usize| md.variables.get(i.wrapping_sub(1)).is_some_and(|v| v.causality == Causality::Input);
        md.feedthrough = output_dependencies.iter().any(|d| match d {
            None => has_inputs,
            Some(list) => list.iter().any(is_input),
        });
        Ok(md)
    }

    /// Fills the name index; a name declared twice is an error.
    pub(crate) fn index_names(&mut self) -> Result<(), ModelDescriptionError> {
        for (i, v) in self.variables.iter().enumerate() {
            if self.by_name.insert(v.name.clone(), i).is_some() {
                return Err(ModelDescriptionError::DuplicateVariable(v.name.clone()));
            }
        }
        Ok(())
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
type FnInstantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type FnFree = unsafe extern "C" fn(fmi2Component);
type FnSetup =
    unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status;
type FnComp = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type FnGetReal = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status;
type FnGetInteger =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Integer) -> fmi2Status;
type FnGetBoolean =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Boolean) -> fmi2Status;
type FnGetString = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2String) -> fmi2Status;
type FnSetReal = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Real) -> fmi2Status;
type FnSetInteger =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer) -> fmi2Status;
type FnSetBoolean =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Boolean) -> fmi2Status;
type FnSetString =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2String) -> fmi2Status;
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
type FnSetInputDerivs = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
    *const fmi2Real,
) -> fmi2Status;
type FnGetOutputDerivs = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
    *mut fmi2Real,
) -> fmi2Status;
type FnDoStep = unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
type FnGetStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Status) -> fmi2Status;
type FnGetRealStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Real) -> fmi2Status;
type FnGetIntegerStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status;
type FnGetBooleanStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status;
type FnGetStringStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2String) -> fmi2Status;

/// Every function of the FMI 2.0 Co-Simulation interface (common and CS-specific), looked
/// up in the shared library. The master uses a subset; all are required to exist, as the
/// standard requires of a Co-Simulation FMU.
///
/// The pointers are private to this module and used only through the [`Fmu`] that holds
/// them next to the library they point into, which it closes only when dropped (and an
/// [`Instance`] holds its `Fmu`): a pointer never outlives its library.
#[allow(dead_code)]
pub struct Functions {
    get_types_platform: FnStr,
    get_version: FnStr,
    set_debug_logging: FnSetDebugLogging,
    instantiate: FnInstantiate,
    free_instance: FnFree,
    setup_experiment: FnSetup,
    enter_initialization_mode: FnComp,
    exit_initialization_mode: FnComp,
    terminate: FnComp,
    reset: FnComp,
    get_real: FnGetReal,
    get_integer: FnGetInteger,
    get_boolean: FnGetBoolean,
    get_string: FnGetString,
    set_real: FnSetReal,
    set_integer: FnSetInteger,
    set_boolean: FnSetBoolean,
    set_string: FnSetString,
    get_fmu_state: FnGetState,
    set_fmu_state: FnSetState,
    free_fmu_state: FnFreeState,
    serialized_fmu_state_size: FnStateSize,
    serialize_fmu_state: FnSerialize,
    deserialize_fmu_state: FnDeserialize,
    get_directional_derivative: FnDirDeriv,
    set_real_input_derivatives: FnSetInputDerivs,
    get_real_output_derivatives: FnGetOutputDerivs,
    do_step: FnDoStep,
    cancel_step: FnComp,
    get_status: FnGetStatus,
    get_real_status: FnGetRealStatus,
    get_integer_status: FnGetIntegerStatus,
    get_boolean_status: FnGetBooleanStatus,
    get_string_status: FnGetStringStatus,
}

/// Opens the shared library of an FMU (`RTLD_NOW | RTLD_LOCAL`: every symbol resolved at
/// once, none made visible to the other FMU's library).
pub(crate) fn open_library(path: &Path) -> Result<libloading::Library, FmuError> {
    // SAFETY: loading runs the library's initialisers; an FMU's library is trusted code
    // the master is about to call anyway.
    let lib = unsafe { libloading::os::unix::Library::open(Some(path), libc::RTLD_NOW | libc::RTLD_LOCAL) }
        .map_err(|e| FmuError::Load { path: path.to_path_buf(), source: e })?;
    Ok(lib.into())
}

/// The address of the function `name` (NUL-terminated) as the function pointer type `T`.
///
/// # Safety
/// `T` must be the C type of the symbol, and the pointer must not be called after `lib`
/// is closed ([`Functions`]).
pub(crate) unsafe fn symbol<T: Copy>(
    lib: &libloading::Library,
    path: &Path,
    name: &'static str,
) -> Result<T, FmuError> {
    let missing =
        |e| FmuError::MissingSymbol { path: path.to_path_buf(), symbol: name.trim_end_matches('\0'), source: e };
    // SAFETY: the caller guarantees that T is the symbol's type.
    let s: libloading::Symbol<T> = unsafe { lib.get(name.as_bytes()) }.map_err(missing)?;
    Ok(*s)
}

impl Functions {
    /// Looks up every function of the interface in `lib`.
    fn load(lib: &libloading::Library, path: &Path) -> Result<Functions, FmuError> {
        // SAFETY: every type below is the one of fmi2FunctionTypes.h for that name; the
        // pointers are kept with the library (see [`Functions`]).
        unsafe {
            Ok(Functions {
                get_types_platform: symbol(lib, path, "fmi2GetTypesPlatform\0")?,
                get_version: symbol(lib, path, "fmi2GetVersion\0")?,
                set_debug_logging: symbol(lib, path, "fmi2SetDebugLogging\0")?,
                instantiate: symbol(lib, path, "fmi2Instantiate\0")?,
                free_instance: symbol(lib, path, "fmi2FreeInstance\0")?,
                setup_experiment: symbol(lib, path, "fmi2SetupExperiment\0")?,
                enter_initialization_mode: symbol(lib, path, "fmi2EnterInitializationMode\0")?,
                exit_initialization_mode: symbol(lib, path, "fmi2ExitInitializationMode\0")?,
                terminate: symbol(lib, path, "fmi2Terminate\0")?,
                reset: symbol(lib, path, "fmi2Reset\0")?,
                get_real: symbol(lib, path, "fmi2GetReal\0")?,
                get_integer: symbol(lib, path, "fmi2GetInteger\0")?,
                get_boolean: symbol(lib, path, "fmi2GetBoolean\0")?,
                get_string: symbol(lib, path, "fmi2GetString\0")?,
                set_real: symbol(lib, path, "fmi2SetReal\0")?,
                set_integer: symbol(lib, path, "fmi2SetInteger\0")?,
                set_boolean: symbol(lib, path, "fmi2SetBoolean\0")?,
                set_string: symbol(lib, path, "fmi2SetString\0")?,
                get_fmu_state: symbol(lib, path, "fmi2GetFMUstate\0")?,
                set_fmu_state: symbol(lib, path, "fmi2SetFMUstate\0")?,
                free_fmu_state: symbol(lib, path, "fmi2FreeFMUstate\0")?,
                serialized_fmu_state_size: symbol(lib, path, "fmi2SerializedFMUstateSize\0")?,
                serialize_fmu_state: symbol(lib, path, "fmi2SerializeFMUstate\0")?,
                deserialize_fmu_state: symbol(lib, path, "fmi2DeSerializeFMUstate\0")?,
                get_directional_derivative: symbol(lib, path, "fmi2GetDirectionalDerivative\0")?,
                set_real_input_derivatives: symbol(lib, path, "fmi2SetRealInputDerivatives\0")?,
                get_real_output_derivatives: symbol(lib, path, "fmi2GetRealOutputDerivatives\0")?,
                do_step: symbol(lib, path, "fmi2DoStep\0")?,
                cancel_step: symbol(lib, path, "fmi2CancelStep\0")?,
                get_status: symbol(lib, path, "fmi2GetStatus\0")?,
                get_real_status: symbol(lib, path, "fmi2GetRealStatus\0")?,
                get_integer_status: symbol(lib, path, "fmi2GetIntegerStatus\0")?,
                get_boolean_status: symbol(lib, path, "fmi2GetBooleanStatus\0")?,
                get_string_status: symbol(lib, path, "fmi2GetStringStatus\0")?,
            })
        }
    }
}

// ---- The FMI version --------------------------------------------------------------------

/// The names of the calls an [`Instance`] makes, as its errors quote them.
#[derive(Clone, Copy, Debug)]
pub struct CallNames {
    pub instantiate: &'static str,
    pub set_debug_logging: &'static str,
    pub setup_experiment: &'static str,
    pub enter_initialization_mode: &'static str,
    pub exit_initialization_mode: &'static str,
    pub terminate: &'static str,
    pub do_step: &'static str,
    pub get_real: &'static str,
    pub get_integer: &'static str,
    pub get_boolean: &'static str,
    pub get_string: &'static str,
    pub set_real: &'static str,
    pub set_integer: &'static str,
    pub set_boolean: &'static str,
    pub set_string: &'static str,
}

/// One FMI version's Co-Simulation C API, as an [`Instance`] calls it: its model
/// description, where its library lies, its function table and one method per call. The
/// statuses are returned as `fmi2Status` (FMI 3.0's five statuses have the same numbers,
/// [`Api::status_name`] names them in the version's words).
///
/// # Safety (of the `unsafe` methods)
/// `fns` is the table [`Api::load`] made from a library that is still open, `comp` a live
/// instance that [`Api::instantiate`] returned from it, and every pointer and length
/// describes valid arrays of that length.
pub trait Api: Sized + 'static {
    /// The `fmiVersion` the model description must declare.
    const FMI_VERSION: &'static str;
    /// The directory under `binaries/` of this platform's library.
    const PLATFORM_DIR: &'static str;
    const NAMES: CallNames;
    /// The function pointers, kept next to the library they point into ([`Fmu`]).
    type Functions;
    fn parse_model_description(xml: &str) -> Result<ModelDescription, ModelDescriptionError>;
    /// Looks up every function the runner calls.
    fn load(lib: &libloading::Library, path: &Path) -> Result<Self::Functions, FmuError>;
    /// Checks the version (and platform) the library reports of itself.
    fn check_library(fns: &Self::Functions, path: &Path) -> Result<(), FmuError>;
    fn status_name(s: fmi2Status) -> &'static str;
    /// The instance, NULL if the FMU refused; `env` is the instance's [`LoggerEnv`]
    /// (`componentEnvironment` / `instanceEnvironment`) and lives as long as the instance.
    ///
    /// # Safety
    /// See the trait.
    unsafe fn instantiate(
        fns: &Self::Functions,
        name: &CStr,
        token: &CStr,
        fmu_dir: &Path,
        env: *mut c_void,
        logging_on: bool,
    ) -> *mut c_void;
    /// # Safety
    /// See the trait; `comp` is not used afterwards.
    unsafe fn free_instance(fns: &Self::Functions, comp: *mut c_void);
    /// # Safety
    /// See the trait.
    unsafe fn set_debug_logging(fns: &Self::Functions, comp: *mut c_void, on: bool, cats: &[fmi2String]) -> fmi2Status;
    /// FMI 2.0's `fmi2SetupExperiment`; FMI 3.0 has none (the values go with
    /// [`Api::enter_initialization_mode`]): `None`, no call made.
    ///
    /// # Safety
    /// See the trait.
    unsafe fn setup_experiment(
        fns: &Self::Functions,
        comp: *mut c_void,
        start: f64,
        stop: Option<f64>,
    ) -> Option<fmi2Status>;
    /// # Safety
    /// See the trait.
    unsafe fn enter_initialization_mode(
        fns: &Self::Functions,
        comp: *mut c_void,
        start: f64,
        stop: Option<f64>,
    ) -> fmi2Status;
    /// # Safety
    /// See the trait.
    unsafe fn exit_initialization_mode(fns: &Self::Functions, comp: *mut c_void) -> fmi2Status;
    /// # Safety
    /// See the trait.
    unsafe fn terminate(fns: &Self::Functions, comp: *mut c_void) -> fmi2Status;
    /// One communication step from `t` of `h` (no FMU state is set back before `t`).
    ///
    /// # Safety
    /// See the trait.
    unsafe fn do_step(fns: &Self::Functions, comp: *mut c_void, t: f64, h: f64) -> fmi2Status;
    /// # Safety
    /// See the trait.
    unsafe fn get_real(fns: &Self::Functions, comp: *mut c_void, vrs: &[u32], out: &mut [f64]) -> fmi2Status;
    /// # Safety
    /// See the trait.
    unsafe fn get_integer(fns: &Self::Functions, comp: *mut c_void, vrs: &[u32], out: &mut [i32]) -> fmi2Status;
    /// # Safety
    /// See the trait.
    unsafe fn get_boolean(fns: &Self::Functions, comp: *mut c_void, vrs: &[u32], out: &mut [fmi2Boolean])
        -> fmi2Status;
    /// # Safety
    /// See the trait; the strings are valid until the next call on the instance.
    unsafe fn get_string(fns: &Self::Functions, comp: *mut c_void, vrs: &[u32], out: &mut [fmi2String]) -> fmi2Status;
    /// # Safety
    /// See the trait.
    unsafe fn set_real(fns: &Self::Functions, comp: *mut c_void, vrs: &[u32], v: &[f64]) -> fmi2Status;
    /// # Safety
    /// See the trait.
    unsafe fn set_integer(fns: &Self::Functions, comp: *mut c_void, vrs: &[u32], v: &[i32]) -> fmi2Status;
    /// # Safety
    /// See the trait.
    unsafe fn set_boolean(fns: &Self::Functions, comp: *mut c_void, vrs: &[u32], v: &[fmi2Boolean]) -> fmi2Status;
    /// # Safety
    /// See the trait; the strings are NUL-terminated.
    unsafe fn set_string(fns: &Self::Functions, comp: *mut c_void, vrs: &[u32], v: &[fmi2String]) -> fmi2Status;
}

/// FMI 2.0 Co-Simulation (`binaries/linux64/`, every `fmi2` function looked up).
#[derive(Clone, Copy, Debug)]
pub struct Fmi2;

impl Api for Fmi2 {
    const FMI_VERSION: &'static str = "2.0";
    const PLATFORM_DIR: &'static str = "linux64";
    const NAMES: CallNames = CallNames {
        instantiate: "fmi2Instantiate",
        set_debug_logging: "fmi2SetDebugLogging",
        setup_experiment: "fmi2SetupExperiment",
        enter_initialization_mode: "fmi2EnterInitializationMode",
        exit_initialization_mode: "fmi2ExitInitializationMode",
        terminate: "fmi2Terminate",
        do_step: "fmi2DoStep",
        get_real: "fmi2GetReal",
        get_integer: "fmi2GetInteger",
        get_boolean: "fmi2GetBoolean",
        get_string: "fmi2GetString",
        set_real: "fmi2SetReal",
        set_integer: "fmi2SetInteger",
        set_boolean: "fmi2SetBoolean",
        set_string: "fmi2SetString",
    };
    type Functions = Functions;

    fn parse_model_description(xml: &str) -> Result<ModelDescription, ModelDescriptionError> {
        ModelDescription::parse(xml)
    }
    fn load(lib: &libloading::Library, path: &Path) -> Result<Functions, FmuError> {
        Functions::load(lib, path)
    }
    fn check_library(fns: &Functions, path: &Path) -> Result<(), FmuError> {
        // SAFETY: both return static NUL-terminated strings.
        let (platform, version) =
            unsafe { (c_str_or((fns.get_types_platform)(), ""), c_str_or((fns.get_version)(), "")) };
        if platform != "default" || version != "2.0" {
            return Err(FmuError::Platform { path: path.to_path_buf(), platform, version });
        }
        Ok(())
    }
    fn status_name(s: fmi2Status) -> &'static str {
        status_name(s)
    }
    unsafe fn instantiate(
        fns: &Functions,
        name: &CStr,
        token: &CStr,
        fmu_dir: &Path,
        env: *mut c_void,
        logging_on: bool,
    ) -> *mut c_void {
        let callbacks = fmi2CallbackFunctions {
            logger: Some(LOGGER),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: env,
        };
        let uri = resource_uri(fmu_dir).map(|u| CString::new(u).expect("encoded URI has no NUL"));
        let uri_ptr = uri.as_ref().map_or(std::ptr::null(), |u| u.as_ptr());
        // SAFETY: valid strings and callbacks; the FMU copies what it keeps (the layer
        // copies the callback struct; the LoggerEnv box lives as long as the instance).
        unsafe {
            (fns.instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                token.as_ptr(),
                uri_ptr,
                &callbacks,
                fmi2False,
                if logging_on { fmi2True } else { fmi2False },
            )
        }
    }
    #[inline(always)]
    unsafe fn free_instance(fns: &Functions, comp: *mut c_void) {
        unsafe { (fns.free_instance)(comp) }
    }
    unsafe fn set_debug_logging(fns: &Functions, comp: *mut c_void, on: bool, cats: &[fmi2String]) -> fmi2Status {
        unsafe { (fns.set_debug_logging)(comp, on as fmi2Boolean, cats.len(), cats.as_ptr()) }
    }
    unsafe fn setup_experiment(
        fns: &Functions,
        comp: *mut c_void,
        start: f64,
        stop: Option<f64>,
    ) -> Option<fmi2Status> {
        Some(unsafe {
            (fns.setup_experiment)(comp, fmi2False, 0.0, start, stop.is_some() as fmi2Boolean, stop.unwrap_or(0.0))
        })
    }
    unsafe fn enter_initialization_mode(fns: &Functions, comp: *mut c_void, _: f64, _: Option<f64>) -> fmi2Status {
        unsafe { (fns.enter_initialization_mode)(comp) }
    }
    unsafe fn exit_initialization_mode(fns: &Functions, comp: *mut c_void) -> fmi2Status {
        unsafe { (fns.exit_initialization_mode)(comp) }
    }
    unsafe fn terminate(fns: &Functions, comp: *mut c_void) -> fmi2Status {
        unsafe { (fns.terminate)(comp) }
    }
    #[inline(always)]
    unsafe fn do_step(fns: &Functions, comp: *mut c_void, t: f64, h: f64) -> fmi2Status {
        unsafe { (fns.do_step)(comp, t, h, fmi2True) }
    }
    #[inline(always)]
    unsafe fn get_real(fns: &Functions, comp: *mut c_void, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        unsafe { (fns.get_real)(comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    #[inline(always)]
    unsafe fn get_integer(fns: &Functions, comp: *mut c_void, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        unsafe { (fns.get_integer)(comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    #[inline(always)]
    unsafe fn get_boolean(fns: &Functions, comp: *mut c_void, vrs: &[u32], out: &mut [fmi2Boolean]) -> fmi2Status {
        unsafe { (fns.get_boolean)(comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    #[inline(always)]
    unsafe fn get_string(fns: &Functions, comp: *mut c_void, vrs: &[u32], out: &mut [fmi2String]) -> fmi2Status {
        unsafe { (fns.get_string)(comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    #[inline(always)]
    unsafe fn set_real(fns: &Functions, comp: *mut c_void, vrs: &[u32], v: &[f64]) -> fmi2Status {
        unsafe { (fns.set_real)(comp, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    #[inline(always)]
    unsafe fn set_integer(fns: &Functions, comp: *mut c_void, vrs: &[u32], v: &[i32]) -> fmi2Status {
        unsafe { (fns.set_integer)(comp, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    #[inline(always)]
    unsafe fn set_boolean(fns: &Functions, comp: *mut c_void, vrs: &[u32], v: &[fmi2Boolean]) -> fmi2Status {
        unsafe { (fns.set_boolean)(comp, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    #[inline(always)]
    unsafe fn set_string(fns: &Functions, comp: *mut c_void, vrs: &[u32], v: &[fmi2String]) -> fmi2Status {
        unsafe { (fns.set_string)(comp, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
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

fn status_from_i32(s: c_int) -> &'static str {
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

/// Where the logger puts the messages of one instance (inside its component environment,
/// [`LoggerEnv`]). Keeps the last [`LogBuffer::KEEP`] lines; echoes every line to stderr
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
    pub(crate) fn push(&self, line: LogLine) {
        // Warnings are printed whatever `echo` says: the call that logged one succeeds
        // ([`call_succeeded`]), so no error report would show it.
        if self.echo || matches!(line.status, "fmi2Warning" | "fmi3Warning") {
            // Not eprintln!: this runs inside the C logger, where a panic (a closed stderr)
            // would abort the process.
            let _ = writeln!(std::io::stderr(), "{line}");
        }
        if let Ok(mut l) = self.lines.lock() {
            if l.len() == Self::KEEP {
                l.pop_front();
            }
            l.push_back(line);
        }
    }
}

pub(crate) fn c_str_or(p: *const c_char, default: &str) -> String {
    if p.is_null() {
        default.to_string()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The Rust side of the logger, which the C shim calls with the formatted text.
type ForwardFn = unsafe extern "C" fn(
    env: *const c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
);

/// The component environment an [`Instance`] registers: the shim (`src/logger_shim.c`,
/// `struct mission_runner_logger_env`, whose layout the first field matches) calls
/// `forward(env, instance, status, category, formatted message)`.
#[repr(C)]
pub(crate) struct LoggerEnv {
    forward: ForwardFn,
    pub(crate) buffer: LogBuffer,
    /// The instance's name (FMI 3.0's log callback does not pass it).
    pub(crate) instance: String,
}

extern "C" {
    /// `src/logger_shim.c`: the `fmi2CallbackLogger` registered with every instance. It
    /// formats `message` with the variadic arguments (`vsnprintf`) and calls the
    /// [`LoggerEnv`]'s `forward` with the text; `env` must be NULL or a live [`LoggerEnv`].
    fn mission_runner_fmi2_logger(
        env: fmi2ComponentEnvironment,
        instance: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}

/// Where the shim sends a formatted message: the [`LogBuffer`] of the [`LoggerEnv`] `env`.
///
/// # Safety
/// `env` is a live [`LoggerEnv`]; the strings are NULL or NUL-terminated.
unsafe extern "C" fn forward_log_message(
    env: *const c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: see the function's contract; the shim passes the env it was given.
    let env = unsafe { &*(env as *const LoggerEnv) };
    env.buffer.push(LogLine {
        instance: c_str_or(instance, "?"),
        status: status_from_i32(status),
        category: c_str_or(category, ""),
        message: c_str_or(message, ""),
    });
}

impl LoggerEnv {
    pub(crate) fn new(echo: bool, instance: &str) -> Box<LoggerEnv> {
        Box::new(LoggerEnv {
            forward: forward_log_message,
            buffer: LogBuffer { echo, ..Default::default() },
            instance: instance.to_string(),
        })
    }
    /// The pointer registered as `componentEnvironment` (valid while the box lives).
    pub(crate) fn as_env(&self) -> fmi2ComponentEnvironment {
        self as *const LoggerEnv as *mut c_void
    }
}

/// The logger registered with every instance (see the module documentation).
const LOGGER: fmi2CallbackLogger = mission_runner_fmi2_logger;
// ---- A loaded FMU -----------------------------------------------------------------------

/// An FMU opened from a `.fmu` archive or an extracted directory: model description,
/// library and functions. Holds the temporary directory (if any) until dropped.
pub struct Fmu<A: Api = Fmi2> {
    pub md: ModelDescription,
    pub dir: PathBuf,
    /// Pointers into `lib`, which is closed only when the `Fmu` is dropped.
    fns: A::Functions,
    // Field order: the library is closed before the temporary directory is removed.
    _lib: libloading::Library,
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

/// The `fmuResourceLocation` URI of `dir/resources` (`None` without one).
fn resource_uri(dir: &Path) -> Option<String> {
    let abs = std::fs::canonicalize(dir.join("resources")).ok()?;
    Some(percent_encode_path(&abs))
}

impl Fmu<Fmi2> {
    /// Opens the FMI 2.0 FMU `path`: a `.fmu` file (extracted into a temporary directory)
    /// or a directory with the extracted layout (`modelDescription.xml`,
    /// `binaries/linux64/<Id>.so`, `resources/`).
    pub fn open(path: &Path) -> Result<Fmu, FmuError> {
        Fmu::load(path)
    }
}

impl<A: Api> Fmu<A> {
    /// Opens `path` as an FMU of the FMI version `A`: a `.fmu` file or an extracted
    /// directory, the library under `binaries/<A::PLATFORM_DIR>/`.
    pub fn load(path: &Path) -> Result<Fmu<A>, FmuError> {
        let (dir, tmp) = if path.is_dir() {
            (path.to_path_buf(), None)
        } else {
            let stem = path.file_stem().map_or("fmu".into(), |s| s.to_string_lossy().into_owned());
            let tmp = TempDir::new(&format!("mission-runner-{stem}"))?;
            let file = std::fs::File::open(path).map_err(|e| FmuError::Io { path: path.to_path_buf(), source: e })?;
            let mut archive =
                zip::ZipArchive::new(file).map_err(|e| FmuError::NotZip { path: path.to_path_buf(), source: e })?;
            archive.extract(tmp.path()).map_err(|e| FmuError::Extract { path: path.to_path_buf(), source: e })?;
            (tmp.path().to_path_buf(), Some(tmp))
        };
        let md_path = dir.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&md_path).map_err(|e| FmuError::Io { path: md_path.clone(), source: e })?;
        let md = A::parse_model_description(&xml)
            .map_err(|e| FmuError::ModelDescription { path: md_path.clone(), source: e })?;
        let so = dir.join("binaries").join(A::PLATFORM_DIR).join(format!("{}.so", md.model_identifier));
        let lib = open_library(&so)?;
        let fns = A::load(&lib, &so)?;
        A::check_library(&fns, &so)?;
        Ok(Fmu { md, dir, fns, _lib: lib, _tmp: tmp })
    }

    /// The `fmuResourceLocation` URI of the FMU's `resources/` directory.
    pub fn resource_uri(&self) -> Option<String> {
        resource_uri(&self.dir)
    }
}

/// The error of an FMI call that did not succeed ([`call_succeeded`]): the call (`"<instance>:
/// <function>"`, with the arguments of a DoStep), its `fmi2Status` and the messages the FMU
/// logged meanwhile.
#[derive(Clone, Debug)]
pub struct CallError {
    pub call: String,
    /// The status (an FMI 3.0 status as the `fmi2Status` of the same number).
    pub status: fmi2Status,
    /// The status's name in the FMI version of the call (`fmi3Error`).
    pub status_name: &'static str,
    pub log: Vec<LogLine>,
}

impl fmt::Display for CallError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} returned {}", self.call, self.status_name)?;
        for l in &self.log {
            write!(f, "\n    {l}")?;
        }
        Ok(())
    }
}

impl std::error::Error for CallError {}

/// A value of a scalar variable.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// One Co-Simulation instance of an [`Fmu`].
pub struct Instance<A: Api = Fmi2> {
    pub fmu: Fmu<A>,
    pub name: String,
    comp: *mut c_void,
    /// The component environment of `comp` (its logger's buffer); boxed, so that the
    /// pointer the FMU keeps stays valid while the instance lives.
    log: Box<LoggerEnv>,
    /// The start and stop time of [`Instance::setup_experiment`], which FMI 3.0 passes to
    /// its `fmi3EnterInitializationMode`.
    experiment: std::cell::Cell<(f64, Option<f64>)>,
}

impl Instance<Fmi2> {
    /// `fmi2Instantiate` (Co-Simulation, not visible) with the real logger.
    pub fn new(fmu: Fmu, name: &str, logging_on: bool, echo_log: bool) -> Result<Instance, FmuError> {
        Instance::instantiate(fmu, name, logging_on, echo_log)
    }
}

impl<A: Api> Instance<A> {
    /// The version's Co-Simulation instantiation (not visible) with the real logger.
    pub fn instantiate(fmu: Fmu<A>, name: &str, logging_on: bool, echo_log: bool) -> Result<Instance<A>, FmuError> {
        let log = LoggerEnv::new(echo_log, name);
        let nul = |what, text: &str| FmuError::Nul { what, text: text.to_string() };
        let n = CString::new(name).map_err(|_| nul("instance name", name))?;
        let guid = CString::new(fmu.md.guid.as_str()).map_err(|_| nul("GUID", &fmu.md.guid))?;
        // SAFETY: valid strings; the LoggerEnv box lives as long as the instance.
        let comp = unsafe { A::instantiate(&fmu.fns, &n, &guid, &fmu.dir, log.as_env(), logging_on) };
        if comp.is_null() {
            return Err(FmuError::InstantiateFailed {
                function: A::NAMES.instantiate,
                model_identifier: fmu.md.model_identifier.clone(),
                log: log.buffer.take(),
            });
        }
        Ok(Instance { fmu, name: name.to_string(), comp, log, experiment: std::cell::Cell::new((0.0, None)) })
    }

    pub fn md(&self) -> &ModelDescription {
        &self.fmu.md
    }

    /// The messages logged since the last call, and empties the buffer.
    pub fn take_log(&self) -> Vec<LogLine> {
        self.log.buffer.take()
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
        Box::new(CallError {
            call: format!("{}: {}", self.name, call()),
            status,
            status_name: A::status_name(status),
            log: self.log.buffer.take(),
        })
    }

    /// `fmi2SetDebugLogging(on, categories)` (`fmi3SetDebugLogging`).
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Result<(), Box<CallError>> {
        let c: Vec<CString> = categories.iter().map(|s| CString::new(*s).expect("category without NUL")).collect();
        let p: Vec<fmi2String> = c.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: a live instance and an array of valid strings.
        let s = unsafe { A::set_debug_logging(&self.fmu.fns, self.comp, on, &p) };
        self.check(|| A::NAMES.set_debug_logging.into(), s).map(|_| ())
    }

    /// `fmi2SetupExperiment(start, stop)`; with FMI 3.0 the times are kept for
    /// [`Instance::enter_initialization_mode`] (no call).
    pub fn setup_experiment(&self, start: f64, stop: Option<f64>) -> Result<(), Box<CallError>> {
        self.experiment.set((start, stop));
        // SAFETY: a live instance.
        match unsafe { A::setup_experiment(&self.fmu.fns, self.comp, start, stop) } {
            Some(s) => self.check(|| A::NAMES.setup_experiment.into(), s).map(|_| ()),
            None => Ok(()),
        }
    }

    pub fn enter_initialization_mode(&self) -> Result<(), Box<CallError>> {
        let (start, stop) = self.experiment.get();
        // SAFETY: a live instance.
        let s = unsafe { A::enter_initialization_mode(&self.fmu.fns, self.comp, start, stop) };
        self.check(|| A::NAMES.enter_initialization_mode.into(), s).map(|_| ())
    }

    pub fn exit_initialization_mode(&self) -> Result<(), Box<CallError>> {
        // SAFETY: a live instance.
        let s = unsafe { A::exit_initialization_mode(&self.fmu.fns, self.comp) };
        self.check(|| A::NAMES.exit_initialization_mode.into(), s).map(|_| ())
    }

    pub fn terminate(&self) -> Result<(), Box<CallError>> {
        // SAFETY: a live instance.
        let s = unsafe { A::terminate(&self.fmu.fns, self.comp) };
        self.check(|| A::NAMES.terminate.into(), s).map(|_| ())
    }

    /// `fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)` (`fmi3DoStep`).
    #[inline]
    pub fn do_step(&self, t: f64, h: f64) -> Result<(), Box<CallError>> {
        // SAFETY: a live instance.
        let s = unsafe { A::do_step(&self.fmu.fns, self.comp, t, h) };
        self.check(|| format!("{}(t = {t}, h = {h})", A::NAMES.do_step), s).map(|_| ())
    }

    #[inline]
    pub fn get_real(&self, vrs: &[fmi2ValueReference], out: &mut [f64]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: arrays of the given length.
        let s = unsafe { A::get_real(&self.fmu.fns, self.comp, vrs, out) };
        self.check(|| A::NAMES.get_real.into(), s).map(|_| ())
    }

    #[inline]
    pub fn get_integer(&self, vrs: &[fmi2ValueReference], out: &mut [i32]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: arrays of the given length.
        let s = unsafe { A::get_integer(&self.fmu.fns, self.comp, vrs, out) };
        self.check(|| A::NAMES.get_integer.into(), s).map(|_| ())
    }

    #[inline]
    pub fn get_boolean(&self, vrs: &[fmi2ValueReference], out: &mut [fmi2Boolean]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: arrays of the given length.
        let s = unsafe { A::get_boolean(&self.fmu.fns, self.comp, vrs, out) };
        self.check(|| A::NAMES.get_boolean.into(), s).map(|_| ())
    }

    pub fn get_string(&self, vrs: &[fmi2ValueReference]) -> Result<Vec<String>, Box<CallError>> {
        let mut p: Vec<fmi2String> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: arrays of the given length; the strings are copied right away.
        let s = unsafe { A::get_string(&self.fmu.fns, self.comp, vrs, &mut p) };
        self.check(|| A::NAMES.get_string.into(), s)?;
        Ok(p.iter().map(|&q| c_str_or(q, "")).collect())
    }

    #[inline]
    pub fn set_real(&self, vrs: &[fmi2ValueReference], v: &[f64]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), v.len());
        // SAFETY: arrays of the given length.
        let s = unsafe { A::set_real(&self.fmu.fns, self.comp, vrs, v) };
        self.check(|| A::NAMES.set_real.into(), s).map(|_| ())
    }

    #[inline]
    pub fn set_integer(&self, vrs: &[fmi2ValueReference], v: &[i32]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), v.len());
        // SAFETY: arrays of the given length.
        let s = unsafe { A::set_integer(&self.fmu.fns, self.comp, vrs, v) };
        self.check(|| A::NAMES.set_integer.into(), s).map(|_| ())
    }

    #[inline]
    pub fn set_boolean(&self, vrs: &[fmi2ValueReference], v: &[fmi2Boolean]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), v.len());
        // SAFETY: arrays of the given length.
        let s = unsafe { A::set_boolean(&self.fmu.fns, self.comp, vrs, v) };
        self.check(|| A::NAMES.set_boolean.into(), s).map(|_| ())
    }

    /// `fmi2SetString` (`fmi3SetString`).
    ///
    /// # Panics
    /// If a value contains a NUL character, which a C string cannot hold: the master passes
    /// the strings it read from an FMU (C strings), and [`Instance::set_from_text`] refuses
    /// such a text with an error first.
    pub fn set_string(&self, vrs: &[fmi2ValueReference], v: &[&str]) -> Result<(), Box<CallError>> {
        assert_eq!(vrs.len(), v.len());
        let c: Vec<CString> = v.iter().map(|s| CString::new(*s).expect("a String value without NUL")).collect();
        let p: Vec<fmi2String> = c.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: arrays of the given length of valid strings.
        let s = unsafe { A::set_string(&self.fmu.fns, self.comp, vrs, &p) };
        self.check(|| A::NAMES.set_string.into(), s).map(|_| ())
    }

    /// The variable called `name`, if the runner can read and set it.
    fn variable(&self, name: &str, action: &'static str) -> Result<ScalarVariable, FmuError> {
        let v = self
            .md()
            .variable(name)
            .cloned()
            .ok_or_else(|| FmuError::NoVariable { instance: self.name.clone(), name: name.to_string() })?;
        if v.dimensions > 0 {
            return Err(FmuError::Unsupported { name: name.to_string(), what: "an array", action });
        }
        if v.ty == VarType::UInt64 {
            return Err(FmuError::Unsupported {
                name: name.to_string(),
                what: "a UInt64 (a structural parameter of Configuration Mode)",
                action,
            });
        }
        Ok(v)
    }

    /// Reads one scalar variable by name.
    pub fn get(&self, name: &str) -> Result<Value, FmuError> {
        let v = self.variable(name, "read")?;
        let r = [v.value_reference];
        Ok(match v.ty {
            VarType::Real => {
                let mut x = [0.0];
                self.get_real(&r, &mut x)?;
                Value::Real(x[0])
            }
            VarType::Integer | VarType::Enumeration => {
                let mut x = [0];
                self.get_integer(&r, &mut x)?;
                Value::Integer(x[0])
            }
            VarType::Boolean => {
                let mut x = [0];
                self.get_boolean(&r, &mut x)?;
                Value::Boolean(x[0] != 0)
            }
            VarType::String => Value::String(self.get_string(&r)?.remove(0)),
            // Refused by Instance::variable already.
            VarType::UInt64 => {
                return Err(FmuError::Unsupported { name: name.into(), what: "a UInt64", action: "read" })
            }
        })
    }

    /// Sets one scalar variable by name from its text (parsed by the variable's type).
    pub fn set_from_text(&self, name: &str, text: &str) -> Result<(), FmuError> {
        let v = self.variable(name, "set")?;
        let r = [v.value_reference];
        let bad = |expected| FmuError::BadValue {
            name: name.to_string(),
            ty: v.ty,
            causality: v.causality.name(),
            text: text.to_string(),
            expected,
        };
        match v.ty {
            VarType::Real => {
                let x: f64 = text.trim().parse().map_err(|_| bad("a number"))?;
                Ok(self.set_real(&r, &[x])?)
            }
            VarType::Integer | VarType::Enumeration => {
                let x: i32 = text.trim().parse().map_err(|_| bad("an integer"))?;
                Ok(self.set_integer(&r, &[x])?)
            }
            VarType::Boolean => {
                let x = match text.trim() {
                    "true" | "1" => fmi2True,
                    "false" | "0" => fmi2False,
                    _ => return Err(bad("a Boolean (true/false/1/0)")),
                };
                Ok(self.set_boolean(&r, &[x])?)
            }
            VarType::String if text.contains('\0') => {
                Err(FmuError::Nul { what: "String value", text: text.to_string() })
            }
            VarType::String => Ok(self.set_string(&r, &[text])?),
            // Refused by Instance::variable already.
            VarType::UInt64 => Err(FmuError::Unsupported { name: name.into(), what: "a UInt64", action: "set" }),
        }
    }
}

impl<A: Api> Drop for Instance<A> {
    fn drop(&mut self) {
        // SAFETY: the component is live and freed exactly once; the library (in self.fmu)
        // is closed only after this (fields drop after the body).
        unsafe { A::free_instance(&self.fmu.fns, self.comp) };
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

    /// Calls the registered logger as an FMU does: a C variadic call through the
    /// `fmi2CallbackLogger` pointer type, with a format and its arguments.
    #[test]
    fn the_logger_shim_formats_the_message_with_its_arguments() {
        let env = LoggerEnv::new(false, "test");
        let logger: fmi2CallbackLogger = LOGGER;
        // SAFETY: a live LoggerEnv, NUL-terminated strings, and arguments of the types the
        // conversions read (%s a string, %d an int, %g a double, %u an unsigned int).
        unsafe {
            logger(
                env.as_env(),
                c"plant".as_ptr(),
                fmi2Status::fmi2Warning,
                c"logEvents".as_ptr(),
                c"%s %d %g".as_ptr(),
                c"stage".as_ptr(),
                2 as c_int,
                0.5f64,
            );
            logger(
                env.as_env(),
                c"plant".as_ptr(),
                fmi2Status::fmi2OK,
                c"logAll".as_ptr(),
                c"%s".as_ptr(),
                c"100% ready".as_ptr(),
            );
            logger(
                env.as_env(),
                c"ctrl".as_ptr(),
                fmi2Status::fmi2Error,
                c"logStatusError".as_ptr(),
                c"#r12# = %.3e at step %u".as_ptr(),
                -1.25e-7f64,
                40u32,
            );
        }
        let lines = env.buffer.take();
        let got: Vec<(&str, &str, &str, &str)> =
            lines.iter().map(|l| (l.instance.as_str(), l.status, l.category.as_str(), l.message.as_str())).collect();
        assert_eq!(
            got,
            [
                ("plant", "fmi2Warning", "logEvents", "stage 2 0.5"),
                ("plant", "fmi2OK", "logAll", "100% ready"),
                ("ctrl", "fmi2Error", "logStatusError", "#r12# = -1.250e-07 at step 40"),
            ]
        );
    }

    #[test]
    fn a_long_message_is_formatted_whole_and_null_arguments_do_not_crash() {
        let env = LoggerEnv::new(false, "test");
        let long = CString::new("x".repeat(5000)).unwrap();
        // SAFETY: as above; a NULL environment and a NULL message are what a faulty FMU
        // may send, and the shim must ignore the one and log an empty text for the other.
        unsafe {
            LOGGER(
                env.as_env(),
                c"plant".as_ptr(),
                fmi2Status::fmi2OK,
                c"logAll".as_ptr(),
                c"[%s] %d".as_ptr(),
                long.as_ptr(),
                7 as c_int,
            );
            LOGGER(env.as_env(), std::ptr::null(), fmi2Status::fmi2OK, std::ptr::null(), std::ptr::null());
            LOGGER(
                std::ptr::null_mut(),
                c"plant".as_ptr(),
                fmi2Status::fmi2OK,
                c"logAll".as_ptr(),
                c"%s".as_ptr(),
                c"lost".as_ptr(),
            );
        }
        let lines = env.buffer.take();
        assert_eq!(lines.len(), 2);
        assert_eq!(lines[0].message, format!("[{}] 7", "x".repeat(5000)), "past the shim's 1 KiB stack buffer");
        assert_eq!((lines[1].instance.as_str(), lines[1].category.as_str(), lines[1].message.as_str()), ("?", "", ""));
    }

    #[test]
    fn a_library_without_the_fmi_functions_is_an_error_naming_the_first_missing_symbol() {
        // libm: a library every Linux process can open, without any fmi2 symbol.
        let path = Path::new("libm.so.6");
        let lib = open_library(path).unwrap();
        let e = Functions::load(&lib, path).err().expect("libm has no fmi2 functions");
        assert!(matches!(e, FmuError::MissingSymbol { symbol: "fmi2GetTypesPlatform", .. }), "{e:?}");
        assert_eq!(e.to_string(), "libm.so.6: symbol fmi2GetTypesPlatform not found");
        let e = open_library(Path::new("/nonexistent/LauncherPlant.so")).err().unwrap();
        assert!(e.to_string().starts_with("dlopen /nonexistent/LauncherPlant.so"), "{e}");
        let cause = std::error::Error::source(&e).map(ToString::to_string).unwrap_or_default();
        assert!(cause.contains("No such file or directory"), "{cause}");
    }

    #[test]
    fn model_description_errors_name_what_is_wrong() {
        let doc = |body: &str| {
            format!(
                r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="2.0" modelName="M" guid="g"><CoSimulation modelIdentifier="M"/><ModelVariables>{body}</ModelVariables></fmiModelDescription>"#
            )
        };
        let err = |xml: &str| ModelDescription::parse(xml).unwrap_err();
        assert_eq!(
            err(&doc(r#"<ScalarVariable name="x" valueReference="1" causality="sideways"><Real/></ScalarVariable>"#)),
            ModelDescriptionError::UnknownCausality { variable: "x".into(), causality: "sideways".into() }
        );
        assert_eq!(
            err(&doc(r#"<ScalarVariable name="x" causality="output"><Real/></ScalarVariable>"#)),
            ModelDescriptionError::BadValueReference { variable: "x".into() }
        );
        let twice = r#"<ScalarVariable name="x" valueReference="1"><Real/></ScalarVariable>"#;
        assert_eq!(err(&doc(&twice.repeat(2))), ModelDescriptionError::DuplicateVariable("x".into()));
        assert_eq!(
            err(&doc(r#"<ScalarVariable name="x" valueReference="1"/>"#)).to_string(),
            r#"ScalarVariable Some("x") has no type element"#
        );
        let e = err(&doc("").replace(r#"fmiVersion="2.0""#, r#"fmiVersion="3.0""#));
        assert_eq!(e, ModelDescriptionError::FmiVersion { found: "3.0".into(), expected: "2.0" });
        assert_eq!(e.to_string(), r#"fmiVersion "3.0", this master was asked to read FMI 2.0"#);
    }
}
