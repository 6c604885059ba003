//! Assistive-load block (§5.5.4): a Mamdani fuzzy system (Tables 5.3, 5.4) that tells from the
//! external load (estimated from the chamber pressures) and the movement direction whether the
//! load pushes the way the rod moves. Min for AND and implication, sum aggregation, centroid
//! defuzzification; an output above 0.6 means assistive (the brake return path is used).
//!
//! Two choices the thesis leaves open, stated here:
//! - The outermost membership functions of each input (NH, PH; Backward, Forward) are
//!   shoulders, full beyond their peak, so a load or a direction beyond the table's range still
//!   counts.
//! - The direction input is the position error, reference less position, in µm (README, "Modelling choices").
//!   Table 5.3 gives no unit; §5.5.4 derives the direction from "the cylinder displacement
//!   command", the reference, and gives both dead zones the purpose of keeping "the noise
//!   effect of the sensors" out — so the signal carries the measured position, as the error
//!   does and the reference's own rate would not. In µm the table fits the rest of the control:
//!   Forward and Backward become full at ±1000 µm, the locker's 1 mm (§5.5.6), so every unlocked
//!   move has a certain direction and the decision rests on the load alone; the ±5 µm dead zone
//!   is the rod at its reference within sensor noise, where rules 9 and 12–15 (no movement:
//!   Off or Dead Zone, never assistive) fire. The earlier reading, the flow demand in cm³/min,
//!   is at least 4.66e-3 m²/s × 1 mm ≈ 280 cm³/min whenever the locker is open and never
//!   reaches that dead zone, so those five rules could not fire at all. The block is therefore
//!   evaluated at every sample, the locker's band included; inside the band the locker's reset
//!   (§5.5.6) has the last word, and the dead-zone rules agree with it.

/// Triangular membership (a, b, c); `shoulder` −1 = full left of b, +1 = full right of b.
#[derive(Debug, Clone, Copy)]
struct Tri {
    a: f64,
    b: f64,
    c: f64,
    shoulder: i8,
}

impl Tri {
    const fn new(a: f64, b: f64, c: f64) -> Self {
        Tri {
            a,
            b,
            c,
            shoulder: 0,
        }
    }
    const fn left(a: f64, b: f64, c: f64) -> Self {
        Tri {
            a,
            b,
            c,
            shoulder: -1,
        }
    }
    const fn right(a: f64, b: f64, c: f64) -> Self {
        Tri {
            a,
            b,
            c,
            shoulder: 1,
        }
    }
    fn mu(&self, x: f64) -> f64 {
        if (self.shoulder < 0 && x <= self.b) || (self.shoulder > 0 && x >= self.b) {
            return 1.0;
        }
        if x <= self.a || x >= self.c {
            0.0
        } else if x <= self.b {
            (x - self.a) / (self.b - self.a)
        } else {
            (self.c - x) / (self.c - self.b)
        }
    }
}

/// MATLAB's spline-based Z and S shapes.
fn zmf(x: f64, a: f64, b: f64) -> f64 {
    1.0 - smf(x, a, b)
}

fn smf(x: f64, a: f64, b: f64) -> f64 {
    if x <= a {
        0.0
    } else if x >= b {
        1.0
    } else if x <= 0.5 * (a + b) {
        2.0 * ((x - a) / (b - a)).powi(2)
    } else {
        1.0 - 2.0 * ((x - b) / (b - a)).powi(2)
    }
}

/// Table 5.3 external load [N].
const LOAD: [Tri; 5] = [
    Tri::left(-9000.0, -5000.0, -1000.0), // NH
    Tri::new(-1500.0, -500.0, 0.0),       // NS
    Tri::new(-400.0, 0.0, 400.0),         // DZ
    Tri::new(0.0, 500.0, 1500.0),         // PS
    Tri::right(1000.0, 5000.0, 9000.0),   // PH
];
const NH: usize = 0;
const NS: usize = 1;
const LDZ: usize = 2;
const PS: usize = 3;
const PH: usize = 4;

/// Table 5.3 movement direction [µm of position error].
const DIRECTION: [Tri; 3] = [
    Tri::left(-1500.0, -1000.0, 0.0), // Backward
    Tri::new(-5.0, 0.0, 5.0),         // DZ
    Tri::right(0.0, 1000.0, 1500.0),  // Forward
];
const BACK: usize = 0;
const DDZ: usize = 1;
const FWD: usize = 2;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    Off,
    DeadZone,
    On,
}

/// Table 5.4, rules 1–15: (external load, direction, output).
pub const RULES: [(usize, usize, Output); 15] = [
    (PS, FWD, Output::Off),
    (PH, FWD, Output::Off),
    (NS, FWD, Output::On),
    (NH, FWD, Output::On),
    (NS, BACK, Output::Off),
    (NH, BACK, Output::Off),
    (PS, BACK, Output::On),
    (PH, BACK, Output::On),
    (LDZ, DDZ, Output::Off),
    (LDZ, FWD, Output::Off),
    (LDZ, BACK, Output::Off),
    (PS, DDZ, Output::Off),
    (NS, DDZ, Output::Off),
    (PH, DDZ, Output::DeadZone),
    (NH, DDZ, Output::DeadZone),
];

fn output_mu(o: Output, y: f64) -> f64 {
    match o {
        Output::Off => zmf(y, 0.4, 0.45),
        Output::DeadZone => Tri::new(0.4, 0.5, 0.6).mu(y),
        Output::On => smf(y, 0.55, 0.6),
    }
}

/// Threshold above which the load counts as assistive (§5.5.4).
pub const THRESHOLD: f64 = 0.6;
const SAMPLES: usize = 101;

/// Firing strength of each rule of Table 5.4 (min of its two memberships) for an external
/// load (N) and a direction signal (µm of position error).
pub fn firing_strengths(external_load_n: f64, direction_um: f64) -> [f64; 15] {
    let load: [f64; 5] = std::array::from_fn(|i| LOAD[i].mu(external_load_n));
    let dir: [f64; 3] = std::array::from_fn(|i| DIRECTION[i].mu(direction_um));
    std::array::from_fn(|r| {
        let (l, d, _) = RULES[r];
        load[l].min(dir[d])
    })
}

/// Crisp FIS output in [0, 1] for an external load (N) and direction signal (µm).
pub fn infer(external_load_n: f64, direction_um: f64) -> f64 {
    // firing strength per consequent; rules with the same consequent are summed after clipping
    let mut strengths = [(0.0, Output::Off); 15];
    let mut n = 0;
    for (r, w) in firing_strengths(external_load_n, direction_um)
        .into_iter()
        .enumerate()
    {
        if w > 0.0 {
            strengths[n] = (w, RULES[r].2);
            n += 1;
        }
    }
    if n == 0 {
        return 0.0;
    }
    let (mut num, mut den) = (0.0, 0.0);
    for k in 0..SAMPLES {
        let y = k as f64 / (SAMPLES - 1) as f64;
        let mu: f64 = strengths[..n]
            .iter()
            .map(|&(w, o)| output_mu(o, y).min(w))
            .sum();
        num += y * mu;
        den += mu;
    }
    if den > 0.0 {
        num / den
    } else {
        0.0
    }
}

/// The direction signal for a position error (reference − position, m): µm.
pub fn direction_signal_um(position_error_m: f64) -> f64 {
    position_error_m * 1.0e6
}

/// Is the load assistive? `position_error_m` is reference − position (positive: forward).
pub fn is_assistive(external_load_n: f64, position_error_m: f64) -> bool {
    infer(external_load_n, direction_signal_um(position_error_m)) > THRESHOLD
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bench_compression_load_is_assistive_backwards_only() {
        // 1500 N compression load, rod at rest: p_A·A_A − p_B·A_B ≈ +1500 N (Figure 5.11b/c)
        // a 2 mm error either way, beyond the 1 mm locker
        assert!(!is_assistive(1500.0, 2.0e-3), "forward against the load");
        assert!(is_assistive(1500.0, -2.0e-3), "backward with the load");
        assert!(!is_assistive(-1500.0, -2.0e-3));
        assert!(is_assistive(-1500.0, 2.0e-3));
    }

    /// At its reference within the ±5 µm dead zone the rod is not moving: whatever the load,
    /// the dead-zone rules 9 and 12–15 carry the decision (Forward and Backward rise from 0 at
    /// 1/1000 per µm) and none says assistive.
    #[test]
    fn at_rest_no_load_is_assistive() {
        for load in [-5000.0, -1500.0, -500.0, 0.0, 500.0, 1500.0, 5000.0] {
            let error_m = 2.0e-6;
            let w = firing_strengths(load, direction_signal_um(error_m));
            for (r, &strength) in w.iter().enumerate() {
                if RULES[r].1 != DDZ {
                    assert!(
                        strength <= 0.002 + 1e-12,
                        "rule {} at rest, {load} N",
                        r + 1
                    );
                }
            }
            assert!(
                w.iter().any(|&x| x > 0.0),
                "a dead-zone rule fires at {load} N"
            );
            assert!(!is_assistive(load, error_m), "{load} N");
        }
    }
}
