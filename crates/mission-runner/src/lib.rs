//! The co-simulation master of the reference mission: loads the two FMUs through their
//! FMI 2.0 C API only ([`fmu`]), connects them by name and flies them with a fixed-step
//! Jacobi algorithm ([`master`]), recording the samples and the summary the in-process
//! [`microlauncher::mission::fly`] records ([`report`]).

pub mod fmu;
pub mod master;
pub mod report;
