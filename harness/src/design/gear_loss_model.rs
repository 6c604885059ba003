//! Wilson's loss model of a positive-displacement pump, for the commercial-like external gear
//! units of the design database (thesis Ch. 4 used Bosch Rexroth AZPW/AZPB datasheet curves,
//! which exist only in its Figure 4.5).
//!
//! With D the displacement per radian, μ the oil's dynamic viscosity and Δp the differential:
//!   q = D·ω − C_s·D·Δp/μ                        (slip through the gaps, laminar)
//!   T = D·Δp·(1 + C_f) + C_v·μ·D·ω + T_c        (pressure-proportional friction, viscous
//!                                                 drag, Coulomb torque)
//! (W. E. Wilson, "Positive-displacement pumps and fluid motors", 1950; Michael, Khalid and
//! Wanke, SAE 2012-01-2041, measured external gear pumps to follow it in volumetric and
//! overall efficiency.) Both are linear in ω at a given Δp — exactly the datasheet form of
//! eq. 4.9 and 4.10 — so the model maps onto [`UnitCurve`] without loss: a = D,
//! b = −C_s·D·Δp/μ, c = C_v·μ·D, d = D·Δp + C_f·D·Δp + T_c.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use vsdeha::pump::UnitCurve;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WilsonLossModel {
    /// dynamic viscosity of the oil μ, Pa·s
    pub viscosity_pa_s: f64,
    /// slip coefficient C_s, dimensionless
    pub slip_coefficient: f64,
    /// viscous drag coefficient C_v, dimensionless
    pub viscous_coefficient: f64,
    /// pressure-proportional friction coefficient C_f, dimensionless
    pub friction_coefficient: f64,
    /// Coulomb torque per unit displacement T_c/D, Pa (N·m per m³/rad)
    pub coulomb_torque_per_displacement_pa: f64,
    /// pressure differentials at which the curve is tabulated, Pa (the first above zero)
    pub pressure_knots_pa: Vec<f64>,
}

impl WilsonLossModel {
    /// The curve of a unit of nameplate displacement `displacement_m3_rev`.
    pub fn unit_curve(&self, displacement_m3_rev: f64) -> UnitCurve {
        let d = displacement_m3_rev / (2.0 * PI);
        UnitCurve {
            displacement_m3_rev,
            pressure_knots_pa: self.pressure_knots_pa.clone(),
            a: vec![d; self.pressure_knots_pa.len()],
            b: self
                .pressure_knots_pa
                .iter()
                .map(|p| -self.slip_coefficient * d * p / self.viscosity_pa_s)
                .collect(),
            a0: d,
            c0: self.viscous_coefficient * self.viscosity_pa_s * d,
            d0: self.coulomb_torque_per_displacement_pa * d,
            d1: self.friction_coefficient * d,
        }
    }

    /// Volumetric and hydro-mechanical efficiency at (ω, Δp), from the model's own equations.
    pub fn efficiencies(&self, omega: f64, p: f64) -> (f64, f64) {
        let slip = self.slip_coefficient * p / (self.viscosity_pa_s * omega);
        let losses = self.friction_coefficient
            + self.viscous_coefficient * self.viscosity_pa_s * omega / p
            + self.coulomb_torque_per_displacement_pa / p;
        (1.0 - slip, 1.0 / (1.0 + losses))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> WilsonLossModel {
        WilsonLossModel {
            viscosity_pa_s: 0.0261,
            slip_coefficient: 1.0e-8,
            viscous_coefficient: 1.5e5,
            friction_coefficient: 0.04,
            coulomb_torque_per_displacement_pa: 4.0e5,
            pressure_knots_pa: vec![1.0e6, 1.0e7, 2.0e7],
        }
    }

    /// The curve the model becomes delivers and takes what the model's equations say.
    #[test]
    fn unit_curve_is_the_model() {
        let m = model();
        let c = m.unit_curve(4.0e-6);
        let (omega, p) = (150.0, 1.5e7);
        let d = 4.0e-6 / (2.0 * PI);
        let (q, _) = c.flow(omega, p);
        assert!((q - (d * omega - m.slip_coefficient * d * p / m.viscosity_pa_s)).abs() < 1e-15);
        let t = d * p * (1.0 + m.friction_coefficient)
            + m.viscous_coefficient * m.viscosity_pa_s * d * omega
            + m.coulomb_torque_per_displacement_pa * d;
        assert!((c.torque(omega, p) - t).abs() < 1e-12);
        let (eta_v, eta_m) = m.efficiencies(omega, p);
        assert!((q / (d * omega) - eta_v).abs() < 1e-12);
        assert!((d * p / t - eta_m).abs() < 1e-12);
    }
}
