//! Energy at every conversion stage (§7.2.2, eq. 7.1–7.5) and the losses between them.
//!
//! The ledger is integrated every internal step. Its balance
//! electrical = cylinder mechanical + Σ losses + Σ changes of stored energy
//! is not closed by construction: every loss is computed from its own element (i²R, Δp·q,
//! F·v …) and the stored energies from the state, so the residual measures the numerics.

use crate::motor::DriveEnergy;
use serde::{Deserialize, Serialize};

/// Cumulative energies, J.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct EnergyLedger {
    /// drive (inverter + motor) and its losses
    pub drive: DriveEnergy,
    /// DHP hydraulic output Σ Δp_k·q_k (eq. 7.3)
    pub dhp_hydraulic_j: f64,
    /// cylinder hydraulic input (p_ext·A_ext − p_ret·A_ret)·v (eq. 7.4)
    pub cylinder_hydraulic_j: f64,
    /// work on the external load F_L·v (eq. 7.5)
    pub cylinder_mechanical_j: f64,
    /// flow through the pump outlet valves to the return line (idle circulation)
    pub pump_valve_loss_j: f64,
    /// unit check valves into the supply line
    pub check_valve_loss_j: f64,
    /// manifold supply, return and brake paths
    pub manifold_loss_j: f64,
    /// relief valves, anti-cavitation valves and cylinder leakage
    pub relief_and_leakage_loss_j: f64,
    /// net p_T·q handed to the pressurised return line minus p_s·q drawn from the suction
    pub return_line_exchange_j: f64,
    /// cylinder friction F_fric·v
    pub friction_loss_j: f64,
    /// work absorbed by the end stops
    pub end_stop_j: f64,
    /// ½(V/β)·p² of all volumes, change since start
    pub compression_stored_change_j: f64,
    /// ½·M·v², change since start
    pub kinetic_change_j: f64,
}

impl EnergyLedger {
    pub fn electrical_j(&self) -> f64 {
        self.drive.electrical_j
    }

    pub fn shaft_j(&self) -> f64 {
        self.drive.shaft_j
    }

    /// Shaft energy not converted to hydraulic energy by the pump units.
    pub fn pump_loss_j(&self) -> f64 {
        self.drive.shaft_j - self.dhp_hydraulic_j
    }

    /// All losses after the shaft that are computed element by element.
    pub fn hydraulic_losses_j(&self) -> f64 {
        self.pump_valve_loss_j
            + self.check_valve_loss_j
            + self.manifold_loss_j
            + self.relief_and_leakage_loss_j
            + self.return_line_exchange_j
    }

    /// electrical − (mechanical output + losses + stored changes), J.
    pub fn residual_j(&self) -> f64 {
        let d = &self.drive;
        self.electrical_j()
            - (self.cylinder_mechanical_j
                + d.losses_j()
                + d.stored_change_j
                + self.pump_loss_j()
                + self.hydraulic_losses_j()
                + self.compression_stored_change_j
                + self.friction_loss_j
                + self.end_stop_j
                + self.kinetic_change_j)
    }

    /// Residual as a fraction of the electrical input.
    pub fn relative_residual(&self) -> f64 {
        let e = self.electrical_j().abs();
        if e > 0.0 {
            self.residual_j().abs() / e
        } else {
            0.0
        }
    }

    /// Residual of the hydraulic stage alone, DHP output against what it became, J.
    pub fn hydraulic_residual_j(&self) -> f64 {
        self.dhp_hydraulic_j
            - (self.hydraulic_losses_j()
                + self.compression_stored_change_j
                + self.cylinder_hydraulic_j)
    }
}
