//! The error of a parameter set's validation: the parameter (named as its FMU variable,
//! e.g. `guidance.t2`) and what is wrong with it.

use std::fmt;

/// A parameter a validation refused. Displayed as `variable: reason`, the name once.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InvalidParameter {
    /// The FMU variable name of the parameter.
    pub variable: String,
    /// What is wrong, e.g. `must not be negative (got -1)`.
    pub reason: String,
}

impl InvalidParameter {
    pub fn new(variable: impl Into<String>, reason: impl Into<String>) -> Self {
        InvalidParameter { variable: variable.into(), reason: reason.into() }
    }

    /// The same error with `prefix` of the variable name replaced by `replacement` (a
    /// parameter set used under another name, e.g. the ascent law's `control.ascent.` gains).
    pub fn renamed(mut self, prefix: &str, replacement: &str) -> Self {
        if let Some(rest) = self.variable.strip_prefix(prefix) {
            self.variable = format!("{replacement}{rest}");
        }
        self
    }
}

impl fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.variable, self.reason)
    }
}

impl std::error::Error for InvalidParameter {}

/// For callers that still report errors as text (the plant and the FMI models).
impl From<InvalidParameter> for String {
    fn from(e: InvalidParameter) -> String {
        e.to_string()
    }
}
