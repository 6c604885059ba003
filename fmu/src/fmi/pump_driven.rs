//! The parameters every pump-driven actuator FMU shares (the VSDEHA's and the EHA's): the P(I)
//! position controller with its flow gain, the moved mass, the internal step and the motor
//! model, with the same names and value references; start values from each configuration.

use super::model::{Causality::Parameter, Variable};
use super::surface::Parameters;
use crate::control::position_controller::PositionControllerParams;
use crate::motor::MotorModelKind;

pub mod vr {
    pub const KP: u32 = 304;
    pub const KI: u32 = 305;
    pub const FLOW_GAIN: u32 = 306;
    pub const LOAD_MASS: u32 = 307;
    pub const INTERNAL_STEP: u32 = 308;
    pub const MOTOR_MODEL: u32 = 401;
}

/// What these parameters set in an actuator's configuration.
pub struct PumpDriven<'a> {
    pub position: &'a mut PositionControllerParams,
    pub mass_kg: &'a mut f64,
    pub step_s: &'a mut f64,
    pub motor: &'a mut MotorModelKind,
}

impl PumpDriven<'_> {
    /// The variables, their start values the configuration's.
    pub fn variables(&self) -> Vec<Variable> {
        let motor = match self.motor {
            MotorModelKind::Reduced => 0.0,
            MotorModelKind::Dq => 1.0,
        };
        vec![
            Variable::real("kp", vr::KP, Parameter, "", "proportional gain of the position controller").start(self.position.kp).range(0.0, 100.0),
            Variable::real("ki", vr::KI, Parameter, "1/s", "integral gain of the position controller").start(self.position.ki_per_s).range(0.0, 100.0),
            Variable::real("flow_gain", vr::FLOW_GAIN, Parameter, "m2/s", "position error to flow demand").start(self.position.flow_gain_m2_s).range(1e-6, 1.0),
            Variable::real("load_mass", vr::LOAD_MASS, Parameter, "kg", "mass moved by the rod, surface inertia included").start(*self.mass_kg).range(0.1, 1.0e4),
            Variable::real("internal_step", vr::INTERNAL_STEP, Parameter, "s", "internal step of the hydraulic solve").start(*self.step_s).range(1.0e-5, 1.0e-3),
            Variable::integer("motor_model", vr::MOTOR_MODEL, Parameter, "0: 2nd-order speed response with Annex B loss tables; 1: Krause dq machine with IFOC, coupled").start(motor).range(0.0, 1.0),
        ]
    }

    /// Writes the parameters' present values into the configuration.
    pub fn apply(self, p: &Parameters) {
        *self.motor = if p.int(vr::MOTOR_MODEL) == 0 {
            MotorModelKind::Reduced
        } else {
            MotorModelKind::Dq
        };
        self.position.kp = p.get(vr::KP);
        self.position.ki_per_s = p.get(vr::KI);
        self.position.flow_gain_m2_s = p.get(vr::FLOW_GAIN);
        *self.mass_kg = p.get(vr::LOAD_MASS);
        *self.step_s = p.get(vr::INTERNAL_STEP);
    }
}
