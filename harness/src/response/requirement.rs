//! The elevon actuator's dynamic requirement (resources/requirements/elevon-actuator.toml):
//! the load it is measured against, the step, the rates, the stiffness and the frequency
//! points on the bench, and the closed-loop lines on the aircraft (calm level flight at its
//! trims, tracking in turbulence), each with its source in the file.

use serde::{Deserialize, Serialize};
use std::path::Path;

#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Requirement {
    pub description: String,
    pub reference: Reference,
    pub load: Load,
    pub step: Step,
    pub rate: Rate,
    pub stiffness: Stiffness,
    pub resolution: Resolution,
    #[serde(rename = "frequency")]
    pub frequency_points: Vec<FrequencyPoint>,
    pub residual_oscillation: ResidualOscillation,
    pub turbulence_tracking: TurbulenceTracking,
    pub sweep: Sweep,
}

/// The smallest command step the surface must follow.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Resolution {
    pub amplitude_deg: f64,
    pub hinge_moment_nm: f64,
    pub duration_s: f64,
    /// the error the step may leave at its end, deg
    pub error_max_deg: f64,
}

/// Calm, trimmed level flight on the aircraft: no sustained oscillation above these.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ResidualOscillation {
    /// the flight, relative to resources/
    pub scenario: String,
    /// measured from this time to the flight's end, s
    pub settle_s: f64,
    pub normal_acceleration_max_g: f64,
    pub pitch_attitude_max_rad: f64,
    pub bank_max_rad: f64,
    /// the same flight trimmed at these too (the sortie's other calm holds' trims): a design is
    /// judged at the trims it holds at, not at one
    #[serde(default)]
    pub also_at: Vec<FlightCondition>,
}

/// A trim: Mach number and altitude.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FlightCondition {
    pub mach: f64,
    pub altitude_m: f64,
}

/// The same flight in turbulence against ADMIRE's actuator's, the same gusts.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct TurbulenceTracking {
    pub duration_s: f64,
    pub settle_s: f64,
    pub seed: u64,
    pub intensities: Vec<aircraft::turbulence::Intensity>,
    /// the pilot's bank-hold gain, roll rate per radian of bank, 1/s
    pub wings_level_gain_per_s: f64,
    pub normal_acceleration_rms_max_g: f64,
    pub pitch_attitude_rms_max_rad: f64,
    pub bank_rms_max_rad: f64,
}

/// The actuator model the flight control system is designed against: a first order behind a
/// delay, drawn on the Bode plots.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Reference {
    pub name: String,
    pub bandwidth_rad_s: f64,
    pub delay_s: f64,
}

impl Reference {
    /// Gain (dB) and phase (deg) of 1/(s/ω_b + 1)·e^(−s·d) at `frequency_hz`.
    pub fn response(&self, frequency_hz: f64) -> (f64, f64) {
        let w = 2.0 * std::f64::consts::PI * frequency_hz;
        let r = w / self.bandwidth_rad_s;
        (
            -10.0 * (1.0 + r * r).log10(),
            -(r.atan() + w * self.delay_s).to_degrees(),
        )
    }
}

/// The aerodynamic spring of a surface at a flight condition: hinge moment =
/// −C_hδ·q·S·c per rad of deflection (the aircraft's DATCOM slopes).
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Load {
    /// aircraft data, relative to resources/
    pub aircraft: String,
    /// ADMIRE's abbreviation (LOE, LIE, RIE, ROE)
    pub surface: String,
    pub mach: f64,
    pub altitude_m: f64,
}

#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    pub amplitude_deg: f64,
    /// a constant hinge moment held through the step, N·m (positive opposes positive deflection)
    pub hinge_moment_nm: f64,
    pub duration_s: f64,
    pub time_to_5pct_max_s: f64,
    pub settling_5pct_max_s: f64,
    pub overshoot_max_pct: f64,
}

#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Rate {
    /// the large step the rates are measured on, deg
    pub amplitude_deg: f64,
    /// a rate is the largest mean over a window this long, s
    pub window_s: f64,
    pub no_load_min_deg_s: f64,
    pub loaded_min_deg_s: f64,
    /// the constant opposing hinge moment of the loaded rate, N·m
    pub loaded_hinge_moment_nm: f64,
    pub duration_s: f64,
}

#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Stiffness {
    /// the hinge moment applied while the command holds, N·m
    pub hinge_moment_nm: f64,
    /// the largest deflection error it may cause, deg
    pub error_max_deg: f64,
    pub duration_s: f64,
}

#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FrequencyPoint {
    pub name: String,
    pub amplitude_deg: f64,
    pub frequency_hz: f64,
    pub phase_lag_max_deg: f64,
    pub gain_min_db: f64,
    pub gain_max_db: f64,
}

/// The stepped sines the Bode plots are made of.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Sweep {
    pub amplitudes_deg: Vec<f64>,
    pub frequencies_hz: Vec<f64>,
    /// left out at each frequency before measuring: at least this long and `settle_periods`
    pub settle_s: f64,
    pub settle_periods: f64,
    /// measured over this many whole periods, and at least `measure_s`
    pub measure_periods: f64,
    pub measure_s: f64,
}

impl Requirement {
    pub fn load(path: &Path) -> Result<Self, String> {
        let r: Requirement = aircraft::toml_file::read(path)?;
        r.check().map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(r)
    }

    fn check(&self) -> Result<(), String> {
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("field '{name}' = {v} must be a positive number"))
            }
        };
        let finite = |name: &str, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(format!("field '{name}' = {v} must be a number"))
            }
        };
        positive("reference.bandwidth_rad_s", self.reference.bandwidth_rad_s)?;
        if !(self.reference.delay_s.is_finite() && self.reference.delay_s >= 0.0) {
            return Err(format!(
                "field 'reference.delay_s' = {} must be a number ≥ 0",
                self.reference.delay_s
            ));
        }
        positive("load.mach", self.load.mach)?;
        finite("load.altitude_m", self.load.altitude_m)?;
        positive("step.amplitude_deg", self.step.amplitude_deg)?;
        finite("step.hinge_moment_nm", self.step.hinge_moment_nm)?;
        positive("step.duration_s", self.step.duration_s)?;
        positive("step.time_to_5pct_max_s", self.step.time_to_5pct_max_s)?;
        positive("step.settling_5pct_max_s", self.step.settling_5pct_max_s)?;
        finite("step.overshoot_max_pct", self.step.overshoot_max_pct)?;
        positive("rate.amplitude_deg", self.rate.amplitude_deg)?;
        positive("rate.window_s", self.rate.window_s)?;
        positive("rate.no_load_min_deg_s", self.rate.no_load_min_deg_s)?;
        positive("rate.loaded_min_deg_s", self.rate.loaded_min_deg_s)?;
        finite(
            "rate.loaded_hinge_moment_nm",
            self.rate.loaded_hinge_moment_nm,
        )?;
        positive("rate.duration_s", self.rate.duration_s)?;
        finite("stiffness.hinge_moment_nm", self.stiffness.hinge_moment_nm)?;
        positive("stiffness.error_max_deg", self.stiffness.error_max_deg)?;
        positive("stiffness.duration_s", self.stiffness.duration_s)?;
        positive("resolution.amplitude_deg", self.resolution.amplitude_deg)?;
        finite(
            "resolution.hinge_moment_nm",
            self.resolution.hinge_moment_nm,
        )?;
        positive("resolution.duration_s", self.resolution.duration_s)?;
        positive("resolution.error_max_deg", self.resolution.error_max_deg)?;
        let r = &self.residual_oscillation;
        positive("residual_oscillation.settle_s", r.settle_s)?;
        positive(
            "residual_oscillation.normal_acceleration_max_g",
            r.normal_acceleration_max_g,
        )?;
        positive(
            "residual_oscillation.pitch_attitude_max_rad",
            r.pitch_attitude_max_rad,
        )?;
        positive("residual_oscillation.bank_max_rad", r.bank_max_rad)?;
        for (k, c) in r.also_at.iter().enumerate() {
            // as a scenario's trim (aircraft::scenario::RollTurn::load)
            if !(c.mach > 0.05 && c.mach < 1.2) {
                return Err(format!(
                    "field 'residual_oscillation.also_at[{k}].mach' = {} must be above 0.05 and below 1.2",
                    c.mach
                ));
            }
            if !(c.altitude_m.is_finite() && c.altitude_m >= 0.0) {
                return Err(format!(
                    "field 'residual_oscillation.also_at[{k}].altitude_m' = {} must be a number ≥ 0",
                    c.altitude_m
                ));
            }
        }
        let t = &self.turbulence_tracking;
        positive("turbulence_tracking.duration_s", t.duration_s)?;
        positive("turbulence_tracking.settle_s", t.settle_s)?;
        positive(
            "turbulence_tracking.wings_level_gain_per_s",
            t.wings_level_gain_per_s,
        )?;
        if t.settle_s >= t.duration_s {
            return Err("field 'turbulence_tracking.settle_s' must be below its duration_s".into());
        }
        positive(
            "turbulence_tracking.normal_acceleration_rms_max_g",
            t.normal_acceleration_rms_max_g,
        )?;
        positive(
            "turbulence_tracking.pitch_attitude_rms_max_rad",
            t.pitch_attitude_rms_max_rad,
        )?;
        positive("turbulence_tracking.bank_rms_max_rad", t.bank_rms_max_rad)?;
        for (k, p) in self.frequency_points.iter().enumerate() {
            positive(&format!("frequency[{k}].amplitude_deg"), p.amplitude_deg)?;
            positive(&format!("frequency[{k}].frequency_hz"), p.frequency_hz)?;
            positive(
                &format!("frequency[{k}].phase_lag_max_deg"),
                p.phase_lag_max_deg,
            )?;
            finite(&format!("frequency[{k}].gain_min_db"), p.gain_min_db)?;
            finite(&format!("frequency[{k}].gain_max_db"), p.gain_max_db)?;
            if p.gain_min_db > p.gain_max_db {
                return Err(format!("frequency[{k}]: gain_min_db above gain_max_db"));
            }
        }
        if self.sweep.amplitudes_deg.is_empty() || self.sweep.frequencies_hz.is_empty() {
            return Err("sweep: at least one amplitude and one frequency".into());
        }
        for (k, &a) in self.sweep.amplitudes_deg.iter().enumerate() {
            positive(&format!("sweep.amplitudes_deg[{k}]"), a)?;
        }
        for (k, &f) in self.sweep.frequencies_hz.iter().enumerate() {
            positive(&format!("sweep.frequencies_hz[{k}]"), f)?;
        }
        positive("sweep.settle_s", self.sweep.settle_s)?;
        positive("sweep.settle_periods", self.sweep.settle_periods)?;
        positive("sweep.measure_periods", self.sweep.measure_periods)?;
        positive("sweep.measure_s", self.sweep.measure_s)?;
        Ok(())
    }
}
