//! Loss tables of the Annex B report (vector control): inverter losses over speed × torque,
//! total losses (inverter + motor) over speed × torque for the reduced model.

use crate::table::Table2;
use crate::ModelError;
use serde::{Deserialize, Serialize};
use std::path::Path;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LossTables {
    /// inverter loss, W, over (speed rad/s, torque N·m)
    pub inverter: Table2,
    /// inverter + motor loss, W, over (speed rad/s, torque N·m)
    pub total: Table2,
}

impl LossTables {
    pub fn load(motor_dir: &Path) -> Result<Self, ModelError> {
        let read = |name: &str| Table2::from_csv(&motor_dir.join(name), 1.0, crate::RPM, 1.0);
        Ok(LossTables {
            inverter: read("annex_b_inverter_loss_vector.csv")?,
            total: read("annex_b_total_loss_vector.csv")?,
        })
    }

    /// Inverter loss at shaft speed ω and torque T, W (table clamped at its edges).
    pub fn inverter_w(&self, omega: f64, torque: f64) -> f64 {
        self.inverter.eval(omega.abs(), torque.abs())
    }

    /// Inverter plus motor loss at shaft speed ω and torque T, W. Below the lowest tabulated
    /// speed (450 rpm) the loss falls linearly towards the 0 rpm no-load value extrapolated
    /// from the 450 and 900 rpm columns.
    pub fn total_w(&self, omega: f64, torque: f64) -> f64 {
        let w = omega.abs();
        let w_lo = self.total.x[0];
        if w >= w_lo || self.total.x.len() < 2 {
            return self.total.eval(w, torque.abs());
        }
        let w_hi = self.total.x[1];
        let lo = self.total.eval(w_lo, torque.abs());
        let hi = self.total.eval(w_hi, torque.abs());
        let at_zero = (lo - (hi - lo) * w_lo / (w_hi - w_lo)).max(0.0);
        at_zero + (lo - at_zero) * w / w_lo
    }
}
