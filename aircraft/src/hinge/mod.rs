//! Hinge-moment derivatives of plain trailing-edge control surfaces by the USAF DATCOM method
//! (`resources/aircraft/hinge-moment-method.md`): the section slopes of DATCOM 6.1.3.1 (c_hα)
//! and 6.1.3.2 (c_hδ), then the wing (three-dimensional) slopes of 6.1.6.1 (C_hα) and
//! 6.1.6.2 (C_hδ), as Digital DATCOM's `hinge.f` chains them. The charts are data, in
//! `resources/aircraft/datcom-hinge-charts.toml`, read by [`DatcomCharts::load`].
//!
//! Two entry points, section → wing: [`section_derivatives`] and [`wing_derivatives`] take the
//! chart arguments directly (chord ratios, span stations, sweeps), so any DATCOM case can be
//! run; [`plain_flap_derivatives`] derives those arguments from a trapezoidal wing and a
//! constant-chord flap along its trailing edge.
//!
//! Conventions (DATCOM's, and those of `data::SurfaceData`): δ positive trailing edge down;
//! C_h is based on twice the area-moment of the flap about its hinge line, which for a
//! constant-chord flap is S_f·c_f; the hinge moment H = −C_h·q·S_f·c_f is positive when it
//! opposes a positive deflection. All angles are in radians and all slopes per radian.
//! The method is subsonic, linear (small α and δ, attached flow) and holds no gap or elastic
//! effects; its caveats are in §5 of the method note.

/// DATCOM 4.1.1.2 section lift slope: c_lα = (1.05/β)·k_lα·(c_lα)_theory.
const SECTION_LIFT_SLOPE_FACTOR: f64 = 1.05;

/// Sutherland's law for air (ISA constants): μ = 1.458e-6·T^1.5/(T + 110.4), Pa·s.
const SUTHERLAND_C1: f64 = 1.458e-6;
const SUTHERLAND_S_K: f64 = 110.4;

/// Allowed mismatch between a given hinge sweep and the trailing-edge sweep, rad (0.1°).
const HINGE_SWEEP_TOLERANCE_RAD: f64 = 0.1 * std::f64::consts::PI / 180.0;

mod charts;
mod plain_flap;
mod planform;
mod section;
mod wing;

pub use charts::*;
pub use plain_flap::*;
pub use planform::*;
pub use section::*;
pub use wing::*;

#[cfg(test)]
mod tests;
