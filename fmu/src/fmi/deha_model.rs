//! The digital electro-hydrostatic actuator as an FMU (`deha.fmu`): the common
//! surface-actuator interface plus its pump line and chamber pressures, the selection in use,
//! the motor at its fixed speed. Its configuration is `resources/deha/deha.toml`.

use super::model::{Causality::*, ModelInfo, Variable};
use super::surface::{self, ActuatorModel, Parameters};
use crate::actuator::SurfaceKinematics;
use crate::deha::{Deha, DehaConfig, DehaData, DehaState, CHAMBERS, FIRST_CHAMBER, SUPPLY};
use crate::motor::MotorModelKind;
use std::path::Path;

/// The model's own value references (the common ones are in [`surface::vr`]).
pub mod vr {
    pub use crate::fmi::surface::vr::*;
    pub const PRESSURE_A: u32 = 30;
    pub const PRESSURE_B: u32 = 31;
    pub const PRESSURE_C: u32 = 32;
    pub const PRESSURE_D: u32 = 33;
    pub const PUMP_LINE_PRESSURE: u32 = 34;
    pub const PUMP_SPEED: u32 = 35;
    pub const PUMP_FLOW: u32 = 36;
    pub const VELOCITY_LEVEL: u32 = 37;
    pub const ENERGY_CYLINDER_HYDRAULIC: u32 = 38;
    pub const ENERGY_SHAFT: u32 = 39;
    pub const NEWTON_RETRIES: u32 = 100;
    pub const ACTIVE_UNITS: u32 = 101;
    pub const CHAMBERS_ON_PUMP: u32 = 102;
    pub const VALVE_SWITCHES: u32 = 103;
    pub const VELOCITY_GAIN: u32 = 304;
    pub const FIXED_SPEED: u32 = 305;
    pub const HOLD_TOLERANCE: u32 = 306;
    pub const LOAD_MASS: u32 = 307;
    pub const INTERNAL_STEP: u32 = 308;
    pub const MOTOR_MODEL: u32 = 401;
}

pub static INFO: ModelInfo = surface::actuator_info(
    "deha",
    "{8a3e6d15-c742-4b09-9f2d-1e5c7b3a8d60}",
    "Digital electro-hydrostatic actuator (Nostrani 2021): three-unit digital pump (2.5/4/6 cm3/rev) at a fixed motor speed, the four-chamber cylinder of Table 6.9 with regeneration, discrete velocities picked for position control, hydraulic hold between moves",
);

pub const CONFIG_FILE: &str = "deha/deha.toml";
pub const RESOURCES: &[&str] = &[
    CONFIG_FILE,
    "pumps/units.toml",
    "motor/induction_motor.toml",
    "motor/annex_b_inverter_loss_vector.csv",
    "motor/annex_b_total_loss_vector.csv",
];

pub struct DehaModel {
    config: DehaConfig,
    kinematics: SurfaceKinematics,
    data: DehaData,
}

pub type DehaFmu = surface::SurfaceFmu<DehaModel>;

impl DehaModel {
    /// The DEHA configuration the parameters describe.
    pub fn effective_config(&self, p: &Parameters) -> DehaConfig {
        let mut c = self.config.clone();
        c.control.velocity_gain_per_s = p.get(vr::VELOCITY_GAIN);
        c.pump.speed_rad_s = p.get(vr::FIXED_SPEED);
        c.control.hold_tolerance_m = p.get(vr::HOLD_TOLERANCE);
        c.cylinder.mass_kg = p.get(vr::LOAD_MASS);
        c.step_s = p.get(vr::INTERNAL_STEP);
        c.motor.model = if p.int(vr::MOTOR_MODEL) == 0 {
            MotorModelKind::Reduced
        } else {
            MotorModelKind::Dq
        };
        c
    }
}

impl ActuatorModel for DehaModel {
    type Actuator = Deha;
    type State = DehaState;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn load(resources: &Path) -> Result<Self, String> {
        let path = resources.join(CONFIG_FILE);
        let config = DehaConfig::load(&path).map_err(|e| e.to_string())?;
        let kinematics = crate::actuator::surface_table(config.surface, &path)?;
        let data = DehaData::load(&config, resources).map_err(|e| e.to_string())?;
        Ok(DehaModel {
            config,
            kinematics,
            data,
        })
    }

    fn kinematics(&self) -> SurfaceKinematics {
        self.kinematics
    }

    fn own_variables(&self) -> Vec<Variable> {
        let c = &self.config;
        let motor = match c.motor.model {
            MotorModelKind::Reduced => 0.0,
            MotorModelKind::Dq => 1.0,
        };
        let mut vars = vec![
            Variable::real("pressure_a", vr::PRESSURE_A, Output, "Pa", "pressure of chamber A (extends the rod)").display("bar"),
            Variable::real("pressure_b", vr::PRESSURE_B, Output, "Pa", "pressure of chamber B (retracts the rod)").display("bar"),
            Variable::real("pressure_c", vr::PRESSURE_C, Output, "Pa", "pressure of chamber C (extends the rod)").display("bar"),
            Variable::real("pressure_d", vr::PRESSURE_D, Output, "Pa", "pressure of chamber D (retracts the rod)").display("bar"),
            Variable::real("pump_line_pressure", vr::PUMP_LINE_PRESSURE, Output, "Pa", "pressure of the line the pump units deliver into").display("bar"),
            Variable::real("pump_speed", vr::PUMP_SPEED, Output, "rad/s", "shaft speed of motor and pump").display("rpm"),
            Variable::real("pump_flow", vr::PUMP_FLOW, Output, "m3/s", "delivery of the three units").display("L/min"),
            Variable::real("velocity_level", vr::VELOCITY_LEVEL, Output, "m/s", "velocity of the selection in use, as the controller estimated it"),
            Variable::real("energy_cylinder_hydraulic", vr::ENERGY_CYLINDER_HYDRAULIC, Output, "J", "cumulative hydraulic input of the cylinder (eq. 7.4)"),
            Variable::real("energy_shaft", vr::ENERGY_SHAFT, Output, "J", "cumulative shaft energy (eq. 7.2)"),
            Variable::integer("newton_retries", vr::NEWTON_RETRIES, Output, "hydraulic steps whose Newton solve did not converge at first and were retried in halves"),
            Variable::integer("active_units", vr::ACTIVE_UNITS, Output, "pump units delivering, bit mask (1: 2.5, 2: 4, 4: 6 cm3/rev); 0 while holding"),
            Variable::integer("chambers_on_pump", vr::CHAMBERS_ON_PUMP, Output, "chambers on the pump line, bit mask (1 A, 2 B, 4 C, 8 D), the others on the return; -1 while holding"),
            Variable::integer("valve_switches", vr::VALVE_SWITCHES, Output, "changes of the selection since the start"),
            Variable::real("velocity_gain", vr::VELOCITY_GAIN, Parameter, "1/s", "velocity demand per position error").start(c.control.velocity_gain_per_s).range(0.1, 500.0),
            Variable::real("fixed_speed", vr::FIXED_SPEED, Parameter, "rad/s", "the motor's fixed speed").start(c.pump.speed_rad_s).display("rpm").range(1.0, 400.0),
            Variable::real("hold_tolerance", vr::HOLD_TOLERANCE, Parameter, "m", "position error inside which the rod is held").start(c.control.hold_tolerance_m).range(1.0e-6, 0.01),
            Variable::real("load_mass", vr::LOAD_MASS, Parameter, "kg", "mass moved by the rod, surface inertia included").start(c.cylinder.mass_kg).range(0.1, 1.0e4),
            Variable::real("internal_step", vr::INTERNAL_STEP, Parameter, "s", "internal step of the hydraulic solve").start(c.step_s).range(1.0e-5, 1.0e-3),
            Variable::integer("motor_model", vr::MOTOR_MODEL, Parameter, "0: 2nd-order speed response with Annex B loss tables; 1: Krause dq machine with IFOC, coupled").start(motor).range(0.0, 1.0),
        ];
        vars.extend(super::pump_driven::gross_energy_variables());
        vars
    }

    fn stroke_m(&self) -> f64 {
        self.config.cylinder.stroke_m
    }

    /// The chamber reliefs on the larger side.
    fn max_rod_force_n(&self) -> f64 {
        let p = self.config.cylinder.params();
        self.config.chamber_relief.opening_pressure_pa * p.area_extend_m2.max(p.area_retract_m2)
    }

    fn build(&self, p: &Parameters, x0_m: f64, f0_n: f64) -> Result<Deha, String> {
        let cfg = self.effective_config(p);
        cfg.validate()?;
        Ok(Deha::new(cfg, &self.data, x0_m, f0_n))
    }

    fn real_output(a: &Deha, r: u32) -> Option<f64> {
        let s = &a.state;
        if let Some(v) = super::pump_driven::gross_energy_output(&s.energy, r) {
            return Some(v);
        }
        Some(match r {
            vr::PRESSURE_A..=vr::PRESSURE_D => {
                s.circuit.pressures_pa[FIRST_CHAMBER + (r - vr::PRESSURE_A) as usize]
            }
            vr::PUMP_LINE_PRESSURE => s.circuit.pressures_pa[SUPPLY],
            vr::PUMP_SPEED => s.drive.speed_rad_s(),
            vr::PUMP_FLOW => s.pump_flow_m3_s,
            vr::VELOCITY_LEVEL => s.velocity_level_m_s,
            vr::ENERGY_CYLINDER_HYDRAULIC => s.energy.cylinder_hydraulic_j,
            vr::ENERGY_SHAFT => s.energy.shaft_j(),
            _ => return None,
        })
    }

    fn integer_output(a: &Deha, r: u32) -> Option<i32> {
        let s = &a.state;
        Some(match r {
            vr::NEWTON_RETRIES => s.solve.newton_retries.min(i32::MAX as u64) as i32,
            vr::ACTIVE_UNITS => s.selection.map_or(0, |x| x.units as i32),
            vr::CHAMBERS_ON_PUMP => s.selection.map_or(-1, |x| x.chambers_on_pump as i32),
            vr::VALVE_SWITCHES => s.valve_switches.min(i32::MAX as u64) as i32,
            _ => return None,
        })
    }

    fn save(a: &Deha) -> DehaState {
        a.state.clone()
    }

    fn restore(a: &mut Deha, state: DehaState) -> Result<(), String> {
        let finite = state.circuit.is_finite(FIRST_CHAMBER + CHAMBERS)
            && state.time_s.is_finite()
            && state.next_control_s.is_finite();
        if !finite {
            return Err("corrupt state: values not finite".into());
        }
        if state.pump_valves.len() != a.state.pump_valves.len()
            || state.chamber_valves.len() != a.state.chamber_valves.len()
        {
            return Err("corrupt state: wrong valve count".into());
        }
        super::pump_driven::same_motor_model(&state.drive, &a.state.drive)?;
        a.state = state;
        Ok(())
    }
}
