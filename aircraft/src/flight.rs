//! The closed loop of a roll-turn: pilot → flight control → actuators → aircraft, at a fixed
//! co-simulation step. The elevon actuators are supplied from outside (ideal, or FMUs).

use crate::data::AircraftData;
use crate::fcs::{FlightControl, PilotCommand};
use crate::ideal_actuator::IdealActuator;
use crate::scenario::{table_value, RollTurn};
use crate::simulation::{Aircraft, Observation};
use crate::surfaces::{Surface, Surfaces};
use crate::trim::{trim, Trim};
use crate::turbulence::Dryden;

/// The four elevon actuators (LOE, LIE, RIE, ROE): commands and hinge moments in, deflections
/// out, over one co-simulation step.
pub trait ElevonActuators {
    fn step(
        &mut self,
        t: f64,
        dt: f64,
        commands_rad: &[f64; 4],
        hinge_moments_nm: &[f64; 4],
    ) -> Result<[f64; 4], String>;

    /// Per elevon: electrical power (W), cumulative electrical and hydraulic energy (J), where
    /// the actuator reports them.
    fn energies(&mut self) -> Result<[ActuatorEnergy; 4], String> {
        Ok([ActuatorEnergy::default(); 4])
    }
}

/// What an actuator reports of its energy; None where it has no such output. Energies are
/// cumulative, J; powers W.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ActuatorEnergy {
    pub power_w: Option<f64>,
    pub electrical_j: Option<f64>,
    pub hydraulic_j: Option<f64>,
    /// drawn from the engine's accessory-gearbox shaft, its power now
    pub engine_shaft_j: Option<f64>,
    pub engine_shaft_power_w: Option<f64>,
    /// returned by the actuator to its supply
    pub returned_j: Option<f64>,
    /// heat into the fluid and into the electronics
    pub heat_fluid_j: Option<f64>,
    pub heat_electronics_j: Option<f64>,
    /// what the bus delivered over forward power, what the central pump delivered priced at
    /// its pressure (the parts the engine-shaft energy is made of)
    pub bus_drawn_j: Option<f64>,
    pub pump_delivered_j: Option<f64>,
}

/// ADMIRE's ideal actuator on the four elevons.
pub struct IdealElevons(pub [IdealActuator; 4]);

impl IdealElevons {
    pub fn new(data: &AircraftData, dt: f64, trim: &Trim) -> Self {
        IdealElevons(Surface::ELEVONS.map(|s| ideal_for(data, s, dt, trim.surfaces.get(s))))
    }
}

impl ElevonActuators for IdealElevons {
    fn step(&mut self, _t: f64, dt: f64, c: &[f64; 4], _h: &[f64; 4]) -> Result<[f64; 4], String> {
        Ok([0, 1, 2, 3].map(|k| self.0[k].step(dt, c[k])))
    }
}

pub fn ideal_for(data: &AircraftData, s: Surface, dt: f64, initial: f64) -> IdealActuator {
    let sd = data.surface(s);
    let ia = &data.ideal_actuator;
    IdealActuator::new(
        ia.bandwidth_rad_s,
        ia.delay_s,
        dt,
        sd.min_deg.to_radians(),
        sd.max_deg.to_radians(),
        sd.rate_limit_deg_s.to_radians(),
        initial,
    )
}

/// What the flight shows at one time: the aircraft's observation, the pilot's stick, the flight
/// control's commands and the hinge moments on every surface.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct Now {
    pub obs: Observation,
    pub pilot: PilotCommand,
    pub commands: Surfaces,
    pub hinge_moments: Surfaces,
}

/// One sample of the run.
#[derive(Debug, Clone, Copy)]
pub struct Sample {
    pub t: f64,
    pub obs: Observation,
    pub commands: Surfaces,
    pub deflections: Surfaces,
    pub hinge_moments: Surfaces,
    pub pilot: PilotCommand,
    /// the elevon actuators' energy reports (LOE, LIE, RIE, ROE)
    pub elevon_energy: [ActuatorEnergy; 4],
}

/// What changes as a flight is flown (the rest follows from its data, scenario and trim): all
/// a saved flight needs to continue exactly.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct FlightState {
    rigid: crate::rigid_body::RigidState,
    engine: crate::engine::Engine,
    time_s: f64,
    gust: crate::turbulence::Gust,
    fcs: FlightControl,
    others: [IdealActuator; 4],
    deflections: Surfaces,
    turbulence: Option<Dryden>,
}

pub struct Flight {
    pub aircraft: Aircraft,
    pub fcs: FlightControl,
    pub trim: Trim,
    pub scenario: RollTurn,
    others: [IdealActuator; 4],
    pub deflections: Surfaces,
    turbulence: Option<Dryden>,
}

/// The surfaces the harness never replaces: canards and rudder keep the ideal actuator.
pub const OTHERS: [Surface; 3] = [Surface::LeftCanard, Surface::RightCanard, Surface::Rudder];

impl Flight {
    pub fn new(data: AircraftData, scenario: RollTurn) -> Result<Self, String> {
        let (lo, hi) = data.aero.mach_range();
        if !(scenario.mach >= lo && scenario.mach <= hi) {
            return Err(format!(
                "scenario Mach {}: the aerodynamic tables cover Mach {lo}–{hi}",
                scenario.mach
            ));
        }
        let t = trim(&data, scenario.mach, scenario.altitude_m)?;
        let fcs = FlightControl::design(&data, &t, scenario.canard_ratio);
        let dt = scenario.step_s;
        let others = [OTHERS[0], OTHERS[1], OTHERS[2], Surface::LeadingEdgeFlap]
            .map(|s| ideal_for(&data, s, dt, t.surfaces.get(s)));
        let thrust = t.throttle * data.engine.max_thrust_n;
        let aircraft = Aircraft::new(data, t.state, thrust);
        let turbulence = scenario.turbulence.map(Dryden::new);
        Ok(Flight {
            aircraft,
            fcs,
            trim: t,
            scenario,
            others,
            deflections: t.surfaces,
            turbulence,
        })
    }

    /// Everything that changes as the flight is flown.
    pub fn state(&self) -> FlightState {
        FlightState {
            rigid: self.aircraft.state,
            engine: self.aircraft.engine,
            time_s: self.aircraft.time_s,
            gust: self.aircraft.gust,
            fcs: self.fcs.clone(),
            others: self.others.clone(),
            deflections: self.deflections,
            turbulence: self.turbulence.clone(),
        }
    }

    /// Continues from `state`, saved from a flight of the same data and scenario; refused when
    /// it cannot be one (turbulence where the scenario has none, or the other way).
    pub fn set_state(&mut self, state: FlightState) -> Result<(), String> {
        if state.turbulence.is_some() != self.turbulence.is_some() {
            return Err("the saved flight's turbulence is not this scenario's".into());
        }
        self.aircraft.state = state.rigid;
        self.aircraft.engine = state.engine;
        self.aircraft.time_s = state.time_s;
        self.aircraft.gust = state.gust;
        self.fcs = state.fcs;
        self.others = state.others;
        self.deflections = state.deflections;
        self.turbulence = state.turbulence;
        Ok(())
    }

    /// The pilot's commands at time t.
    fn pilot(&self, t: f64, obs: &Observation) -> PilotCommand {
        let p = &self.scenario.pilot;
        let max_p = p.max_roll_rate_deg_s.to_radians();
        let roll_rate = if p.roll_rate_deg_s.is_empty() {
            let bank_target = table_value(&p.bank_deg, t).to_radians();
            // a loaded scenario flying bank_deg has its gain (RollTurn::load)
            let gain = p.bank_gain_per_s.unwrap_or(0.0);
            (gain * (bank_target - obs.roll_rad)).clamp(-max_p, max_p)
        } else {
            table_value(&p.roll_rate_deg_s, t)
                .to_radians()
                .clamp(-max_p, max_p)
        };
        let v = obs.condition.airspeed_m_s;
        let (pitch_rate, load_factor) = if p.hold_altitude {
            // pull for the turn (q = g·tanφ·sinφ / V in a level turn) plus altitude correction;
            // the same demand as load factor (1/cosφ in a level turn) for the high-Mach law
            let phi = obs.roll_rad;
            let cos_phi = phi.cos().max(0.3);
            let turn = crate::G * phi.tan() * phi.sin() / v;
            let climb_cmd = p.altitude_gain_per_s * (self.trim.altitude_m - obs.altitude_m);
            let vertical_acc = p.climb_rate_gain_per_s * (climb_cmd - obs.climb_rate_m_s);
            (
                turn + vertical_acc / (v * cos_phi),
                (1.0 + vertical_acc / crate::G) / cos_phi,
            )
        } else {
            (0.0, 1.0)
        };
        // the longitudinal stick on top, as pitch rate and as the load factor it pulls
        let stick_q = table_value(&p.pitch_rate_deg_s, t).to_radians();
        let (pitch_rate, load_factor) =
            (pitch_rate + stick_q, load_factor + v * stick_q / crate::G);
        PilotCommand {
            roll_rate_rad_s: roll_rate,
            pitch_rate_rad_s: pitch_rate,
            load_factor,
            throttle: self.trim.throttle,
        }
    }

    /// What the flight shows before it starts, held at its trim: the trim's deflections
    /// commanded, the stick centred, the hinge moments there (what the actuators settle on
    /// before the flight is flown).
    pub fn held(&self) -> Now {
        let trim = self.trim.surfaces;
        let obs = self.aircraft.observe(&trim);
        Now {
            // at the flight condition the observation has just computed
            hinge_moments: crate::aero::hinge_moments(&self.aircraft.data, &obs.condition, &trim),
            obs,
            pilot: PilotCommand {
                roll_rate_rad_s: 0.0,
                pitch_rate_rad_s: 0.0,
                load_factor: 1.0,
                throttle: self.trim.throttle,
            },
            commands: trim,
        }
    }

    /// What the flight shows at time `t` of the scenario: the aircraft as it is, the pilot's
    /// stick, the flight control's commands (its state stepped to `t`: call once per step) and
    /// the hinge moments at the deflections in force.
    pub fn sense(&mut self, t: f64) -> Now {
        let dt = self.scenario.step_s;
        let obs = self.aircraft.observe(&self.deflections);
        let pilot = self.pilot(t, &obs);
        let commands = self
            .fcs
            .step(dt, &pilot, &obs, &self.aircraft.state.rate_body_rad_s);
        let hinge_moments =
            crate::aero::hinge_moments(&self.aircraft.data, &obs.condition, &self.deflections);
        Now {
            obs,
            pilot,
            commands,
            hinge_moments,
        }
    }

    /// ADMIRE's actuator on the canards and the rudder (the surfaces the harness never
    /// replaces), one step on `commands`, into the deflections in force.
    pub fn step_other_actuators(&mut self, dt: f64, commands: &Surfaces) {
        for (i, s) in OTHERS.iter().enumerate() {
            let v = self.others[i].step(dt, commands.get(*s));
            self.deflections.set(*s, v);
        }
    }

    /// One step from the time `now` was sensed at, with the deflections in force (the gusts
    /// drawn for the airspeed and altitude `now` saw).
    pub fn advance(&mut self, dt: f64, now: &Now) {
        if let Some(turbulence) = &mut self.turbulence {
            let span = self.aircraft.data.geometry.span_m;
            self.aircraft.gust =
                turbulence.step(dt, now.obs.condition.airspeed_m_s, now.obs.altitude_m, span);
        }
        self.aircraft
            .step(dt, &self.deflections, now.pilot.throttle);
    }

    /// Runs the scenario; `sample` sees every output interval.
    pub fn run(
        &mut self,
        elevons: &mut dyn ElevonActuators,
        mut sample: impl FnMut(&Sample),
    ) -> Result<(), String> {
        let dt = self.scenario.step_s;
        let n = (self.scenario.duration_s / dt).round() as usize;
        let every = ((self.scenario.output_interval_s / dt).round() as usize).max(1);
        for k in 0..n {
            let t = k as f64 * dt;
            let now = self.sense(t);
            if k % every == 0 {
                let elevon_energy = elevons.energies()?;
                sample(&Sample {
                    t,
                    obs: now.obs,
                    commands: now.commands,
                    deflections: self.deflections,
                    hinge_moments: now.hinge_moments,
                    pilot: now.pilot,
                    elevon_energy,
                });
            }
            let elevon_cmd = Surface::ELEVONS.map(|s| now.commands.get(s));
            let elevon_hinge = Surface::ELEVONS.map(|s| now.hinge_moments.get(s));
            let d = elevons.step(t, dt, &elevon_cmd, &elevon_hinge)?;
            for (s, v) in Surface::ELEVONS.iter().zip(d) {
                if !v.is_finite() {
                    return Err(format!(
                        "actuator of {} returned {v} at t = {t} s",
                        s.code()
                    ));
                }
                self.deflections.set(*s, v);
            }
            self.step_other_actuators(dt, &now.commands);
            self.advance(dt, &now);
        }
        Ok(())
    }
}
