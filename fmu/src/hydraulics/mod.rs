//! Hydraulic components (thesis §5.3). Each owns its parameters, state and equations; the
//! [`network`] solves the node pressures implicitly, because the hydraulics is stiff
//! (a 1e-6 m³ volume behind an orifice has a time constant of microseconds, SPEC §2).

pub mod check_valve;
pub mod circuit;
pub mod cylinder;
pub mod flow;
pub mod friction;
pub mod network;
pub mod relief_valve;
pub mod seat_valve;
pub mod servo_valve;

/// Hydraulic fluid (thesis Table 5.1).
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct Fluid {
    pub density_kg_m3: f64,
    pub bulk_modulus_pa: f64,
}

impl Default for Fluid {
    fn default() -> Self {
        Fluid {
            density_kg_m3: 870.0,
            bulk_modulus_pa: 1.5e9,
        }
    }
}
