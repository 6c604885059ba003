//! One gear-pump unit: flow q = a(p)·ω + b(p) (eq. 4.9) and torque T = c(p)·ω + d(p)
//! (eq. 4.10), with a, b, c, d smooth in the pressure differential p.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Coefficients in SI: ω in rad/s, p in Pa, q in m³/s, T in N·m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct UnitCurve {
    /// geometric displacement, m³/rev
    pub displacement_m3_rev: f64,
    /// a(p) = a0 + a1·p, m³/rad and m³/(rad·Pa)
    pub a0: f64,
    pub a1: f64,
    /// b(p) = b1·p + b2·p² (leakage, zero at zero differential), m³/(s·Pa), m³/(s·Pa²)
    pub b1: f64,
    pub b2: f64,
    /// c(p) = c0 + c1·p (viscous torque), N·m·s/rad and N·m·s/(rad·Pa)
    pub c0: f64,
    pub c1: f64,
    /// d(p) = d0 + d1·p (Coulomb plus pressure torque), N·m and N·m/Pa; d1 ≥ D/2π
    pub d0: f64,
    pub d1: f64,
}

impl UnitCurve {
    /// Theoretical flow per rad/s, D/2π.
    pub fn ideal_a(&self) -> f64 {
        self.displacement_m3_rev / (2.0 * PI)
    }

    pub fn a(&self, p: f64) -> f64 {
        self.a0 + self.a1 * p
    }

    pub fn b(&self, p: f64) -> f64 {
        self.b1 * p + self.b2 * p * p
    }

    /// Delivered flow at speed ω (rad/s) against a differential p (Pa), and dq/dp.
    pub fn flow(&self, omega: f64, p: f64) -> (f64, f64) {
        (self.a(p) * omega + self.b(p), self.a1 * omega + self.b1 + 2.0 * self.b2 * p)
    }

    /// Internal leakage k_vin = (ωD − q)/Δp (eq. 5.15) at an operating point.
    pub fn leakage_coefficient(&self, omega: f64, p: f64) -> f64 {
        if p.abs() < 1.0 {
            return 0.0;
        }
        (self.ideal_a() * omega - self.flow(omega, p).0) / p
    }

    /// Shaft torque at speed ω and differential p. Never below the ideal D·p/2π for p > 0,
    /// so shaft power always exceeds hydraulic power.
    pub fn torque(&self, omega: f64, p: f64) -> f64 {
        let p_pos = p.max(0.0);
        let t = (self.c0 + self.c1 * p_pos) * omega + self.d0 + self.d1 * p_pos;
        // below zero differential (suction above outlet) the unit motors a little: ideal only
        t + (p - p_pos) * self.ideal_a()
    }

    /// Speed needed for flow q at differential p.
    pub fn speed_for(&self, q: f64, p: f64) -> f64 {
        (q - self.b(p)) / self.a(p)
    }

    /// The same unit scaled to another displacement: flows, leakage and losses scale with it.
    pub fn scaled_to(&self, displacement_m3_rev: f64) -> UnitCurve {
        let r = displacement_m3_rev / self.displacement_m3_rev;
        UnitCurve {
            displacement_m3_rev,
            a0: self.a0 * r,
            a1: self.a1 * r,
            b1: self.b1 * r,
            b2: self.b2 * r,
            c0: self.c0 * r,
            c1: self.c1 * r,
            d0: self.d0 * r,
            d1: self.d1 * r,
        }
    }
}

/// Sum of the curves of the units in a combination (bit k set = unit k active).
pub fn combination_units(combination: usize, n_units: usize) -> impl Iterator<Item = usize> {
    (0..n_units).filter(move |k| combination & (1 << k) != 0)
}

/// Flow of a combination at speed ω and differential p.
pub fn combination_flow(units: &[UnitCurve], combination: usize, omega: f64, p: f64) -> f64 {
    combination_units(combination, units.len()).map(|k| units[k].flow(omega, p).0).sum()
}

/// Torque of a combination.
pub fn combination_torque(units: &[UnitCurve], combination: usize, omega: f64, p: f64) -> f64 {
    combination_units(combination, units.len()).map(|k| units[k].torque(omega, p)).sum()
}

/// Speed at which a combination delivers q at p.
pub fn combination_speed(units: &[UnitCurve], combination: usize, q: f64, p: f64) -> f64 {
    let (a, b) = combination_units(combination, units.len())
        .fold((0.0, 0.0), |(a, b), k| (a + units[k].a(p), b + units[k].b(p)));
    (q - b) / a
}

/// Thesis numbering of bench combinations (Table 6.3): 1, 2, 3 single units P1, P2, P3; 4 = P1+P2,
/// 5 = P1+P3, 6 = P2+P3, 7 = all. Our bit mask numbering: bit 0 = P1, bit 1 = P2, bit 2 = P3.
pub fn thesis_label_to_mask(label: u32) -> usize {
    match label {
        1 => 0b001,
        2 => 0b010,
        3 => 0b100,
        4 => 0b011,
        5 => 0b101,
        6 => 0b110,
        7 => 0b111,
        _ => 0,
    }
}

/// Inverse of [`thesis_label_to_mask`].
pub fn mask_to_thesis_label(mask: usize) -> u32 {
    (1..=7).find(|&l| thesis_label_to_mask(l) == mask).unwrap_or(0)
}
