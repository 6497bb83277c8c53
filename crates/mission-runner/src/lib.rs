//! The co-simulation master of the reference mission: loads the two FMUs through their
//! FMI 2.0 C API ([`fmu`]) or their FMI 3.0 one ([`fmi3`]), connects them by name and flies
//! them with a fixed-step Gauss-Seidel or Jacobi algorithm ([`master`]), recording the
//! samples and the summary the in-process [`microlauncher::mission::fly`] records
//! ([`report`]).

pub mod fmi3;
pub mod fmu;
pub mod master;
pub mod report;
