//! Trim for steady, wings-level flight: angle of attack, symmetric pitch surfaces and throttle
//! such that the longitudinal forces and the pitching moment vanish.

use crate::atmosphere::isa;
use crate::data::AircraftData;
use crate::rigid_body::RigidState;
use crate::simulation::Aircraft;
use crate::surfaces::{allocate, Surfaces};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};

#[derive(Debug, Clone, Copy)]
pub struct Trim {
    pub alpha_rad: f64,
    /// symmetric elevon deflection (canards at 0, as ADMIRE trims), rad
    pub pitch_surface_rad: f64,
    pub throttle: f64,
    pub airspeed_m_s: f64,
    pub altitude_m: f64,
    pub state: RigidState,
    pub surfaces: Surfaces,
    /// |residual| of X/(m·g), Z/(m·g), M/(q·S·c̄) at the solution
    pub residual: [f64; 3],
}

fn level_state(alpha: f64, v: f64, altitude: f64) -> RigidState {
    RigidState {
        position_ned_m: Vector3::new(0.0, 0.0, -altitude),
        velocity_body_m_s: Vector3::new(v * alpha.cos(), 0.0, v * alpha.sin()),
        attitude: UnitQuaternion::from_euler_angles(0.0, alpha, 0.0),
        rate_body_rad_s: Vector3::zeros(),
    }
}

fn residual(data: &AircraftData, x: &Vector3<f64>, v: f64, altitude: f64) -> Vector3<f64> {
    let (alpha, de, throttle) = (x[0], x[1], x[2]);
    let s = level_state(alpha, v, altitude);
    let d = allocate(de, 0.0, 0.0, 0.0);
    let (f, m, fc) = Aircraft::loads(data, &s, &d, throttle * data.engine.max_thrust_n);
    let mg = data.mass.mass_kg * crate::G;
    let g_body = s
        .attitude
        .inverse_transform_vector(&Vector3::new(0.0, 0.0, mg));
    let total = f + g_body;
    Vector3::new(
        total.x / mg,
        total.z / mg,
        m.y / (fc.dynamic_pressure_pa * data.geometry.wing_area_m2 * data.geometry.mean_chord_m),
    )
}

/// Trims at Mach `mach` and `altitude_m`; Newton's method on the three residuals.
pub fn trim(data: &AircraftData, mach: f64, altitude_m: f64) -> Result<Trim, String> {
    let v = mach * isa(altitude_m).speed_of_sound_m_s;
    let mut x = Vector3::new(0.05, 0.0, 0.3);
    for _ in 0..50 {
        let r = residual(data, &x, v, altitude_m);
        if r.amax() < 1e-13 {
            break;
        }
        let mut j = Matrix3::zeros();
        for k in 0..3 {
            let mut xp = x;
            let h = 1e-7;
            xp[k] += h;
            j.set_column(k, &((residual(data, &xp, v, altitude_m) - r) / h));
        }
        let dx = j.lu().solve(&(-r)).ok_or("trim Jacobian is singular")?;
        x += dx;
    }
    let r = residual(data, &x, v, altitude_m);
    if r.amax() > 1e-9 || !(0.0..=1.0).contains(&x[2]) {
        return Err(format!(
            "no trim at M {mach}, {altitude_m} m: residual {r:?}, throttle {}",
            x[2]
        ));
    }
    Ok(Trim {
        alpha_rad: x[0],
        pitch_surface_rad: x[1],
        throttle: x[2],
        airspeed_m_s: v,
        altitude_m,
        state: level_state(x[0], v, altitude_m),
        surfaces: allocate(x[1], 0.0, 0.0, 0.0),
        residual: [r[0].abs(), r[1].abs(), r[2].abs()],
    })
}
