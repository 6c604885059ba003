//! FMI 2.0 co-simulation export, generic over [`model::FmuModel`].
//!
//! - [`model`]: what an actuator provides to become an FMU (its variable table, get/set, step,
//!   state); [`vsdeha_model`] is the VSDEHA's.
//! - [`instance`]: the instance state machine of the standard, checking every call (as the
//!   Reference FMUs' `fmi2Functions.c` does), safe Rust.
//! - [`model_description`]: writes `modelDescription.xml` from the variable table.
//! - [`abi`]: the C boundary, the only `unsafe` code of the crate.

pub mod abi;
pub mod instance;
pub mod model;
pub mod model_description;
pub mod resource_uri;
pub mod vsdeha_model;
