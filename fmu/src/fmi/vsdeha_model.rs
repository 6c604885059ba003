//! The VSDEHA as an FMU: deflection command and hinge moment in; deflection, pressures, pump
//! speed, active units, valve states and the energy of every stage out.
//!
//! Value references are grouped: 0–9 inputs, 10–99 Real outputs, 100–199 Integer outputs,
//! 200–299 Boolean outputs, 300–399 Real parameters, 400–499 Integer parameters. Change the
//! GUID whenever this table changes.

use super::model::{Causality::*, FmuModel, ModelInfo, UnitDef, Variable};
use crate::actuator::SurfaceKinematics;
use crate::config::VsdehaConfig;
use crate::motor::MotorModelKind;
use crate::vsdeha::{RodInput, Vsdeha, VsdehaData, VsdehaState};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

pub mod vr {
    pub const DEFLECTION_COMMAND: u32 = 0;
    pub const HINGE_MOMENT: u32 = 1;
    pub const DEFLECTION: u32 = 10;
    pub const DEFLECTION_RATE: u32 = 11;
    pub const ROD_POSITION: u32 = 12;
    pub const ROD_VELOCITY: u32 = 13;
    pub const PRESSURE_EXTEND: u32 = 14;
    pub const PRESSURE_RETRACT: u32 = 15;
    pub const PRESSURE_SUPPLY: u32 = 16;
    pub const PUMP_SPEED: u32 = 17;
    pub const PUMP_SPEED_COMMAND: u32 = 18;
    pub const PUMP_TORQUE: u32 = 19;
    pub const FLOW_DEMAND: u32 = 20;
    pub const ELECTRICAL_POWER: u32 = 21;
    pub const ENERGY_ELECTRICAL: u32 = 22;
    pub const ENERGY_SHAFT: u32 = 23;
    pub const ENERGY_DHP_HYDRAULIC: u32 = 24;
    pub const ENERGY_CYLINDER_HYDRAULIC: u32 = 25;
    pub const ENERGY_CYLINDER_MECHANICAL: u32 = 26;
    pub const ENERGY_BALANCE_RESIDUAL: u32 = 27;
    pub const ACTIVE_UNITS: u32 = 100;
    pub const VALVE_SUPPLY_EXTEND: u32 = 200;
    pub const VALVE_BRAKE_RETRACT: u32 = 205;
    pub const ASSISTIVE_LOAD: u32 = 206;
    pub const LOCKER: u32 = 207;
    pub const LEVER_ARM: u32 = 300;
    pub const NEUTRAL_ROD_POSITION: u32 = 301;
    pub const DEFLECTION_MIN: u32 = 302;
    pub const DEFLECTION_MAX: u32 = 303;
    pub const KP: u32 = 304;
    pub const KI: u32 = 305;
    pub const FLOW_GAIN: u32 = 306;
    pub const LOAD_MASS: u32 = 307;
    pub const INTERNAL_STEP: u32 = 308;
    pub const PUMP_CONFIGURATION: u32 = 400;
    pub const MOTOR_MODEL: u32 = 401;
}

const UNITS: &[UnitDef] = &[
    UnitDef {
        name: "rad",
        kg: 0,
        m: 0,
        s: 0,
        a: 0,
        rad: 1,
        display: &[("deg", 57.29577951308232)],
    },
    UnitDef {
        name: "rad/s",
        kg: 0,
        m: 0,
        s: -1,
        a: 0,
        rad: 1,
        display: &[("rpm", 9.549296585513721), ("deg/s", 57.29577951308232)],
    },
    UnitDef {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        a: 0,
        rad: 0,
        display: &[("mm", 1000.0)],
    },
    UnitDef {
        name: "m/s",
        kg: 0,
        m: 1,
        s: -1,
        a: 0,
        rad: 0,
        display: &[("mm/s", 1000.0)],
    },
    UnitDef {
        name: "m/rad",
        kg: 0,
        m: 1,
        s: 0,
        a: 0,
        rad: -1,
        display: &[("mm/deg", 17.453292519943297)],
    },
    UnitDef {
        name: "Pa",
        kg: 1,
        m: -1,
        s: -2,
        a: 0,
        rad: 0,
        display: &[("bar", 1.0e-5), ("MPa", 1.0e-6)],
    },
    UnitDef {
        name: "m3/s",
        kg: 0,
        m: 3,
        s: -1,
        a: 0,
        rad: 0,
        display: &[("L/min", 60000.0)],
    },
    UnitDef {
        name: "m2/s",
        kg: 0,
        m: 2,
        s: -1,
        a: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "N.m",
        kg: 1,
        m: 2,
        s: -2,
        a: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "W",
        kg: 1,
        m: 2,
        s: -3,
        a: 0,
        rad: 0,
        display: &[("kW", 1.0e-3)],
    },
    UnitDef {
        name: "J",
        kg: 1,
        m: 2,
        s: -2,
        a: 0,
        rad: 0,
        display: &[("kJ", 1.0e-3)],
    },
    UnitDef {
        name: "kg",
        kg: 1,
        m: 0,
        s: 0,
        a: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "s",
        kg: 0,
        m: 0,
        s: 1,
        a: 0,
        rad: 0,
        display: &[("ms", 1000.0)],
    },
    UnitDef {
        name: "1/s",
        kg: 0,
        m: 0,
        s: -1,
        a: 0,
        rad: 0,
        display: &[],
    },
];

static INFO: ModelInfo = ModelInfo {
    model_identifier: "vsdeha",
    model_name: "vsdeha",
    guid: "{6f1c2a4e-3b7d-4e59-a2c8-1d5e9b7a0c31}",
    description: "Variable Speed Digital Electro-Hydraulic Actuator (doctoral thesis, UFSC with Linköping University and Saab): digital pump of gear units on one variable-speed induction motor, on/off seat valves, cylinder; surface deflection command and hinge moment in",
    default_start_s: 0.0,
    default_stop_s: 3.0,
    default_step_s: 1.0e-3,
    log_categories: &[
        ("logEvents", "instance life cycle"),
        ("logStatusWarning", "warnings"),
        ("logStatusDiscard", "steps the model could not complete"),
        ("logStatusError", "refused calls and bad values"),
        ("logCalls", "every call into the FMU"),
    ],
    units: UNITS,
};

static VARIABLES: [Variable; 40] = [
    Variable::real("deflection_command", vr::DEFLECTION_COMMAND, Input, "rad", "surface deflection command, trailing edge down positive").start(0.0).display("deg"),
    Variable::real("hinge_moment", vr::HINGE_MOMENT, Input, "N.m", "aerodynamic hinge moment on the surface, positive opposing positive deflection").start(0.0),
    Variable::real("deflection", vr::DEFLECTION, Output, "rad", "surface deflection").display("deg"),
    Variable::real("deflection_rate", vr::DEFLECTION_RATE, Output, "rad/s", "surface deflection rate").display("deg/s"),
    Variable::real("rod_position", vr::ROD_POSITION, Output, "m", "rod position from the retracted end").display("mm"),
    Variable::real("rod_velocity", vr::ROD_VELOCITY, Output, "m/s", "rod velocity, extending positive"),
    Variable::real("pressure_extend", vr::PRESSURE_EXTEND, Output, "Pa", "pressure of the chamber side that extends the rod").display("bar"),
    Variable::real("pressure_retract", vr::PRESSURE_RETRACT, Output, "Pa", "pressure of the chamber side that retracts the rod").display("bar"),
    Variable::real("pressure_supply", vr::PRESSURE_SUPPLY, Output, "Pa", "supply line pressure after the unit check valves").display("bar"),
    Variable::real("pump_speed", vr::PUMP_SPEED, Output, "rad/s", "shaft speed of the motor and pump units").display("rpm"),
    Variable::real("pump_speed_command", vr::PUMP_SPEED_COMMAND, Output, "rad/s", "speed command from the speed map").display("rpm"),
    Variable::real("pump_torque", vr::PUMP_TORQUE, Output, "N.m", "shaft torque of the pump units"),
    Variable::real("flow_demand", vr::FLOW_DEMAND, Output, "m3/s", "flow demand of the position controller, extending positive").display("L/min"),
    Variable::real("electrical_power", vr::ELECTRICAL_POWER, Output, "W", "grid-side electrical power of inverter and motor"),
    Variable::real("energy_electrical", vr::ENERGY_ELECTRICAL, Output, "J", "cumulative electrical input (thesis eq. 7.1)"),
    Variable::real("energy_shaft", vr::ENERGY_SHAFT, Output, "J", "cumulative shaft energy (eq. 7.2)"),
    Variable::real("energy_dhp_hydraulic", vr::ENERGY_DHP_HYDRAULIC, Output, "J", "cumulative hydraulic output of the pump units (eq. 7.3)"),
    Variable::real("energy_cylinder_hydraulic", vr::ENERGY_CYLINDER_HYDRAULIC, Output, "J", "cumulative hydraulic input of the cylinder (eq. 7.4)"),
    Variable::real("energy_cylinder_mechanical", vr::ENERGY_CYLINDER_MECHANICAL, Output, "J", "cumulative work done on the load (eq. 7.5)"),
    Variable::real("energy_balance_residual", vr::ENERGY_BALANCE_RESIDUAL, Output, "J", "electrical input less output, losses and stored energy: the numerics' error"),
    Variable::integer("active_units", vr::ACTIVE_UNITS, Output, "pump units switched to the supply, bit mask (bit 0 = first unit)"),
    Variable::boolean("valve_supply_extend", 200, Output, "supply to extend side valve commanded open"),
    Variable::boolean("valve_supply_retract", 201, Output, "supply to retract side valve commanded open"),
    Variable::boolean("valve_return_extend", 202, Output, "extend side to return valve commanded open"),
    Variable::boolean("valve_return_retract", 203, Output, "retract side to return valve commanded open"),
    Variable::boolean("valve_brake_extend", 204, Output, "extend side brake (throttled) return valve commanded open"),
    Variable::boolean("valve_brake_retract", vr::VALVE_BRAKE_RETRACT, Output, "retract side brake (throttled) return valve commanded open"),
    Variable::boolean("assistive_load", vr::ASSISTIVE_LOAD, Output, "assistive-load block output (thesis 5.5.4)"),
    Variable::boolean("locker", vr::LOCKER, Output, "locker engaged: position error within its tolerance (thesis 5.5.6)"),
    Variable::real("lever_arm", vr::LEVER_ARM, Parameter, "m/rad", "rod travel per radian of surface deflection").start(0.05).range(1e-3, 1.0),
    Variable::real("neutral_rod_position", vr::NEUTRAL_ROD_POSITION, Parameter, "m", "rod position at zero deflection").start(0.05).range(0.0, 1.0),
    Variable::real("deflection_min", vr::DEFLECTION_MIN, Parameter, "rad", "lower surface limit").start(-0.5235987755982988).display("deg"),
    Variable::real("deflection_max", vr::DEFLECTION_MAX, Parameter, "rad", "upper surface limit").start(0.5235987755982988).display("deg"),
    Variable::real("kp", vr::KP, Parameter, "", "proportional gain of the position controller; 6 makes the surface loop ~12 rad/s (the bench of thesis 7.1 uses 1)").start(6.0).range(0.0, 100.0),
    Variable::real("ki", vr::KI, Parameter, "1/s", "integral gain of the position controller (thesis 7.1: 0)").start(0.0).range(0.0, 100.0),
    Variable::real("flow_gain", vr::FLOW_GAIN, Parameter, "m2/s", "position error to flow demand (thesis 7.1: 4.66e-3)").start(4.66e-3).range(1e-6, 1.0),
    Variable::real("load_mass", vr::LOAD_MASS, Parameter, "kg", "mass moved by the rod, surface inertia included").start(27.0).range(0.1, 1.0e4),
    Variable::real("internal_step", vr::INTERNAL_STEP, Parameter, "s", "internal step of the hydraulic solve").start(5.0e-4).range(1.0e-5, 1.0e-3),
    Variable::integer("pump_configuration", vr::PUMP_CONFIGURATION, Parameter, "0: bench units 2.5/4/6 cm3/rev (thesis 6.1); 1: units 3/6 cm3/rev (thesis 7.3)").start(1.0).range(0.0, 1.0),
    Variable::integer("motor_model", vr::MOTOR_MODEL, Parameter, "0: 2nd-order speed response with Annex B loss tables; 1: Krause dq machine with IFOC, coupled").start(1.0).range(0.0, 1.0),
];

fn all_variables() -> &'static [Variable] {
    &VARIABLES
}

/// Parameters as set through FMI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    pub kinematics: SurfaceKinematics,
    pub kp: f64,
    pub ki: f64,
    pub flow_gain: f64,
    pub load_mass: f64,
    pub internal_step: f64,
    pub pump_configuration: i32,
    pub motor_model: i32,
}

impl Parameters {
    fn defaults() -> Self {
        let start = |r: u32| {
            all_variables()
                .iter()
                .find(|v| v.value_reference == r)
                .and_then(|v| v.start)
                .unwrap_or(0.0)
        };
        Parameters {
            kinematics: SurfaceKinematics {
                lever_arm_m: start(vr::LEVER_ARM),
                neutral_position_m: start(vr::NEUTRAL_ROD_POSITION),
                min_deflection_rad: start(vr::DEFLECTION_MIN),
                max_deflection_rad: start(vr::DEFLECTION_MAX),
            },
            kp: start(vr::KP),
            ki: start(vr::KI),
            flow_gain: start(vr::FLOW_GAIN),
            load_mass: start(vr::LOAD_MASS),
            internal_step: start(vr::INTERNAL_STEP),
            pump_configuration: start(vr::PUMP_CONFIGURATION) as i32,
            motor_model: start(vr::MOTOR_MODEL) as i32,
        }
    }
}

/// Saved FMU state.
#[derive(Serialize, Deserialize)]
struct Saved {
    parameters: Parameters,
    inputs: [f64; 2],
    initialized: bool,
    actuator: Option<VsdehaState>,
}

pub struct VsdehaFmu {
    /// elevon configuration and the two pump configurations' data, loaded once
    config: VsdehaConfig,
    data: [VsdehaData; 2],
    pub parameters: Parameters,
    deflection_command_rad: f64,
    hinge_moment_nm: f64,
    actuator: Option<Vsdeha>,
    initialized: bool,
    resources: PathBuf,
}

/// The unit names and maps of the two pump configurations.
const PUMP_SETS: [(&[&str], &str); 2] = [
    (&["p1_2.5", "p2_4", "p3_6"], "maps/bench"),
    (&["u_3", "p3_6"], "maps/pair_3_6"),
];

impl VsdehaFmu {
    pub fn load(resources: &Path) -> Result<Self, String> {
        let config =
            VsdehaConfig::load(&resources.join("vsdeha/elevon.toml")).map_err(|e| e.to_string())?;
        let load_set = |k: usize| -> Result<VsdehaData, String> {
            let mut c = config.clone();
            c.pump.units = PUMP_SETS[k].0.iter().map(|s| s.to_string()).collect();
            c.pump.maps_dir = PUMP_SETS[k].1.to_string();
            VsdehaData::load(&c, resources).map_err(|e| e.to_string())
        };
        let data = [load_set(0)?, load_set(1)?];
        Ok(VsdehaFmu {
            config,
            data,
            parameters: Parameters::defaults(),
            deflection_command_rad: 0.0,
            hinge_moment_nm: 0.0,
            actuator: None,
            initialized: false,
            resources: resources.to_owned(),
        })
    }

    pub fn resources(&self) -> &Path {
        &self.resources
    }

    /// The VSDEHA configuration the parameters describe.
    pub fn effective_config(&self) -> VsdehaConfig {
        let p = &self.parameters;
        let mut c = self.config.clone();
        let k = p.pump_configuration.clamp(0, 1) as usize;
        c.pump.units = PUMP_SETS[k].0.iter().map(|s| s.to_string()).collect();
        c.pump.maps_dir = PUMP_SETS[k].1.to_string();
        c.motor.model = if p.motor_model == 0 {
            MotorModelKind::Reduced
        } else {
            MotorModelKind::Dq
        };
        c.control.position.kp = p.kp;
        c.control.position.ki_per_s = p.ki;
        c.control.position.flow_gain_m2_s = p.flow_gain;
        c.cylinder.mass_kg = p.load_mass;
        c.step_s = p.internal_step;
        c
    }

    fn build(&self) -> Result<Vsdeha, String> {
        let cfg = self.effective_config();
        cfg.validate()?;
        let k = &self.parameters.kinematics;
        if k.neutral_position_m + k.lever_arm_m * k.max_deflection_rad
            > cfg.cylinder.stroke_m + 1e-12
            || k.neutral_position_m + k.lever_arm_m * k.min_deflection_rad < -1e-12
        {
            return Err(format!(
                "the surface limits need rod travel {:.4}…{:.4} m, outside the {} m stroke",
                k.neutral_position_m + k.lever_arm_m * k.min_deflection_rad,
                k.neutral_position_m + k.lever_arm_m * k.max_deflection_rad,
                cfg.cylinder.stroke_m
            ));
        }
        if k.min_deflection_rad >= k.max_deflection_rad {
            return Err("deflection_min must be below deflection_max".into());
        }
        let data = &self.data[self.parameters.pump_configuration.clamp(0, 1) as usize];
        let x0 = k.rod_reference(0.0);
        Ok(Vsdeha::new_loaded(
            cfg,
            data,
            x0,
            k.rod_force(self.hinge_moment_nm),
        ))
    }

    /// The actuator, built from the present parameters if not yet initialised (outputs during
    /// initialisation mode come from it).
    fn actuator(&mut self) -> Option<&Vsdeha> {
        if self.actuator.is_none() || !self.initialized {
            self.actuator = self.build().ok();
        }
        self.actuator.as_ref()
    }

    fn input(&self) -> RodInput {
        let k = &self.parameters.kinematics;
        RodInput {
            position_reference_m: k.rod_reference(self.deflection_command_rad),
            external_force_n: k.rod_force(self.hinge_moment_nm),
            load_stiffness_n_m: 0.0,
        }
    }
}

impl FmuModel for VsdehaFmu {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable] {
        all_variables()
    }

    fn instantiate(resources: &Path) -> Result<Self, String> {
        VsdehaFmu::load(resources)
    }

    fn reset(&mut self) {
        self.parameters = Parameters::defaults();
        self.deflection_command_rad = 0.0;
        self.hinge_moment_nm = 0.0;
        self.actuator = None;
        self.initialized = false;
    }

    fn get_real(&mut self, r: u32) -> f64 {
        match r {
            vr::DEFLECTION_COMMAND => return self.deflection_command_rad,
            vr::HINGE_MOMENT => return self.hinge_moment_nm,
            vr::LEVER_ARM => return self.parameters.kinematics.lever_arm_m,
            vr::NEUTRAL_ROD_POSITION => return self.parameters.kinematics.neutral_position_m,
            vr::DEFLECTION_MIN => return self.parameters.kinematics.min_deflection_rad,
            vr::DEFLECTION_MAX => return self.parameters.kinematics.max_deflection_rad,
            vr::KP => return self.parameters.kp,
            vr::KI => return self.parameters.ki,
            vr::FLOW_GAIN => return self.parameters.flow_gain,
            vr::LOAD_MASS => return self.parameters.load_mass,
            vr::INTERNAL_STEP => return self.parameters.internal_step,
            _ => {}
        }
        let k = self.parameters.kinematics;
        let Some(a) = self.actuator() else {
            return f64::NAN;
        };
        let s = &a.state;
        let e = &s.energy;
        match r {
            vr::DEFLECTION => k.deflection(s.position_m),
            vr::DEFLECTION_RATE => s.velocity_m_s / k.lever_arm_m,
            vr::ROD_POSITION => s.position_m,
            vr::ROD_VELOCITY => s.velocity_m_s,
            vr::PRESSURE_EXTEND => s.extend_pressure_pa,
            vr::PRESSURE_RETRACT => s.retract_pressure_pa,
            vr::PRESSURE_SUPPLY => s.supply_pressure_pa,
            vr::PUMP_SPEED => a.speed_rad_s(),
            vr::PUMP_SPEED_COMMAND => s.speed_command_rad_s,
            vr::PUMP_TORQUE => s.pump_torque_nm,
            vr::FLOW_DEMAND => s.demand.0,
            vr::ELECTRICAL_POWER => s.electrical_power_w,
            vr::ENERGY_ELECTRICAL => e.electrical_j(),
            vr::ENERGY_SHAFT => e.shaft_j(),
            vr::ENERGY_DHP_HYDRAULIC => e.dhp_hydraulic_j,
            vr::ENERGY_CYLINDER_HYDRAULIC => e.cylinder_hydraulic_j,
            vr::ENERGY_CYLINDER_MECHANICAL => e.cylinder_mechanical_j,
            vr::ENERGY_BALANCE_RESIDUAL => e.residual_j(),
            _ => f64::NAN,
        }
    }

    fn get_integer(&mut self, r: u32) -> i32 {
        match r {
            vr::PUMP_CONFIGURATION => self.parameters.pump_configuration,
            vr::MOTOR_MODEL => self.parameters.motor_model,
            vr::ACTIVE_UNITS => self
                .actuator()
                .map(|a| a.active_units() as i32)
                .unwrap_or(0),
            _ => 0,
        }
    }

    fn get_boolean(&mut self, r: u32) -> bool {
        let Some(a) = self.actuator() else {
            return false;
        };
        match r {
            vr::VALVE_SUPPLY_EXTEND..=vr::VALVE_BRAKE_RETRACT => {
                a.state.manifold_command[(r - vr::VALVE_SUPPLY_EXTEND) as usize]
            }
            vr::ASSISTIVE_LOAD => a.state.assistive,
            vr::LOCKER => a.locked(),
            _ => false,
        }
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), String> {
        let var = all_variables().iter().find(|x| x.value_reference == r);
        if let Some(var) = var {
            if var.min.is_some_and(|m| v < m) || var.max.is_some_and(|m| v > m) {
                return Err(format!(
                    "'{}' = {v} is outside [{:?}, {:?}]",
                    var.name, var.min, var.max
                ));
            }
        }
        let p = &mut self.parameters;
        match r {
            vr::DEFLECTION_COMMAND => self.deflection_command_rad = v,
            vr::HINGE_MOMENT => self.hinge_moment_nm = v,
            vr::LEVER_ARM => p.kinematics.lever_arm_m = v,
            vr::NEUTRAL_ROD_POSITION => p.kinematics.neutral_position_m = v,
            vr::DEFLECTION_MIN => p.kinematics.min_deflection_rad = v,
            vr::DEFLECTION_MAX => p.kinematics.max_deflection_rad = v,
            vr::KP => p.kp = v,
            vr::KI => p.ki = v,
            vr::FLOW_GAIN => p.flow_gain = v,
            vr::LOAD_MASS => p.load_mass = v,
            vr::INTERNAL_STEP => p.internal_step = v,
            _ => return Err(format!("value reference {r} cannot be set")),
        }
        Ok(())
    }

    fn set_integer(&mut self, r: u32, v: i32) -> Result<(), String> {
        if !(0..=1).contains(&v) {
            return Err(format!("value reference {r}: {v} is not 0 or 1"));
        }
        match r {
            vr::PUMP_CONFIGURATION => self.parameters.pump_configuration = v,
            vr::MOTOR_MODEL => self.parameters.motor_model = v,
            _ => return Err(format!("value reference {r} cannot be set")),
        }
        Ok(())
    }

    fn set_boolean(&mut self, r: u32, _v: bool) -> Result<(), String> {
        Err(format!("value reference {r} cannot be set"))
    }

    fn initialize(&mut self, start_time_s: f64) -> Result<(), String> {
        let mut a = self.build()?;
        a.state.time_s = start_time_s;
        a.state.next_control_s = start_time_s;
        self.actuator = Some(a);
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, h: f64) -> Result<(), String> {
        let input = self.input();
        let a = self.actuator.as_mut().ok_or("not initialised")?;
        a.advance(h, &input);
        let s = &a.state;
        if !(s.position_m.is_finite()
            && s.extend_pressure_pa.is_finite()
            && s.energy.electrical_j().is_finite())
        {
            return Err(format!("the solution diverged at t = {} s", s.time_s));
        }
        Ok(())
    }

    fn time_s(&self) -> f64 {
        self.actuator
            .as_ref()
            .map(|a| a.state.time_s)
            .unwrap_or(0.0)
    }

    fn save_state(&self) -> Result<Vec<u8>, String> {
        let saved = Saved {
            parameters: self.parameters,
            inputs: [self.deflection_command_rad, self.hinge_moment_nm],
            initialized: self.initialized,
            actuator: if self.initialized {
                self.actuator.as_ref().map(|a| a.state.clone())
            } else {
                None
            },
        };
        serde_json::to_vec(&saved).map_err(|e| e.to_string())
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let saved: Saved =
            serde_json::from_slice(bytes).map_err(|e| format!("corrupt state: {e}"))?;
        self.parameters = saved.parameters;
        self.deflection_command_rad = saved.inputs[0];
        self.hinge_moment_nm = saved.inputs[1];
        self.initialized = saved.initialized;
        self.actuator = match saved.actuator {
            Some(state) => {
                let mut a = self.build()?;
                if state.unit_pressure_pa.len() != a.state.unit_pressure_pa.len() {
                    return Err("state belongs to another pump configuration".into());
                }
                a.state = state;
                Some(a)
            }
            None => None,
        };
        Ok(())
    }
}
