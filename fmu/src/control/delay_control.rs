//! Valve delay control (§5.5.5, eq. 5.27): when valves of a group switch at once — a direction
//! reversal in the manifold, a commutation of pump units — the opening edges (manifold) or the
//! releasing edges (pump units) are held back so the movements meet without blocking a
//! chamber. The thesis's values are 0.01 s for the manifold and 0.047 s for the pump (§7.1);
//! eq. 5.27 gives the minimum from the valve timings.

use serde::{Deserialize, Serialize};

/// Minimum synchronisation delay t_ds = t_scd + t_scr − t_sod (eq. 5.27), s.
pub fn minimum_sync_delay(t_sod: f64, t_scd: f64, t_scr: f64) -> f64 {
    t_scd + t_scr - t_sod
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DelayControl {
    /// delay of energising edges during a commutation, s
    pub energise_delay_s: f64,
    /// delay of de-energising edges during a commutation, s
    pub deenergise_delay_s: f64,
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
        for k in 0..commands.len().min(self.input.len()) {
            if commands[k] != self.input[k] {
                self.input[k] = commands[k];
                let delay = if !commutation {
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
    fn eq_5_27_for_table_6_8_valves() {
        // normally closed: t_sod 0.01, t_scd 0.004, t_scr 0.004 → negative: no extra wait needed
        assert!((minimum_sync_delay(0.01, 0.004, 0.004) + 0.002).abs() < 1e-12);
    }
}
