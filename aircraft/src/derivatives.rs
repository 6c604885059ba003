//! The model's coefficients and its stability and control derivatives at a point, taken by
//! central differences through the aerodynamics function ([`crate::aero::coefficients`]) —
//! what `vsdeha aircraft` prints so that an engineer can hold the model against ADMIRE's data
//! without reading code. Body axes and signs as in the FOI report: surfaces trailing edge down
//! positive, rudder trailing edge left positive; rates per unit p·b/2V, q·c̄/2V, r·b/2V.

use crate::aero::{coefficients, Coefficients, RateHats};
use crate::data::AircraftData;
use crate::surfaces::{Surface, Surfaces};
use serde::Serialize;
use std::collections::BTreeMap;

/// Steps of the central differences: 0.5° of deflection or sideslip, 0.005 of a rate.
const DEFLECTION_STEP_DEG: f64 = 0.5;
const BETA_STEP_RAD: f64 = 0.5 * std::f64::consts::PI / 180.0;
const RATE_STEP: f64 = 0.005;

/// One surface's effect per degree of its own deflection.
#[derive(Debug, Clone, Copy, Serialize)]
#[allow(non_snake_case)]
pub struct SurfaceEffect {
    pub CL: f64,
    pub Cm: f64,
    pub CY: f64,
    pub Cl: f64,
    pub Cn: f64,
}

#[derive(Debug, Clone, Copy, Serialize)]
#[allow(non_snake_case)]
pub struct SideslipDerivatives {
    pub CY_beta: f64,
    pub Cl_beta: f64,
    pub Cn_beta: f64,
}

#[derive(Debug, Clone, Copy, Serialize)]
#[allow(non_snake_case)]
pub struct RateDerivatives {
    pub Cl_p: f64,
    pub Cl_r: f64,
    pub Cn_p: f64,
    pub Cn_r: f64,
    pub Cm_q: f64,
    pub CY_p: f64,
    pub CY_r: f64,
    /// normal force per q·c̄/2V (ADMIRE's CN_q; here as lift)
    pub CL_q: f64,
    pub CL_alpha_dot: f64,
    pub Cm_alpha_dot: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct Point {
    pub alpha_deg: f64,
    /// β 0, zero rates, surfaces at 0
    #[serde(rename = "static")]
    pub static_coefficients: Coefficients,
    /// each surface deflected alone, per degree
    pub per_deg: BTreeMap<String, SurfaceEffect>,
    pub per_rad: SideslipDerivatives,
    pub rates: RateDerivatives,
}

fn diff(plus: Coefficients, minus: Coefficients, h: f64) -> Coefficients {
    Coefficients {
        CL: (plus.CL - minus.CL) / (2.0 * h),
        CD: (plus.CD - minus.CD) / (2.0 * h),
        CY: (plus.CY - minus.CY) / (2.0 * h),
        Cl: (plus.Cl - minus.Cl) / (2.0 * h),
        Cm: (plus.Cm - minus.Cm) / (2.0 * h),
        Cn: (plus.Cn - minus.Cn) / (2.0 * h),
    }
}

/// The coefficients and derivatives at Mach `mach` and angle of attack `alpha_rad`, β 0, zero
/// rates and every surface at 0.
pub fn point(data: &AircraftData, mach: f64, alpha_rad: f64) -> Point {
    let zero = Surfaces::default();
    let rest = RateHats::default();
    let at = |beta: f64, rates: &RateHats, d: &Surfaces| {
        coefficients(data, mach, alpha_rad, beta, rates, d)
    };
    let mut per_deg = BTreeMap::new();
    for s in Surface::ALL {
        if s == Surface::LeadingEdgeFlap {
            continue;
        }
        let deflected = |deg: f64| {
            let mut d = zero;
            d.set(s, deg.to_radians());
            at(0.0, &rest, &d)
        };
        let c = diff(
            deflected(DEFLECTION_STEP_DEG),
            deflected(-DEFLECTION_STEP_DEG),
            DEFLECTION_STEP_DEG,
        );
        per_deg.insert(
            s.code().to_string(),
            SurfaceEffect {
                CL: c.CL,
                Cm: c.Cm,
                CY: c.CY,
                Cl: c.Cl,
                Cn: c.Cn,
            },
        );
    }
    let b = diff(
        at(BETA_STEP_RAD, &rest, &zero),
        at(-BETA_STEP_RAD, &rest, &zero),
        BETA_STEP_RAD,
    );
    let rate = |f: fn(f64) -> RateHats| {
        diff(
            at(0.0, &f(RATE_STEP), &zero),
            at(0.0, &f(-RATE_STEP), &zero),
            RATE_STEP,
        )
    };
    let p = rate(|h| RateHats {
        p: h,
        ..RateHats::default()
    });
    let q = rate(|h| RateHats {
        q: h,
        ..RateHats::default()
    });
    let r = rate(|h| RateHats {
        r: h,
        ..RateHats::default()
    });
    let alpha_dot = rate(|h| RateHats {
        alpha_dot: h,
        ..RateHats::default()
    });
    Point {
        alpha_deg: alpha_rad.to_degrees(),
        static_coefficients: at(0.0, &rest, &zero),
        per_deg,
        per_rad: SideslipDerivatives {
            CY_beta: b.CY,
            Cl_beta: b.Cl,
            Cn_beta: b.Cn,
        },
        rates: RateDerivatives {
            Cl_p: p.Cl,
            Cl_r: r.Cl,
            Cn_p: p.Cn,
            Cn_r: r.Cn,
            Cm_q: q.Cm,
            CY_p: p.CY,
            CY_r: r.CY,
            CL_q: q.CL,
            CL_alpha_dot: alpha_dot.CL,
            Cm_alpha_dot: alpha_dot.Cm,
        },
    }
}
