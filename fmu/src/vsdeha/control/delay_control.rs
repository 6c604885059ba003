//! Valve delay control (§5.5.5, eq. 5.27): when valves of a group switch at once — a direction
//! reversal in the manifold, a commutation of pump units — the opening edges (manifold) or the
//! releasing edges (pump units) are held back so the movements meet without blocking a
//! chamber. The thesis's values are 0.01 s for the manifold and 0.047 s for the pump (§7.1);
//! eq. 5.27 gives the minimum from the valve timings.
//!
//! A stop is the one change the thesis leaves unsynchronised: every manifold valve
//! closes while the pump units are released to the return. The manifold's normally-closed valves
//! shut in a few ms, the units' normally-open outlet valves vent only after their longer
//! de-energising delay, and in between the still-turning pump drives the dead supply line up
//! against the closed manifold until the check valves trap it — energy the next start throttles
//! away into a chamber. Holding the manifold's closing edges at a stop for the difference of the
//! two switching times ([`stop_delay_s`]) lets the units vent as the manifold shuts: the
//! pump's last flow goes into the chamber it was feeding, not into a line that stays charged.

use crate::hydraulics::seat_valve::SeatValveParams;

use serde::{Deserialize, Serialize};

/// Minimum synchronisation delay t_ds = t_scd + t_scr − t_sod (eq. 5.27), s.
pub fn minimum_sync_delay(t_sod: f64, t_scd: f64, t_scr: f64) -> f64 {
    t_scd + t_scr - t_sod
}

/// How much later the manifold must start closing at a stop so that it has shut when the pump
/// units have vented: the units' outlet valves' de-energising time (NO: opening) less the
/// manifold valves' (NC: closing), each to 90 % of the stroke, never negative.
pub fn stop_delay_s(pump_valve: &SeatValveParams, manifold_valve: &SeatValveParams) -> f64 {
    const TRAVEL: f64 = 0.9;
    (pump_valve.switching_time_s(false, TRAVEL) - manifold_valve.switching_time_s(false, TRAVEL))
        .max(0.0)
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DelayControl {
    /// delay of energising edges during a commutation, s
    pub energise_delay_s: f64,
    /// delay of de-energising edges during a commutation, s
    pub deenergise_delay_s: f64,
    /// delay of de-energising edges at a stop (every command falls, none rises), s
    #[serde(default)]
    pub stop_delay_s: f64,
    input: Vec<bool>,
    output: Vec<bool>,
    due_s: Vec<Option<f64>>,
}

impl DelayControl {
    /// Number of valves it drives (a saved state must match the actuator it is put into).
    pub fn channels(&self) -> usize {
        self.input
            .len()
            .min(self.output.len())
            .min(self.due_s.len())
    }

    pub fn new(channels: usize, energise_delay_s: f64, deenergise_delay_s: f64) -> Self {
        DelayControl {
            energise_delay_s,
            deenergise_delay_s,
            stop_delay_s: 0.0,
            input: vec![false; channels],
            output: vec![false; channels],
            due_s: vec![None; channels],
        }
    }

    /// Takes the selector's commands at time `t`, returns what goes to the valves.
    pub fn step(&mut self, t: f64, commands: &[bool]) -> &[bool] {
        let rising = commands.iter().zip(&self.input).any(|(&c, &i)| c && !i);
        let falling = commands.iter().zip(&self.input).any(|(&c, &i)| !c && i);
        let commutation = rising && falling;
        let stop = falling && !rising && commands.iter().all(|&c| !c);
        for k in 0..commands.len().min(self.input.len()) {
            if commands[k] != self.input[k] {
                self.input[k] = commands[k];
                let delay = if stop {
                    self.stop_delay_s
                } else if !commutation {
                    0.0
                } else if commands[k] {
                    self.energise_delay_s
                } else {
                    self.deenergise_delay_s
                };
                self.due_s[k] = Some(t + delay);
            }
            if let Some(due) = self.due_s[k] {
                if t >= due - 1e-12 {
                    self.output[k] = self.input[k];
                    self.due_s[k] = None;
                }
            }
        }
        &self.output
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reversal_delays_the_opening_valves_only() {
        let mut d = DelayControl::new(2, 0.01, 0.0);
        assert_eq!(
            d.step(0.0, &[true, false]),
            &[true, false],
            "no commutation: immediate"
        );
        assert_eq!(
            d.step(1.0, &[false, true]),
            &[false, false],
            "closing now, opening held"
        );
        assert_eq!(d.step(1.005, &[false, true]), &[false, false]);
        assert_eq!(d.step(1.01, &[false, true]), &[false, true]);
    }

    #[test]
    fn a_stop_holds_the_closing_edges_a_restart_does_not_wait() {
        let mut d = DelayControl::new(2, 0.01, 0.0);
        d.stop_delay_s = 0.03;
        d.step(0.0, &[true, true]);
        assert_eq!(d.step(1.0, &[false, false]), &[true, true], "stop: held");
        assert_eq!(d.step(1.029, &[false, false]), &[true, true]);
        assert_eq!(d.step(1.03, &[false, false]), &[false, false]);
        // a partial release is no stop
        d.step(2.0, &[true, true]);
        assert_eq!(d.step(3.0, &[true, false]), &[true, false]);
    }

    /// Table 6.8: the bench's NO pump-unit valves vent 29 ms after release and move at
    /// 600 rad/s, its NC manifold valves shut 4 ms after release at 2000 rad/s: the manifold must
    /// wait about 30 ms. Table 7.2's fast valves of the elevon need no wait at all.
    #[test]
    fn stop_delay_of_the_bench_valves() {
        let mut pump = crate::hydraulics::seat_valve::tests::table_6_8_nc();
        pump.normally_open = true;
        pump.delay_energise_s = 0.067;
        pump.delay_deenergise_s = 0.029;
        pump.omega_energise_rad_s = 206.9;
        pump.omega_deenergise_rad_s = 600.0;
        let manifold = crate::hydraulics::seat_valve::tests::table_6_8_nc();
        let d = stop_delay_s(&pump, &manifold);
        // 29 + 3.89/600 s − (4 + 3.89/2000 s) for a critically damped spool
        assert!((d - 0.0296).abs() < 5e-4, "{d}");
        assert_eq!(stop_delay_s(&manifold, &pump), 0.0);
    }

    #[test]
    fn eq_5_27_for_table_6_8_valves() {
        // normally closed: t_sod 0.01, t_scd 0.004, t_scr 0.004 → negative: no extra wait needed
        assert!((minimum_sync_delay(0.01, 0.004, 0.004) + 0.002).abs() < 1e-12);
    }
}
