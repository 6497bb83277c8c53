//! Logging through the master's `fmi2CallbackLogger` (checklist 13, 19, 26, 27).
//!
//! Rules, applied in one place ([`LogSink::emit`]):
//! - The logger is always called as `logger(env, instanceName, status, category, "%s", text)`:
//!   the text is an argument, never the format, so a `%` in it is harmless.
//! - The category is never NULL; interior NUL bytes in texts and categories are replaced
//!   by `\u{FFFD}` before the `CString` is made.
//! - Messages with a status other than `fmi2OK` (errors, discards, warnings) are *always*
//!   passed to the logger: the checklist asks to log before returning anything but OK,
//!   and a master that switched debug logging off still needs to learn why a call failed.
//! - `fmi2OK` messages are passed only when logging is on for their category (or for
//!   `logAll`), as set by `loggingOn` in `fmi2Instantiate` and by `fmi2SetDebugLogging`.

use std::ffi::{c_char, CString};

use super::types::*;

/// The categories every FMU of this layer declares, before the model's own ones.
pub const STANDARD_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusError", "Messages of calls that return fmi2Error"),
    ("logStatusDiscard", "Messages of calls that return fmi2Discard"),
    ("logStatusWarning", "Messages of calls that return fmi2Warning"),
    ("logAll", "All messages"),
];

/// Category used for a non-OK status.
pub fn status_category(status: fmi2Status) -> &'static str {
    match status {
        fmi2Status::fmi2OK | fmi2Status::fmi2Pending => "logAll",
        fmi2Status::fmi2Warning => "logStatusWarning",
        fmi2Status::fmi2Discard => "logStatusDiscard",
        fmi2Status::fmi2Error | fmi2Status::fmi2Fatal => "logStatusError",
    }
}

/// Makes a C string from arbitrary text, replacing interior NUL bytes.
pub fn sanitized_cstring(s: &str) -> CString {
    match CString::new(s) {
        Ok(c) => c,
        Err(_) => CString::new(s.replace('\0', "\u{FFFD}")).expect("NUL bytes were replaced"),
    }
}

/// The instance's logging state: the master's callback, the copied instance name, and
/// which categories are enabled.
pub struct LogSink {
    pub(crate) logger: Option<fmi2CallbackLogger>,
    pub(crate) env: fmi2ComponentEnvironment,
    pub(crate) name: CString,
    /// (category, enabled); the standard categories first, then the model's. Changed only
    /// through [`LogSink::set_all`] and [`LogSink::set`], which keep `any_enabled` in step with it.
    categories: Vec<(String, bool)>,
    /// Whether any category is enabled: [`LogSink::enabled`]'s answer without the walk
    /// over the categories when none is (the usual case of a stepping loop).
    any_enabled: bool,
}

impl LogSink {
    pub(crate) fn new(
        logger: Option<fmi2CallbackLogger>,
        env: fmi2ComponentEnvironment,
        name: CString,
        model_categories: &[(&'static str, &'static str)],
        logging_on: bool,
    ) -> Self {
        let categories = STANDARD_CATEGORIES
            .iter()
            .chain(model_categories.iter())
            .map(|(c, _)| (c.to_string(), logging_on))
            .collect();
        LogSink { logger, env, name, categories, any_enabled: logging_on }
    }

    /// A sink without a master's callback (every message is dropped), for driving a model
    /// outside an FMU, e.g. in its unit tests.
    pub fn without_logger(name: &str, model_categories: &[(&'static str, &'static str)]) -> Self {
        Self::new(None, std::ptr::null_mut(), sanitized_cstring(name), model_categories, false)
    }

    /// Turns every category on or off (`fmi2SetDebugLogging` without categories).
    pub(crate) fn set_all(&mut self, on: bool) {
        self.categories.iter_mut().for_each(|(_, e)| *e = on);
        self.any_enabled = on && !self.categories.is_empty();
    }

    /// Turns one category on or off; `Err` with the message when it is unknown.
    pub(crate) fn set(&mut self, category: &str, on: bool) -> Result<(), String> {
        match self.categories.iter_mut().find(|(c, _)| c == category) {
            Some((_, e)) => *e = on,
            None => return Err(format!("unknown log category {category:?}")),
        }
        self.any_enabled = self.categories.iter().any(|&(_, e)| e);
        Ok(())
    }

    /// Whether an OK-level message of `category` would reach the logger.
    pub fn enabled(&self, category: &str) -> bool {
        self.any_enabled
            && self.logger.is_some()
            && self.categories.iter().any(|(c, on)| *on && (c == category || c == "logAll"))
    }

    /// Sends one message (see the module rules for filtering).
    pub fn emit(&self, status: fmi2Status, category: &str, text: &str) {
        let Some(logger) = self.logger else { return };
        if status == fmi2Status::fmi2OK && !self.enabled(category) {
            return;
        }
        let category = if category.is_empty() { status_category(status) } else { category };
        let cat = sanitized_cstring(category);
        let msg = sanitized_cstring(text);
        let fmt: *const c_char = c"%s".as_ptr();
        // SAFETY: the master supplied a logger of the fmi2CallbackLogger type; every
        // pointer passed is a valid NUL-terminated string that outlives the call, and
        // exactly one `%s` argument matches the format.
        unsafe { logger(self.env, self.name.as_ptr(), status, cat.as_ptr(), fmt, msg.as_ptr()) }
    }

    /// Logs a non-OK status in its standard category.
    pub fn status(&self, status: fmi2Status, text: &str) {
        self.emit(status, status_category(status), text);
    }
}

/// The model's safe view of the logger, handed to the model's lifecycle methods.
///
/// `log` sends an informational (`fmi2OK`) message if its category is enabled;
/// `warning` always reaches the master and makes the current call return `fmi2Warning`.
pub struct Logger<'a> {
    sink: &'a LogSink,
    worst: fmi2Status,
}

impl<'a> Logger<'a> {
    /// A logger over `sink` (the layer makes one per FMI call).
    pub fn new(sink: &'a LogSink) -> Self {
        Logger { sink, worst: fmi2Status::fmi2OK }
    }
    /// An informational message in one of the model's categories (or `logAll`).
    pub fn log(&mut self, category: &str, text: &str) {
        self.sink.emit(fmi2Status::fmi2OK, category, text);
    }
    /// Whether `log(category, ..)` would be delivered: lets the model skip formatting.
    pub fn enabled(&self, category: &str) -> bool {
        self.sink.enabled(category)
    }
    /// A warning: always delivered, and the FMI call returns `fmi2Warning`.
    pub fn warning(&mut self, text: &str) {
        self.sink.status(fmi2Status::fmi2Warning, text);
        self.worst = self.worst.max(fmi2Status::fmi2Warning);
    }
    /// The worst status raised through this logger (`fmi2OK` or `fmi2Warning`).
    pub fn worst(&self) -> fmi2Status {
        self.worst
    }
}
