//! The aircraft in flight: rigid body, engine and aerodynamics stepped together.

use crate::aero::{self, FlightCondition};
use crate::atmosphere::isa;
use crate::data::AircraftData;
use crate::engine::Engine;
use crate::rigid_body::{body_acceleration, rk4_step, Inertia, RigidState};
use crate::surfaces::Surfaces;
use crate::turbulence::Gust;
use nalgebra::Vector3;

#[derive(Debug, Clone)]
pub struct Aircraft {
    pub data: AircraftData,
    pub inertia: Inertia,
    pub state: RigidState,
    pub engine: Engine,
    pub time_s: f64,
    /// the turbulence the aircraft flies in now (none: calm air)
    pub gust: Gust,
}

/// Derived quantities of the present state.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct Observation {
    pub condition: FlightCondition,
    pub altitude_m: f64,
    pub roll_rad: f64,
    pub pitch_rad: f64,
    pub yaw_rad: f64,
    pub climb_rate_m_s: f64,
    /// load factor along −z body, g
    pub load_factor: f64,
    /// wind-axis roll rate p·cosα + r·sinα, rad/s
    pub wind_roll_rate_rad_s: f64,
    /// course of the velocity over the ground, rad
    pub course_rad: f64,
    /// bank angle of the lift vector about the velocity (the bank of the turn formulas), rad
    pub lift_bank_rad: f64,
}

impl Aircraft {
    pub fn new(data: AircraftData, state: RigidState, thrust_n: f64) -> Self {
        let m = &data.mass;
        let inertia = Inertia::new(
            m.mass_kg,
            m.ixx_kg_m2,
            m.iyy_kg_m2,
            m.izz_kg_m2,
            m.ixz_kg_m2,
        );
        let engine = Engine {
            max_thrust_n: data.engine.max_thrust_n,
            time_constant_s: data.engine.time_constant_s,
            thrust_n,
        };
        Aircraft {
            data,
            inertia,
            state,
            engine,
            time_s: 0.0,
            gust: Gust::default(),
        }
    }

    /// Aerodynamic and thrust force and moment at a state, in calm air.
    pub fn loads(
        data: &AircraftData,
        s: &RigidState,
        d: &Surfaces,
        thrust_n: f64,
    ) -> (Vector3<f64>, Vector3<f64>, FlightCondition) {
        Self::loads_in(data, s, d, thrust_n, &Gust::default())
    }

    /// As [`Aircraft::loads`] in a gust: as ADMIRE 4.1's aircraft block takes its disturbances,
    /// the gust velocities add to the body velocity for the aerodynamic condition and the rotary
    /// gust to the roll rate for the rate terms (admire_main.c).
    pub fn loads_in(
        data: &AircraftData,
        s: &RigidState,
        d: &Surfaces,
        thrust_n: f64,
        gust: &Gust,
    ) -> (Vector3<f64>, Vector3<f64>, FlightCondition) {
        let air = isa(-s.position_ned_m.z);
        let fc = aero::condition(
            &(s.velocity_body_m_s + gust.velocity_body_m_s),
            air.density_kg_m3,
            air.speed_of_sound_m_s,
        );
        // The α̇ terms need α̇ = (u·ẇ − w·u̇)/(u² + w²), which depends on the force they change;
        // the force is linear in α̇, so the force without them and their sensitivity solve it
        let omega = &(s.rate_body_rad_s + Vector3::new(gust.roll_rate_rad_s, 0.0, 0.0));
        let (f0, m0) = aero::forces(data, &fc, omega, 0.0, d);
        let (df, dm) = aero::alpha_rate_sensitivity(data, &fc);
        let v = &s.velocity_body_m_s;
        let mass = data.mass.mass_kg;
        let thrust = Vector3::new(thrust_n, 0.0, 0.0);
        let acceleration = body_acceleration(s, mass, &(f0 + thrust), crate::G);
        let per_alpha_rate = df / mass;
        let alpha_rate_of =
            |a: &Vector3<f64>| (v.x * a.z - v.z * a.x) / (v.x * v.x + v.z * v.z).max(1.0);
        // the α̇ force feeds back on α̇ through 1 − k, k ≈ −0.02 with ADMIRE's data; a data
        // file whose α̇ force would cancel α̇ itself is held at a factor of 2
        let feedback = (1.0 - alpha_rate_of(&per_alpha_rate)).max(0.5);
        let alpha_rate = alpha_rate_of(&acceleration) / feedback;
        let f = f0 + df * alpha_rate + thrust;
        let m = m0 + dm * alpha_rate;
        (f, m, fc)
    }

    pub fn observe(&self, d: &Surfaces) -> Observation {
        let s = &self.state;
        let (f, _, fc) = Self::loads_in(&self.data, s, d, self.engine.thrust_n, &self.gust);
        let (roll, pitch, yaw) = s.euler();
        let v_ned = s.attitude.transform_vector(&s.velocity_body_m_s);
        let (sa, ca) = fc.alpha_rad.sin_cos();
        // lift acts along (sin α, 0, −cos α) in body axes
        let lift = s.attitude.transform_vector(&Vector3::new(sa, 0.0, -ca));
        let right = Vector3::new(-v_ned.y, v_ned.x, 0.0).normalize();
        Observation {
            course_rad: v_ned.y.atan2(v_ned.x),
            lift_bank_rad: lift.dot(&right).atan2(-lift.z),
            condition: fc,
            altitude_m: -s.position_ned_m.z,
            roll_rad: roll,
            pitch_rad: pitch,
            yaw_rad: yaw,
            climb_rate_m_s: -v_ned.z,
            load_factor: -f.z / (self.inertia.mass_kg * crate::G),
            wind_roll_rate_rad_s: s.rate_body_rad_s.x * ca + s.rate_body_rad_s.z * sa,
        }
    }

    /// Advances `dt` with surface deflections and throttle held.
    pub fn step(&mut self, dt: f64, d: &Surfaces, throttle: f64) {
        let thrust = self.engine.thrust_n;
        let (data, gust) = (&self.data, &self.gust);
        self.state = rk4_step(&self.state, &self.inertia, crate::G, dt, |s| {
            let (f, m, _) = Self::loads_in(data, s, d, thrust, gust);
            (f, m)
        });
        self.engine.step(dt, throttle);
        self.time_s += dt;
    }
}
