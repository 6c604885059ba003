//! The motor part of an actuator's configuration file: which model, where its data lives.

use super::{MotorModelKind, MotorParams};
use crate::ModelError;
use serde::{Deserialize, Serialize};
use std::path::Path;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorConfig {
    pub model: MotorModelKind,
    /// directory of the motor files, relative to resources/
    pub dir: String,
    /// dq sub-steps per hydraulic step
    pub substeps: usize,
    pub speed_reference_filter: bool,
}

impl MotorConfig {
    /// The motor's data (`dir` under `resources`) with the pump's inertia on its shaft.
    pub fn load_params(
        &self,
        resources: &Path,
        load_inertia_kg_m2: f64,
    ) -> Result<MotorParams, ModelError> {
        let mut motor = MotorParams::load(&resources.join(&self.dir))?;
        motor.load_inertia_kg_m2 = load_inertia_kg_m2;
        motor.speed_reference_filter = self.speed_reference_filter;
        Ok(motor)
    }
}
