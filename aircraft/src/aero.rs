//! Aerodynamic forces and moments of the delta-canard model, and the surface hinge moments.
//!
//! ADMIRE 4.1's build-up on our tables ([`crate::tables`]), in body axes: the normal force CN
//! (up), axial force CT (aft) and pitching moment Cm are the zero-deflection values at (Mach, α)
//! plus, for each elevon pair and the canards, the increment of the pair's symmetric deflection
//! (δl + δr)/2 and, for the elevons, of its antisymmetric deflection (δl − δr)/2 (drag of an
//! aileron, roll, side force and yaw: nonlinear tables, so the roll saturates as ADMIRE's), plus
//! the pitch-rate and α̇ terms. The lateral coefficients add β, p̂ and r̂ derivatives, the canards'
//! antisymmetric deflection and the rudder. Lift and drag follow from CN and CT. The aileron power's
//! dependence on the pair's own symmetric deflection (ADMIRE's `crmda`, `cymda`, `ccda`) is
//! the pairs' coupling tables.

use crate::data::AircraftData;
use crate::surfaces::{Surface, Surfaces};
use nalgebra::Vector3;

/// Air-relative flight condition.
#[derive(Debug, Clone, Copy, Default, serde::Serialize, serde::Deserialize)]
pub struct FlightCondition {
    pub airspeed_m_s: f64,
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub dynamic_pressure_pa: f64,
    pub mach: f64,
}

pub fn condition(
    velocity_body: &Vector3<f64>,
    density: f64,
    speed_of_sound: f64,
) -> FlightCondition {
    let v = velocity_body.norm().max(1.0);
    FlightCondition {
        airspeed_m_s: v,
        alpha_rad: velocity_body.z.atan2(velocity_body.x),
        beta_rad: (velocity_body.y / v).clamp(-1.0, 1.0).asin(),
        dynamic_pressure_pa: 0.5 * density * v * v,
        mach: v / speed_of_sound,
    }
}

/// Non-dimensional rates p·b/2V, q·c̄/2V, r·b/2V and α̇·c̄/2V.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RateHats {
    pub p: f64,
    pub q: f64,
    pub r: f64,
    /// α̇·c̄/2V
    pub alpha_dot: f64,
}

/// The six coefficients: lift and drag in wind axes, side force, and the rolling, pitching and
/// yawing moments in body axes about the reference point (FOI ADMIRE signs: surfaces trailing
/// edge down positive, rudder trailing edge left positive).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
#[allow(non_snake_case)]
pub struct Coefficients {
    pub CL: f64,
    pub CD: f64,
    pub CY: f64,
    pub Cl: f64,
    pub Cm: f64,
    pub Cn: f64,
}

/// The aerodynamics function: the coefficients at (Mach, α, β, rates, surfaces). Every force and
/// moment the aircraft feels comes through here, and so does every derivative `vsdeha aircraft`
/// reports.
pub fn coefficients(
    data: &AircraftData,
    mach: f64,
    alpha: f64,
    beta: f64,
    rates: &RateHats,
    d: &Surfaces,
) -> Coefficients {
    use Surface::*;
    let t = &data.aero;
    let at = t.point(mach, alpha);
    let mut normal = t.zero_deflection.normal.at(&at)
        + t.pitch_rate.normal.at(&at) * rates.q
        + t.alpha_rate.normal.at(&at) * rates.alpha_dot;
    let mut axial = t.zero_deflection.axial.at(&at);
    let mut pitch = t.zero_deflection.pitch.at(&at)
        + t.pitch_rate.pitch.at(&at) * rates.q
        + t.alpha_rate.pitch.at(&at) * rates.alpha_dot;
    let lateral = |s: &crate::tables::LateralPerRad, x: f64| {
        (
            s.side_per_rad.at(&at) * x,
            s.roll_per_rad.at(&at) * x,
            s.yaw_per_rad.at(&at) * x,
        )
    };
    let (mut side, mut roll, mut yaw) = lateral(&t.sideslip, beta);
    let (ys, ls, ns) = lateral(&t.rudder, d.get(Rudder));
    side += ys + t.roll_rate.side.at(&at) * rates.p + t.yaw_rate.side.at(&at) * rates.r;
    roll += ls + t.roll_rate.roll.at(&at) * rates.p + t.yaw_rate.roll.at(&at) * rates.r;
    yaw += ns + t.roll_rate.yaw.at(&at) * rates.p + t.yaw_rate.yaw.at(&at) * rates.r;
    let mut symmetric = |s: &crate::tables::Symmetric, l: f64, r: f64| {
        let mean = s.normal.point(0.5 * (l + r));
        normal += s.normal.at_point(&at, &mean);
        axial += s.axial.at_point(&at, &mean);
        pitch += s.pitch.at_point(&at, &mean);
    };
    symmetric(
        &t.inner_elevon.symmetric,
        d.get(LeftInnerElevon),
        d.get(RightInnerElevon),
    );
    symmetric(
        &t.outer_elevon.symmetric,
        d.get(LeftOuterElevon),
        d.get(RightOuterElevon),
    );
    symmetric(&t.canard.symmetric, d.get(LeftCanard), d.get(RightCanard));
    for (pair, l, r) in [
        (&t.inner_elevon, LeftInnerElevon, RightInnerElevon),
        (&t.outer_elevon, LeftOuterElevon, RightOuterElevon),
    ] {
        let a = &pair.antisymmetric;
        let half = 0.5 * (d.get(l) - d.get(r));
        // the pair's symmetric setting changes its aileron power (ADMIRE's crmda term)
        let mean = 0.5 * (d.get(l) + d.get(r));
        let (size, sign) = (a.roll.point(half.abs()), half.signum());
        let mean = a.roll_coupling_per_rad.point(mean);
        axial += a.axial.at_point(&at, &size);
        side += sign * a.side.at_point(&at, &size)
            + a.side_coupling_per_rad.at_point(&at, &mean) * half;
        roll += sign * a.roll.at_point(&at, &size)
            + a.roll_coupling_per_rad.at_point(&at, &mean) * half;
        yaw +=
            sign * a.yaw.at_point(&at, &size) + a.yaw_coupling_per_rad.at_point(&at, &mean) * half;
    }
    let canard_half = 0.5 * (d.get(LeftCanard) - d.get(RightCanard));
    let (yc, lc, nc) = lateral(&t.canard.antisymmetric, canard_half);
    side += yc;
    roll += lc;
    yaw += nc;
    let (sa, ca) = alpha.sin_cos();
    Coefficients {
        CL: normal * ca - axial * sa,
        CD: normal * sa + axial * ca,
        CY: side,
        Cl: roll,
        Cm: pitch,
        Cn: yaw,
    }
}

/// Aerodynamic force and moment in body axes at the CG, N and N·m, at body rates `rate_body`
/// and angle-of-attack rate `alpha_rate_rad_s`.
pub fn forces(
    data: &AircraftData,
    fc: &FlightCondition,
    rate_body: &Vector3<f64>,
    alpha_rate_rad_s: f64,
    d: &Surfaces,
) -> (Vector3<f64>, Vector3<f64>) {
    let g = &data.geometry;
    let v = fc.airspeed_m_s;
    let rates = RateHats {
        p: rate_body.x * g.span_m / (2.0 * v),
        q: rate_body.y * g.mean_chord_m / (2.0 * v),
        r: rate_body.z * g.span_m / (2.0 * v),
        alpha_dot: alpha_rate_rad_s * g.mean_chord_m / (2.0 * v),
    };
    let c = coefficients(data, fc.mach, fc.alpha_rad, fc.beta_rad, &rates, d);
    let qs = fc.dynamic_pressure_pa * g.wing_area_m2;
    let (lift, drag) = (qs * c.CL, qs * c.CD);
    let (sa, ca) = fc.alpha_rad.sin_cos();
    let force = Vector3::new(-drag * ca + lift * sa, qs * c.CY, -drag * sa - lift * ca);
    let moment = Vector3::new(
        qs * g.span_m * c.Cl,
        qs * g.mean_chord_m * c.Cm,
        qs * g.span_m * c.Cn,
    );
    (force, moment)
}

/// What one rad/s of angle-of-attack rate adds to [`forces`], body axes at the CG, N and N·m:
/// the α̇ terms are linear (ADMIRE's CN_α̇ and Cm_α̇ per α̇·c̄/2V) and act on the normal force,
/// so they add −q·S·CN_α̇·c̄/2V along z and q·S·c̄·Cm_α̇·c̄/2V about y, nothing else.
pub fn alpha_rate_sensitivity(
    data: &AircraftData,
    fc: &FlightCondition,
) -> (Vector3<f64>, Vector3<f64>) {
    let g = &data.geometry;
    let t = &data.aero;
    let at = t.point(fc.mach, fc.alpha_rad);
    let per_rad_s = g.mean_chord_m / (2.0 * fc.airspeed_m_s);
    let qs = fc.dynamic_pressure_pa * g.wing_area_m2;
    (
        Vector3::new(0.0, 0.0, -qs * t.alpha_rate.normal.at(&at) * per_rad_s),
        Vector3::new(
            0.0,
            qs * g.mean_chord_m * t.alpha_rate.pitch.at(&at) * per_rad_s,
            0.0,
        ),
    )
}

/// Hinge moment of each surface, positive opposing positive deflection, N·m.
pub fn hinge_moments(data: &AircraftData, fc: &FlightCondition, d: &Surfaces) -> Surfaces {
    let mut h = Surfaces::default();
    for s in Surface::ALL {
        let sd = data.surface(s);
        let (ch_alpha, ch_delta) = sd.hinge_slopes_at(fc.mach);
        let ch = sd.ch0 + ch_alpha * fc.alpha_rad + ch_delta * d.get(s);
        h.set(s, -ch * fc.dynamic_pressure_pa * sd.area_m2 * sd.chord_m);
    }
    h
}
