//! The surface actuator seen from the aircraft: deflection command and hinge moment in,
//! deflection out. A lever arm turns rod travel into surface rotation about the neutral rod
//! position; a positive hinge moment opposes a positive deflection, so it resists extension.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SurfaceKinematics {
    /// rod travel per radian of deflection, m/rad
    pub lever_arm_m: f64,
    /// rod position at zero deflection, m
    pub neutral_position_m: f64,
    pub min_deflection_rad: f64,
    pub max_deflection_rad: f64,
}

impl SurfaceKinematics {
    pub fn rod_reference(&self, deflection_command_rad: f64) -> f64 {
        self.neutral_position_m
            + self.lever_arm_m
                * deflection_command_rad.clamp(self.min_deflection_rad, self.max_deflection_rad)
    }

    pub fn deflection(&self, rod_position_m: f64) -> f64 {
        (rod_position_m - self.neutral_position_m) / self.lever_arm_m
    }

    pub fn rod_force(&self, hinge_moment_nm: f64) -> f64 {
        hinge_moment_nm / self.lever_arm_m
    }
}
