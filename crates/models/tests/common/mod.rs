//! Shared helpers of the models' integration tests.
#![allow(dead_code)]

pub mod fmi;
