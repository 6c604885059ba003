//! Step-response figures.
//!
//! Settling time: the time from the step until the rod last enters, and then stays in, a band
//! of ±2 % of the step amplitude around the position it settles at (its value at the end of the
//! step's window). The band is centred on the final position, not on the reference, because
//! the locker (§5.5.6) stops the rod up to 1 mm short of the reference, more than 2 % of a
//! 0.02 m step; the thesis's settling times of 0.64 s for that step are only possible so.
//! Overshoot: the largest excursion past the reference in the direction of the step, in % of
//! the amplitude. Response time (for the aircraft): first entry into the 5 % band.

use serde::Serialize;

#[derive(Debug, Clone, Copy, Serialize)]
pub struct StepMetrics {
    pub t_start_s: f64,
    pub amplitude_m: f64,
    /// None if the rod never settles inside the window
    pub settling_time_s: Option<f64>,
    pub overshoot_pct: f64,
    pub final_position_m: f64,
    pub final_error_m: f64,
}

/// Metrics of a step at `t0` from `from` to `to`, evaluated on the samples in [t0, t_end).
pub fn step_metrics(t: &[f64], x: &[f64], t0: f64, t_end: f64, from: f64, to: f64) -> StepMetrics {
    let amplitude = to - from;
    let idx: Vec<usize> = (0..t.len())
        .filter(|&i| t[i] >= t0 - 1e-12 && t[i] < t_end - 1e-12)
        .collect();
    let final_position = idx.last().map(|&i| x[i]).unwrap_or(from);
    let band = 0.02 * amplitude.abs();
    let mut last_outside: Option<f64> = None;
    let mut overshoot: f64 = 0.0;
    let dir = amplitude.signum();
    for &i in &idx {
        if (x[i] - final_position).abs() > band {
            last_outside = Some(t[i]);
        }
        overshoot = overshoot.max(dir * (x[i] - to));
    }
    let settling = match (last_outside, idx.last()) {
        (None, _) => Some(0.0),
        (Some(lo), Some(&i_last)) if lo < t[i_last] => {
            // next sample after the last one outside
            idx.iter()
                .map(|&i| t[i])
                .find(|&ti| ti > lo)
                .map(|ti| ti - t0)
        }
        _ => None,
    };
    StepMetrics {
        t_start_s: t0,
        amplitude_m: amplitude,
        settling_time_s: settling,
        overshoot_pct: 100.0 * overshoot / amplitude.abs().max(1e-12),
        final_position_m: final_position,
        final_error_m: to - final_position,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_order_step_settles_at_four_time_constants() {
        let tau = 0.1;
        let t: Vec<f64> = (0..3000).map(|i| i as f64 * 1e-3).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|&ti| 0.05 * (1.0 - (-ti / tau).exp()))
            .collect();
        let m = step_metrics(&t, &x, 0.0, 3.0, 0.0, 0.05);
        // 2 % band: e^(−t/τ) = 0.02 → t = 3.91 τ
        assert!((m.settling_time_s.unwrap() - 0.391).abs() < 2e-3, "{m:?}");
        assert!(m.overshoot_pct.abs() < 1e-9);
    }
}
