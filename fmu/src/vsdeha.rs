//! The VSDEHA (§5.1, Figures 5.1/5.2) composed from its components.
//!
//! Hydraulic nodes: one outlet volume per pump unit, the supply line, the extend side and the
//! retract side of the cylinder; the pressurised return line is a fixed-pressure boundary (the
//! bench's HPU with its accumulator, §6.1). The piston velocity is solved together with the
//! pressures, implicitly; position, friction bristles, valves and the drive are stepped around
//! that solve.

use crate::config::{UnitsFile, VsdehaConfig};
use crate::control::assistive_load;
use crate::control::delay_control::DelayControl;
use crate::control::position_controller::{FlowDemand, PositionController};
use crate::control::pump_unit_selector;
use crate::control::valve_selector::{ManifoldCommand, ValveSelector};
use crate::control::Direction;
use crate::energy::EnergyLedger;
use crate::hydraulics::flow::{orifice_then_throttle, turbulent, Flow};
use crate::hydraulics::friction::LuGre;
use crate::hydraulics::network::{self, Assembly, Port, Vector, MAX_UNKNOWNS};
use crate::hydraulics::seat_valve::SeatValve;
use crate::motor::{Drive, MotorParams};
use crate::pump::curve::combination_speed;
use crate::pump::{PumpMaps, UnitCurve};
use crate::ModelError;
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

/// Inputs held over a step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RodInput {
    /// rod position reference from the stroke's retracted end, m
    pub position_reference_m: f64,
    /// external force on the rod, positive resisting extension, N
    pub external_force_n: f64,
    /// load stiffness adding k·x to that force (spring load of §7.3), N/m
    pub load_stiffness_n_m: f64,
}

/// Indices of the manifold valves.
const SUPPLY_EXT: usize = 0;
const SUPPLY_RET: usize = 1;
const RETURN_EXT: usize = 2;
const RETURN_RET: usize = 3;
const BRAKE_EXT: usize = 4;
const BRAKE_RET: usize = 5;

/// Everything that changes in time. Serialisable: an FMU state is this struct.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VsdehaState {
    pub time_s: f64,
    pub position_m: f64,
    pub velocity_m_s: f64,
    pub friction: LuGre,
    pub unit_pressure_pa: Vec<f64>,
    pub supply_pressure_pa: f64,
    pub extend_pressure_pa: f64,
    pub retract_pressure_pa: f64,
    pub pump_valves: Vec<SeatValve>,
    pub manifold_valves: Vec<SeatValve>,
    pub drive: Drive,
    pub controller: PositionController,
    pub selector: ValveSelector,
    pub manifold_delay: DelayControl,
    pub pump_delay: DelayControl,
    pub next_control_s: f64,
    pub speed_command_rad_s: f64,
    pub demand: (f64, bool),
    pub assistive: bool,
    pub active_units: u8,
    pub manifold_command: [bool; 6],
    pub unit_flow_m3_s: Vec<f64>,
    pub pump_torque_nm: f64,
    pub electrical_power_w: f64,
    pub energy: EnergyLedger,
    /// compression energy at the start, J
    pub initial_stored_j: f64,
    pub newton_iterations_max: u32,
    pub newton_iterations_total: u64,
    pub steps_total: u64,
}

/// The actuator: fixed data plus state.
#[derive(Debug, Clone)]
pub struct Vsdeha {
    pub config: VsdehaConfig,
    pub units: Vec<UnitCurve>,
    pub maps: Arc<PumpMaps>,
    pub motor: MotorParams,
    pub state: VsdehaState,
}

/// Data loaded once from `resources/` and shared by every instance built from it.
#[derive(Debug, Clone)]
pub struct VsdehaData {
    pub units: Vec<UnitCurve>,
    pub maps: Arc<PumpMaps>,
    pub motor: MotorParams,
}

impl VsdehaData {
    pub fn load(config: &VsdehaConfig, resources: &Path) -> Result<Self, ModelError> {
        let units_path = resources.join(&config.pump.units_file);
        let file: UnitsFile = crate::config::read_toml(&units_path)?;
        let units = config
            .pump
            .units
            .iter()
            .map(|name| {
                file.units.get(name).cloned().ok_or_else(|| {
                    ModelError::parse(
                        &units_path,
                        format!("no unit named '{name}' (config pump.units)"),
                    )
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let maps = PumpMaps::read_csv(&resources.join(&config.pump.maps_dir))?;
        let mut motor = MotorParams::load(&resources.join(&config.motor.dir))?;
        motor.load_inertia_kg_m2 = config.pump.inertia_kg_m2;
        motor.speed_reference_filter = config.motor.speed_reference_filter;
        Ok(VsdehaData {
            units,
            maps: Arc::new(maps),
            motor,
        })
    }
}

/// Hydraulic pressures of one Newton iterate.
#[derive(Debug, Clone, Copy)]
struct Nodes<'a> {
    units: &'a [f64],
    supply: f64,
    ext: f64,
    ret: f64,
}

/// Kinds of restriction, for the energy ledger.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Element {
    PumpValve,
    UnitCheck,
    Manifold,
    ReliefOrLeak,
}

impl Vsdeha {
    /// Builds an actuator at rest at `initial_position_m`, every line at return pressure but the
    /// side that carries `initial_force_n` (positive: the extend side), so the locked cylinder
    /// starts in equilibrium with its load.
    pub fn new_loaded(
        config: VsdehaConfig,
        data: &VsdehaData,
        initial_position_m: f64,
        initial_force_n: f64,
    ) -> Self {
        let mut v = Self::new(config, data, initial_position_m);
        let (p_t, c) = (v.config.return_pressure_pa, v.config.cylinder);
        if initial_force_n >= 0.0 {
            v.state.extend_pressure_pa =
                (initial_force_n + p_t * c.area_retract_m2) / c.area_extend_m2;
        } else {
            v.state.retract_pressure_pa =
                (p_t * c.area_extend_m2 - initial_force_n) / c.area_retract_m2;
        }
        v.state.initial_stored_j = v.compression_energy();
        v
    }

    /// Builds an actuator at rest at `initial_position_m`, every line at return pressure.
    pub fn new(config: VsdehaConfig, data: &VsdehaData, initial_position_m: f64) -> Self {
        let n = data.units.len();
        let p_t = config.return_pressure_pa;
        let idle = config.pump.idle_speed_rad_s;
        let c = &config.control;
        let state = VsdehaState {
            time_s: 0.0,
            position_m: initial_position_m,
            velocity_m_s: 0.0,
            friction: LuGre::default(),
            unit_pressure_pa: vec![p_t; n],
            supply_pressure_pa: p_t,
            extend_pressure_pa: p_t,
            retract_pressure_pa: p_t,
            pump_valves: vec![SeatValve::new(config.pump_valve); n],
            manifold_valves: vec![SeatValve::new(config.manifold.valve); 6],
            drive: Drive::new(config.motor.model, &data.motor, idle),
            controller: PositionController::default(),
            selector: ValveSelector::default(),
            manifold_delay: DelayControl::new(6, c.manifold_sync_delay_s, 0.0),
            pump_delay: DelayControl::new(n, 0.0, c.pump_sync_delay_s),
            next_control_s: 0.0,
            speed_command_rad_s: idle,
            demand: (0.0, true),
            assistive: false,
            active_units: 0,
            manifold_command: [false; 6],
            unit_flow_m3_s: vec![0.0; n],
            pump_torque_nm: 0.0,
            electrical_power_w: 0.0,
            energy: EnergyLedger::default(),
            initial_stored_j: 0.0,
            newton_iterations_max: 0,
            newton_iterations_total: 0,
            steps_total: 0,
        };
        let mut v = Vsdeha {
            config,
            units: data.units.clone(),
            maps: data.maps.clone(),
            motor: data.motor.clone(),
            state,
        };
        v.state.initial_stored_j = v.compression_energy();
        v
    }

    fn n_units(&self) -> usize {
        self.units.len()
    }

    fn compression_energy(&self) -> f64 {
        let s = &self.state;
        let cyl = &self.config.cylinder;
        let beta = self.config.fluid.bulk_modulus_pa;
        let mut e = 0.5 * self.config.pump.supply_volume_m3 * s.supply_pressure_pa.powi(2);
        for p in &s.unit_pressure_pa {
            e += 0.5 * self.config.pump.unit_outlet_volume_m3 * p * p;
        }
        e += 0.5 * cyl.volume_extend(s.position_m) * s.extend_pressure_pa.powi(2);
        e += 0.5 * cyl.volume_retract(s.position_m) * s.retract_pressure_pa.powi(2);
        e / beta
    }

    /// External load force on the rod, N, and its gradient with position.
    fn load_force(input: &RodInput, x: f64) -> (f64, f64) {
        (
            input.external_force_n + input.load_stiffness_n_m * x,
            input.load_stiffness_n_m,
        )
    }

    /// Runs the control chain of Figure 5.8 once.
    fn control(&mut self, input: &RodInput) {
        let cfg = &self.config;
        let s = &mut self.state;
        let t = s.time_s;
        let demand: FlowDemand = s.controller.step(
            &cfg.control.position,
            cfg.control.sample_period_s,
            input.position_reference_m,
            s.position_m,
        );
        s.demand = (demand.flow_m3_s, demand.locked);
        let system_pressure = s.extend_pressure_pa.max(s.retract_pressure_pa);
        let idle = cfg.pump.idle_speed_rad_s;
        let pump = pump_unit_selector::select(
            &self.maps,
            &self.units,
            system_pressure,
            demand.flow_m3_s,
            idle,
        );
        let wanted_direction = if pump.combination == 0 {
            Direction::Hold
        } else {
            Direction::from_flow(demand.flow_m3_s)
        };
        let (direction, combination) = s.selector.step(
            t,
            cfg.control.min_valve_change_interval_s,
            wanted_direction,
            pump.combination,
        );
        // assistive-load block; the locker resets it
        let external_load = s.extend_pressure_pa * cfg.cylinder.area_extend_m2
            - s.retract_pressure_pa * cfg.cylinder.area_retract_m2;
        s.assistive = cfg.control.assistive_load_enabled
            && !demand.locked
            && assistive_load::is_assistive(external_load, demand.flow_m3_s);
        let manifold = ManifoldCommand::for_direction(direction, s.assistive).as_array();
        s.manifold_command
            .copy_from_slice(s.manifold_delay.step(t, &manifold));
        let units: Vec<bool> = (0..self.units.len())
            .map(|k| combination as usize & (1 << k) != 0)
            .collect();
        let delayed = s.pump_delay.step(t, &units);
        s.active_units = delayed
            .iter()
            .enumerate()
            .fold(0u8, |m, (k, &on)| if on { m | (1 << k) } else { m });
        // motor speed for the accepted combination (the speed map's value at this demand)
        s.speed_command_rad_s = if combination == 0 {
            idle
        } else {
            let q = demand
                .flow_m3_s
                .abs()
                .min(*self.maps.flows_m3_s.last().unwrap_or(&0.0));
            combination_speed(&self.units, combination as usize, q, system_pressure).clamp(
                self.maps.spec.min_speed_rad_s,
                self.maps.spec.max_speed_rad_s,
            )
        };
    }

    /// Visits every restriction of the network at the pressures `p`.
    fn visit(&self, p: &Nodes, mut f: impl FnMut(Port, Port, f64, f64, Flow, Element)) {
        let n = self.n_units();
        let rho = self.config.fluid.density_kg_m3;
        let p_t = self.config.return_pressure_pa;
        let m = &self.config.manifold;
        let s = &self.state;
        let (supply, ext, ret) = (Port::Node(n), Port::Node(n + 1), Port::Node(n + 2));
        let tank = Port::Boundary;
        for k in 0..n {
            let u = Port::Node(k);
            f(
                u,
                tank,
                p.units[k],
                p_t,
                s.pump_valves[k].flow(rho, p.units[k] - p_t),
                Element::PumpValve,
            );
            f(
                u,
                supply,
                p.units[k],
                p.supply,
                self.config.unit_check_valve.flow(p.units[k] - p.supply),
                Element::UnitCheck,
            );
        }
        f(
            supply,
            tank,
            p.supply,
            p_t,
            self.config.supply_relief.flow(p.supply - p_t),
            Element::ReliefOrLeak,
        );
        let mv = &s.manifold_valves;
        let npath = m.valves_per_path;
        let valve = |i: usize, dp: f64| turbulent(npath * mv[i].k_now(rho, dp >= 0.0), dp);
        f(
            supply,
            ext,
            p.supply,
            p.ext,
            valve(SUPPLY_EXT, p.supply - p.ext),
            Element::Manifold,
        );
        f(
            supply,
            ret,
            p.supply,
            p.ret,
            valve(SUPPLY_RET, p.supply - p.ret),
            Element::Manifold,
        );
        f(
            ext,
            tank,
            p.ext,
            p_t,
            valve(RETURN_EXT, p.ext - p_t),
            Element::Manifold,
        );
        f(
            ret,
            tank,
            p.ret,
            p_t,
            valve(RETURN_RET, p.ret - p_t),
            Element::Manifold,
        );
        let brake = |i: usize, dp: f64| {
            orifice_then_throttle(
                npath * mv[i].k_now(rho, dp >= 0.0),
                m.brake_throttle_m5_ns,
                dp,
            )
        };
        f(
            ext,
            tank,
            p.ext,
            p_t,
            brake(BRAKE_EXT, p.ext - p_t),
            Element::Manifold,
        );
        f(
            ret,
            tank,
            p.ret,
            p_t,
            brake(BRAKE_RET, p.ret - p_t),
            Element::Manifold,
        );
        f(
            tank,
            ext,
            p_t,
            p.ext,
            m.anti_cavitation.flow(p_t - p.ext),
            Element::ReliefOrLeak,
        );
        f(
            tank,
            ret,
            p_t,
            p.ret,
            m.anti_cavitation.flow(p_t - p.ret),
            Element::ReliefOrLeak,
        );
        f(
            ext,
            tank,
            p.ext,
            p_t,
            m.chamber_relief.flow(p.ext - p_t),
            Element::ReliefOrLeak,
        );
        f(
            ret,
            tank,
            p.ret,
            p_t,
            m.chamber_relief.flow(p.ret - p_t),
            Element::ReliefOrLeak,
        );
        let k_leak = self.config.cylinder.leakage_m5_ns;
        f(
            ext,
            ret,
            p.ext,
            p.ret,
            crate::hydraulics::flow::laminar(k_leak, p.ext - p.ret),
            Element::ReliefOrLeak,
        );
    }

    /// Implicit hydraulic–mechanical step at shaft speed `omega`.
    fn solve_hydraulics(&mut self, dt: f64, omega: f64, input: &RodInput) -> [f64; 3] {
        let n = self.n_units();
        let (i_s, i_e, i_r, i_v) = (n, n + 1, n + 2, n + 3);
        let nu = n + 4;
        let cfg = &self.config;
        let cyl = &cfg.cylinder;
        let beta = cfg.fluid.bulk_modulus_pa;
        let p_suction = cfg.pump.suction_pressure_pa;
        let s0 = &self.state;
        let x0 = s0.position_m;
        let caps = {
            let mut c = [0.0; MAX_UNKNOWNS];
            for ck in c.iter_mut().take(n) {
                *ck = cfg.pump.unit_outlet_volume_m3 / beta;
            }
            c[i_s] = cfg.pump.supply_volume_m3 / beta;
            c[i_e] = cyl.volume_extend(x0) / beta;
            c[i_r] = cyl.volume_retract(x0) / beta;
            c
        };
        let old = {
            let mut y = Vector::zeros();
            for k in 0..n {
                y[k] = s0.unit_pressure_pa[k];
            }
            y[i_s] = s0.supply_pressure_pa;
            y[i_e] = s0.extend_pressure_pa;
            y[i_r] = s0.retract_pressure_pa;
            y[i_v] = s0.velocity_m_s;
            y
        };
        let mut unit_scale = Vector::from_element(1.0e6);
        unit_scale[i_v] = 0.1;
        let mut eq_scale = Vector::from_element(1.0e-4);
        eq_scale[i_v] = 1.0e4;
        let mut tolerance = Vector::from_element(100.0);
        tolerance[i_v] = 1.0e-6;
        let friction = self.config.friction;
        let this = &*self;
        let assemble = |y: &Vector, asm: &mut Assembly| {
            let units_p: [f64; MAX_UNKNOWNS] =
                std::array::from_fn(|k| if k < n { y[k] } else { 0.0 });
            let nodes = Nodes {
                units: &units_p[..n],
                supply: y[i_s],
                ext: y[i_e],
                ret: y[i_r],
            };
            for i in 0..(n + 3) {
                asm.capacitance(i, caps[i], dt, y[i], old[i]);
            }
            for k in 0..n {
                let (q, dq) = this.units[k].flow(omega, y[k] - p_suction);
                asm.source(k, q, dq);
            }
            this.visit(&nodes, |a, b, _, _, f, _| asm.flow(a, b, f));
            // piston: chamber continuity terms and the equation of motion (eq. 5.8)
            let v = y[i_v];
            asm.residual[i_e] += cyl.area_extend_m2 * v;
            asm.jacobian[(i_e, i_v)] += cyl.area_extend_m2;
            asm.residual[i_r] -= cyl.area_retract_m2 * v;
            asm.jacobian[(i_r, i_v)] -= cyl.area_retract_m2;
            let x = x0 + dt * v;
            let (f_load, k_load) = Self::load_force(input, x);
            let (f_stop, k_stop) = cyl.end_stop(x);
            let fr = s0.friction.evaluate(&friction, dt, v);
            let m = cyl.mass_kg;
            asm.residual[i_v] = m * (v - old[i_v]) / dt
                - (y[i_e] * cyl.area_extend_m2
                    - y[i_r] * cyl.area_retract_m2
                    - fr.force_n
                    - f_load
                    + f_stop);
            asm.jacobian[(i_v, i_v)] = m / dt + fr.dforce_dv + k_load * dt - k_stop * dt;
            asm.jacobian[(i_v, i_e)] = -cyl.area_extend_m2;
            asm.jacobian[(i_v, i_r)] = cyl.area_retract_m2;
        };
        let solution = network::solve(nu, old, &unit_scale, &eq_scale, &tolerance, 20, assemble);
        let y = solution.y;
        let iterations = solution.iterations;
        let friction_eval = s0.friction.evaluate(&friction, dt, y[i_v]);
        // accept the step
        let v = y[i_v];
        let s = &mut self.state;
        s.newton_iterations_max = s.newton_iterations_max.max(iterations);
        s.newton_iterations_total += iterations as u64;
        s.steps_total += 1;
        for k in 0..n {
            s.unit_pressure_pa[k] = y[k];
        }
        s.supply_pressure_pa = y[i_s];
        s.extend_pressure_pa = y[i_e];
        s.retract_pressure_pa = y[i_r];
        s.velocity_m_s = v;
        s.position_m = x0 + dt * v;
        s.friction.bristle_m = friction_eval.bristle_m;
        let (f_load, _) = Self::load_force(input, s.position_m);
        let (f_stop, _) = cyl.end_stop(s.position_m);
        [friction_eval.force_n, f_load, f_stop]
    }

    /// Integrates the hydraulic part of the ledger over the accepted step.
    fn account(&mut self, dt: f64, omega: f64, forces: [f64; 3]) {
        let n = self.n_units();
        let p_t = self.config.return_pressure_pa;
        let p_s = self.config.pump.suction_pressure_pa;
        let cyl = self.config.cylinder;
        let units_p: [f64; MAX_UNKNOWNS] = std::array::from_fn(|k| {
            if k < n {
                self.state.unit_pressure_pa[k]
            } else {
                0.0
            }
        });
        let nodes = Nodes {
            units: &units_p[..n],
            supply: self.state.supply_pressure_pa,
            ext: self.state.extend_pressure_pa,
            ret: self.state.retract_pressure_pa,
        };
        let mut dhp = 0.0;
        let mut torque = 0.0;
        let mut suction_draw = 0.0;
        for k in 0..n {
            let dp = units_p[k] - p_s;
            let (q, _) = self.units[k].flow(omega, dp);
            self.state.unit_flow_m3_s[k] = q;
            torque += self.units[k].torque(omega, dp);
            dhp += dp * q;
            suction_draw += p_s * q;
        }
        let mut losses = [0.0; 4];
        let mut to_tank = 0.0;
        self.visit(&nodes, |a, b, pa, pb, f, kind| {
            let i = match kind {
                Element::PumpValve => 0,
                Element::UnitCheck => 1,
                Element::Manifold => 2,
                Element::ReliefOrLeak => 3,
            };
            losses[i] += (pa - pb) * f.q;
            if b == Port::Boundary {
                to_tank += p_t * f.q;
            }
            if a == Port::Boundary {
                to_tank -= p_t * f.q;
            }
        });
        let s = &mut self.state;
        let v = s.velocity_m_s;
        let e = &mut s.energy;
        e.dhp_hydraulic_j += dhp * dt;
        e.pump_valve_loss_j += losses[0] * dt;
        e.check_valve_loss_j += losses[1] * dt;
        e.manifold_loss_j += losses[2] * dt;
        e.relief_and_leakage_loss_j += losses[3] * dt;
        e.return_line_exchange_j += (to_tank - suction_draw) * dt;
        e.cylinder_hydraulic_j += (s.extend_pressure_pa * cyl.area_extend_m2
            - s.retract_pressure_pa * cyl.area_retract_m2)
            * v
            * dt;
        let [f_fric, f_load, f_stop] = forces;
        e.friction_loss_j += f_fric * v * dt;
        e.cylinder_mechanical_j += f_load * v * dt;
        e.end_stop_j -= f_stop * v * dt;
        e.kinetic_change_j = 0.5 * cyl.mass_kg * v * v;
        s.pump_torque_nm = torque;
        let stored = self.compression_energy();
        self.state.energy.compression_stored_change_j = stored - self.state.initial_stored_j;
        self.state.energy.drive = *self.state.drive.energy();
    }

    /// Advances one internal step.
    fn internal_step(&mut self, dt: f64, input: &RodInput) {
        if self.state.time_s + 1e-12 >= self.state.next_control_s {
            self.control(input);
            self.state.next_control_s += self.config.control.sample_period_s;
        }
        let s = &mut self.state;
        let manifold = s.manifold_command;
        for (valve, &cmd) in s.manifold_valves.iter_mut().zip(manifold.iter()) {
            valve.step(dt, cmd);
        }
        for (k, valve) in s.pump_valves.iter_mut().enumerate() {
            valve.step(dt, s.active_units & (1 << k) != 0);
        }
        let load_torque = s.pump_torque_nm;
        let out = s.drive.step(
            dt,
            self.config.motor.substeps,
            s.speed_command_rad_s,
            load_torque,
        );
        s.electrical_power_w = out.electrical_power_w;
        let omega = out.speed_rad_s;
        let forces = self.solve_hydraulics(dt, omega, input);
        self.account(dt, omega, forces);
        self.state.time_s += dt;
    }

    /// Advances by `dt` (any length) in internal steps of exactly `config.step_s`; a length that
    /// is not a whole number of internal steps ends with one shorter step. Ten calls of 1 ms
    /// therefore run the very same internal steps as one call of 10 ms.
    pub fn advance(&mut self, dt: f64, input: &RodInput) {
        let h = self.config.step_s;
        let ratio = dt / h;
        let whole = ratio.round();
        let (n, rest) = if (ratio - whole).abs() < 1e-9 {
            (whole as usize, 0.0)
        } else {
            (ratio.floor() as usize, dt - ratio.floor() * h)
        };
        for _ in 0..n {
            self.internal_step(h, input);
        }
        if rest > 1e-12 {
            self.internal_step(rest, input);
        }
    }

    pub fn speed_rad_s(&self) -> f64 {
        self.state.drive.speed_rad_s()
    }

    /// Unit combination for which the pump valves are energised (bit mask).
    pub fn active_units(&self) -> u8 {
        self.state.active_units
    }

    pub fn locked(&self) -> bool {
        self.state.demand.1
    }
}

impl Vsdeha {
    /// Names of the signals [`Vsdeha::signal_values`] gives, each with its SI unit.
    pub fn signal_names(&self) -> Vec<String> {
        let mut v: Vec<String> = [
            "time_s",
            "position_m",
            "velocity_m_s",
            "pressure_extend_pa",
            "pressure_retract_pa",
            "pressure_supply_pa",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        for k in 0..self.n_units() {
            v.push(format!("pressure_unit{}_pa", k + 1));
        }
        for k in 0..self.n_units() {
            v.push(format!("flow_unit{}_m3_s", k + 1));
        }
        for s in [
            "speed_rad_s",
            "speed_command_rad_s",
            "active_units",
            "flow_demand_m3_s",
            "locked",
            "assistive_load",
            "valve_supply_extend",
            "valve_supply_retract",
            "valve_return_extend",
            "valve_return_retract",
            "valve_brake_extend",
            "valve_brake_retract",
            "pump_torque_nm",
            "electrical_power_w",
            "energy_electrical_j",
            "energy_shaft_j",
            "energy_dhp_hydraulic_j",
            "energy_cylinder_hydraulic_j",
            "energy_cylinder_mechanical_j",
        ] {
            v.push(s.to_string());
        }
        v
    }

    /// Present values of the signals named by [`Vsdeha::signal_names`].
    pub fn signal_values(&self, out: &mut Vec<f64>) {
        let s = &self.state;
        out.extend_from_slice(&[
            s.time_s,
            s.position_m,
            s.velocity_m_s,
            s.extend_pressure_pa,
            s.retract_pressure_pa,
            s.supply_pressure_pa,
        ]);
        out.extend_from_slice(&s.unit_pressure_pa);
        out.extend_from_slice(&s.unit_flow_m3_s);
        out.extend_from_slice(&[
            self.speed_rad_s(),
            s.speed_command_rad_s,
            s.active_units as f64,
            s.demand.0,
            s.demand.1 as u8 as f64,
            s.assistive as u8 as f64,
        ]);
        for v in &s.manifold_valves {
            out.push(v.opening());
        }
        let e = &s.energy;
        out.extend_from_slice(&[
            s.pump_torque_nm,
            s.electrical_power_w,
            e.electrical_j(),
            e.shaft_j(),
            e.dhp_hydraulic_j,
            e.cylinder_hydraulic_j,
            e.cylinder_mechanical_j,
        ]);
    }
}
