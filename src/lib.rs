//! # microlauncher
//!
//! A 6DOF model of a three-stage micro-launcher and its attitude control, after
//! *Nonlinear Model for Micro-Launcher Attitude Control* (the paper; relation numbers in
//! the docs refer to it), delivered as two FMI 2.0 Co-Simulation FMUs.
//!
//! Modules, one concern each (see ARCHITECTURE.md for the call chain):
//! - [`environment`]: WGS-84 constants, J2 gravity, Earth rotation, US-76 atmosphere.
//! - [`vehicle`]: mass/thrust tables, stage events, aerodynamics (10), thrust and RCS
//!   (11)-(12), actuators (36), the typed and validated parameter set.
//! - [`frames`]: the elementary rotations and the frames of the paper.
//! - [`dynamics`]: the paper's state and right-hand side: translational dynamics in the
//!   quasi-velocity frame, kinematics (4), rotation (5)-(9), Euler angles (13)-(20),
//!   aerodynamic angles (21)-(25).
//! - [`integration`]: fixed-step RK4 with sub-steps that land on stage events.
//! - [`orbit`]: osculating orbital elements.
//! - [`decimal`]: fixed-precision decimal text of floats (the trajectory CSV).
//! - [`timing`]: the reference communication step shared by the mission and the FMU models.
//! - [`validation`]: the typed error of a parameter set's validation.
//! - [`plant`], [`guidance`], [`control`], [`controller`], [`mission`]: the plant, the
//!   guidance laws, the attitude control, the controller around both, and the reference
//!   mission flown in-process.
//! - [`verification`]: an independent inertial Cartesian/quaternion formulation (oracle).
//!
//! This crate has no FMI code and no `unsafe`: the FMI 2.0 layer is the `fmi2-export` crate,
//! the two FMU models are `launcher-models`, the XML and the packing `fmu-pack` (all under
//! `crates/`).

pub mod control;
pub mod controller;
pub mod decimal;
pub mod dynamics;
pub mod environment;
pub mod frames;
pub mod guidance;
pub mod integration;
pub mod mission;
pub mod orbit;
pub mod plant;
#[cfg(test)]
mod test_rng;
pub mod timing;
pub mod validation;
pub mod vehicle;
pub mod verification;
