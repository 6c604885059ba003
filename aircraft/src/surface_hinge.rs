//! Each surface's hinge-moment coefficients: C_h = ch0 + C_hα·α + C_hδ·δ, with C_hα and C_hδ
//! either from the DATCOM plain-flap method ([`crate::hinge`]) on the surface's geometry, or
//! constants the data file states. The DATCOM slopes are computed once, at load, over a Mach
//! grid at 1000 m ISA's Reynolds number (the altitude of the aerodynamic tables' elastic
//! corrections), and interpolated in flight; a slope hardly moves with Reynolds number
//! (log₁₀ Re enters one chart, clamped at 8).

use crate::atmosphere::isa;
use crate::hinge::{
    plain_flap_derivatives, reynolds_number_mac, DatcomCharts, HingeDerivatives, NoseShape,
    PlainFlapGeometry, WingPlanform,
};
use serde::{Deserialize, Serialize};

/// Mach numbers of the DATCOM slopes' table: 0.10, 0.15, …, 0.95.
const MACH_STEP: f64 = 0.05;
const MACH_POINTS: usize = 18;
/// Altitude of the Reynolds number, m.
const REFERENCE_ALTITUDE_M: f64 = 1000.0;

/// A constant-chord plain flap along the wing's trailing edge (its chord and area are the
/// surface's `chord_m` and `area_m2`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlainFlap {
    /// spanwise stations of the flap's ends from the centreline, m
    pub inboard_station_m: f64,
    pub outboard_station_m: f64,
    /// airfoil t/c (NACA 00xx thickness form)
    pub thickness_ratio: f64,
    /// balance chord ahead of the hinge line, m (0 = none)
    pub balance_chord_m: f64,
    pub nose_shape: NoseShape,
}

impl PlainFlap {
    pub fn geometry(&self, chord_m: f64) -> PlainFlapGeometry {
        PlainFlapGeometry {
            chord_m,
            inboard_station_m: self.inboard_station_m,
            outboard_station_m: self.outboard_station_m,
            thickness_ratio: self.thickness_ratio,
            te_half_angle_tan_90_99: None,
            te_half_angle_tan_95_99: None,
            hinge_thickness_m: None,
            balance_chord_m: self.balance_chord_m,
            nose_shape: self.nose_shape,
            hinge_sweep_deg: None,
        }
    }

    /// The DATCOM slopes at `mach` and 1000 m ISA's Reynolds number on the wing MAC.
    pub fn derivatives(
        &self,
        charts: &DatcomCharts,
        wing: &WingPlanform,
        chord_m: f64,
        mach: f64,
    ) -> Result<HingeDerivatives, String> {
        let air = isa(REFERENCE_ALTITUDE_M);
        let re = reynolds_number_mac(
            air.density_kg_m3,
            mach * air.speed_of_sound_m_s,
            air.temperature_k,
            wing.mean_chord_m(),
        );
        plain_flap_derivatives(charts, wing, &self.geometry(chord_m), mach, re)
    }
}

/// (C_hα, C_hδ) per rad over the Mach grid.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct HingeSlopes {
    mach: Vec<f64>,
    ch_alpha_per_rad: Vec<f64>,
    ch_delta_per_rad: Vec<f64>,
}

impl HingeSlopes {
    pub fn tabulate(
        flap: &PlainFlap,
        charts: &DatcomCharts,
        wing: &WingPlanform,
        chord_m: f64,
    ) -> Result<Self, String> {
        let mut s = HingeSlopes::default();
        for k in 0..MACH_POINTS {
            let mach = 0.1 + MACH_STEP * k as f64;
            let d = flap.derivatives(charts, wing, chord_m, mach)?;
            s.mach.push(mach);
            s.ch_alpha_per_rad.push(d.ch_alpha_per_rad);
            s.ch_delta_per_rad.push(d.ch_delta_per_rad);
        }
        Ok(s)
    }

    /// Linear in Mach, held at the grid's ends; (0, 0) before [`HingeSlopes::tabulate`].
    pub fn at(&self, mach: f64) -> (f64, f64) {
        if self.mach.len() < 2 {
            return (0.0, 0.0);
        }
        let (i, w) = crate::tables::bracket(&self.mach, mach);
        let lerp = |v: &[f64]| v[i] + (v[i + 1] - v[i]) * w;
        (lerp(&self.ch_alpha_per_rad), lerp(&self.ch_delta_per_rad))
    }
}
