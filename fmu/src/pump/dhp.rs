//! The digital hydraulic pump as a component: its units on one shaft, each with an outlet
//! volume, a normally-open valve to the return line and a check valve into the supply line.

use super::curve::UnitCurve;

/// Flow, torque and hydraulic power of the units at one instant.
#[derive(Debug, Clone, Copy, Default)]
pub struct UnitOutput {
    pub flow_m3_s: f64,
    pub torque_nm: f64,
    /// (p_outlet − p_suction)·q, W
    pub hydraulic_power_w: f64,
}

/// Evaluates one unit at shaft speed ω, outlet pressure and suction pressure.
pub fn unit_output(curve: &UnitCurve, omega: f64, outlet_pa: f64, suction_pa: f64) -> UnitOutput {
    let dp = outlet_pa - suction_pa;
    let (q, _) = curve.flow(omega, dp);
    UnitOutput {
        flow_m3_s: q,
        torque_nm: curve.torque(omega, dp),
        hydraulic_power_w: dp * q,
    }
}
