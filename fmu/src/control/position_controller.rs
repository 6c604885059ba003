//! P(I) position controller with the flow gain (§5.5.1, §7.1) and the locker (§5.5.6).

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PositionControllerParams {
    /// bench: 1 (§7.1)
    pub kp: f64,
    /// bench: 0 (§7.1), 1/s
    pub ki_per_s: f64,
    /// position error to flow demand, m²/s (bench 4.66e-3, §7.1)
    pub flow_gain_m2_s: f64,
    /// locker tolerance, m (§5.5.6: 1 mm)
    pub locker_tolerance_m: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PositionController {
    integral_m_s: f64,
}

/// Controller output for one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlowDemand {
    /// signed flow demand, m³/s (positive extends)
    pub flow_m3_s: f64,
    pub locked: bool,
    pub error_m: f64,
}

impl PositionController {
    pub fn step(
        &mut self,
        p: &PositionControllerParams,
        dt: f64,
        reference_m: f64,
        position_m: f64,
    ) -> FlowDemand {
        let error_m = reference_m - position_m;
        // locker: inside the tolerance no flow, integrator reset
        if error_m.abs() <= p.locker_tolerance_m {
            self.integral_m_s = 0.0;
            return FlowDemand {
                flow_m3_s: 0.0,
                locked: true,
                error_m,
            };
        }
        self.integral_m_s += error_m * dt;
        let u = p.kp * error_m + p.ki_per_s * self.integral_m_s;
        FlowDemand {
            flow_m3_s: p.flow_gain_m2_s * u,
            locked: false,
            error_m,
        }
    }
}
