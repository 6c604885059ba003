//! Sizing for the elevon duty (`resources/sizing/elevon.toml`): the §5.2 method (De Negri et
//! al. 2008, eq. 5.1–5.7) turns the duty into a design force and a rod velocity, and those into
//! each architecture's cylinder and flow: the SHA's piston at two thirds of the supply across
//! the load (a third across the valve), the digital cylinder of Table 6.9 scaled to the force at
//! its lines, the pump-driven flows at the rate limit.

use serde::{Deserialize, Serialize};
use std::path::Path;
use vsdeha::ModelError;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElevonDuty {
    pub peak_hinge_moment_nm: f64,
    pub margin: f64,
    pub lever_arm_m: f64,
    pub rate_deg_s: f64,
    pub deflection_deg: f64,
    pub moved_mass_kg: f64,
    pub viscous_friction_ns_m: f64,
    pub settling_time_s: f64,
    pub return_pressure_pa: f64,
}

/// The §5.2 figures of a duty.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DesignPoint {
    /// useful force F_u: margin × peak hinge moment / lever arm, N
    pub useful_force_n: f64,
    /// rod velocity at the rate limit, m/s
    pub max_velocity_m_s: f64,
    /// rod travel from neutral to full deflection, m (x_max of eq. 5.2)
    pub max_displacement_m: f64,
    /// ω_n = 6 / t_s (eq. 5.1), rad/s
    pub natural_frequency_rad_s: f64,
    /// a_max = x_max·ω_n² (eq. 5.2), m/s²
    pub max_acceleration_m_s2: f64,
    /// F_u + B·v_max (eq. 5.5), N
    pub force_at_max_velocity_n: f64,
    /// F_u + M·a_max (eq. 5.6), N
    pub force_at_max_acceleration_n: f64,
    /// the larger of the two: what every cylinder must give, N
    pub design_force_n: f64,
}

impl ElevonDuty {
    pub fn load(path: &Path) -> Result<Self, ModelError> {
        let d: ElevonDuty = vsdeha::data_file::read_toml(path)?;
        vsdeha::data_file::require_positive(&[
            ("peak_hinge_moment_nm", d.peak_hinge_moment_nm),
            ("margin", d.margin),
            ("lever_arm_m", d.lever_arm_m),
            ("rate_deg_s", d.rate_deg_s),
            ("deflection_deg", d.deflection_deg),
            ("moved_mass_kg", d.moved_mass_kg),
            ("settling_time_s", d.settling_time_s),
        ])
        .map_err(|m| ModelError::parse(path, m))?;
        Ok(d)
    }

    pub fn design_point(&self) -> DesignPoint {
        let useful_force_n = self.margin * self.peak_hinge_moment_nm / self.lever_arm_m;
        let max_velocity_m_s = self.rate_deg_s.to_radians() * self.lever_arm_m;
        let max_displacement_m = self.deflection_deg.to_radians() * self.lever_arm_m;
        let natural_frequency_rad_s = 6.0 / self.settling_time_s;
        let max_acceleration_m_s2 = max_displacement_m * natural_frequency_rad_s.powi(2);
        let force_at_max_velocity_n =
            useful_force_n + self.viscous_friction_ns_m * max_velocity_m_s;
        let force_at_max_acceleration_n =
            useful_force_n + self.moved_mass_kg * max_acceleration_m_s2;
        DesignPoint {
            useful_force_n,
            max_velocity_m_s,
            max_displacement_m,
            natural_frequency_rad_s,
            max_acceleration_m_s2,
            force_at_max_velocity_n,
            force_at_max_acceleration_n,
            design_force_n: force_at_max_velocity_n.max(force_at_max_acceleration_n),
        }
    }

    /// The SHA's piston area at supply `p_s`: the design force at two thirds of the supply
    /// less the return (eq. 5.4–5.6 with p_c = ⅔·(p_s − p_r)), m².
    pub fn sha_piston_area_m2(&self, supply_pressure_pa: f64) -> f64 {
        self.design_point().design_force_n
            / (2.0 / 3.0 * (supply_pressure_pa - self.return_pressure_pa))
    }

    /// The SHA's valve flow at the rate limit with a third of the supply across it, m³/s.
    pub fn sha_required_valve_flow_m3_s(&self, supply_pressure_pa: f64) -> f64 {
        self.sha_piston_area_m2(supply_pressure_pa) * self.design_point().max_velocity_m_s
    }
}
