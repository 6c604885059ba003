//! The hydraulic circuit of the VSDEHA: which restriction joins which node (Figure 5.1/5.2),
//! the implicit solve of pressures and piston velocity, and the energy each element takes.

use super::*;

/// Indices of the manifold valves.
pub(super) const SUPPLY_EXT: usize = 0;
pub(super) const SUPPLY_RET: usize = 1;
const RETURN_EXT: usize = 2;
const RETURN_RET: usize = 3;
const BRAKE_EXT: usize = 4;
const BRAKE_RET: usize = 5;

/// How many times a step that did not converge is halved (1/64 of the internal step: there
/// the compressibility term dominates the Jacobian and smooths the valves' kinks).
const MAX_RETRY_DEPTH: u32 = 6;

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
    pub(super) fn compression_energy(&self) -> f64 {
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

    /// Implicit hydraulic–mechanical step at shaft speed `omega`, with its energy booked. A
    /// Newton solve whose updates do not fall below the tolerance is never accepted: the step is
    /// retried as two halves (with more iterations), down to 1/64; failing that, the error
    /// names the time and the residual, the state left at the last accepted sub-step.
    pub(super) fn hydraulic_step(
        &mut self,
        dt: f64,
        omega: f64,
        input: &RodInput,
        depth: u32,
    ) -> Result<(), String> {
        match self.solve_hydraulics(dt, omega, input, depth > 0) {
            Ok(forces) => {
                self.account(dt, omega, forces);
                Ok(())
            }
            Err(_) if depth < MAX_RETRY_DEPTH => {
                self.state.newton_retries += 1;
                self.hydraulic_step(0.5 * dt, omega, input, depth + 1)?;
                self.hydraulic_step(0.5 * dt, omega, input, depth + 1)
            }
            Err(residual) => Err(format!(
                "the hydraulic solve did not converge at t = {:.6} s even at a step of {:.3e} s \
                 (scaled residual {residual:.3e})",
                self.state.time_s, dt
            )),
        }
    }

    /// One implicit solve; on success the state is moved to its end and the friction, load and
    /// end-stop forces returned; on failure the state is untouched and the residual returned.
    /// A `retry` gets more Newton iterations.
    fn solve_hydraulics(
        &mut self,
        dt: f64,
        omega: f64,
        input: &RodInput,
        retry: bool,
    ) -> Result<[f64; 3], f64> {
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
        // a retried sub-step gets more iterations: the damped Newton converges slowly where a
        // valve or a check valve sits at its switching point
        let max_iterations = if retry { 80 } else { 20 };
        let solution = network::solve(
            nu,
            old,
            &unit_scale,
            &eq_scale,
            &tolerance,
            max_iterations,
            assemble,
        );
        if !solution.converged || !solution.y.iter().all(|v| v.is_finite()) {
            return Err(solution.residual_norm);
        }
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
        Ok([friction_eval.force_n, f_load, f_stop])
    }

    /// Integrates the hydraulic part of the ledger over the accepted step.
    pub(super) fn account(&mut self, dt: f64, omega: f64, forces: [f64; 3]) {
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
}
