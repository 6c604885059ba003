//! Assistive-load block (§5.5.4): a Mamdani fuzzy system (Tables 5.3, 5.4) that tells from the
//! external load (estimated from the chamber pressures) and the direction signal whether the
//! load pushes the way the rod moves. Min for AND and implication, sum aggregation, centroid
//! defuzzification; an output above 0.6 means assistive (the brake return path is used).
//!
//! Two choices the thesis leaves open, stated here: the outermost membership functions of each
//! input (NH, PH; Backward, Forward) are shoulders, full beyond their peak, so a load or a
//! demand beyond the table's range still counts; and the direction signal is the controller's
//! flow demand in cm³/min (the reference "derived" through the P controller), whose dead zone
//! of ±5 cm³/min then lies well inside the locker.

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

/// Table 5.3 movement direction [cm³/min of flow demand].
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

/// Crisp FIS output in [0, 1] for an external load (N) and direction signal (cm³/min).
pub fn infer(external_load_n: f64, direction_cm3_min: f64) -> f64 {
    // firing strength per consequent; rules with the same consequent are summed after clipping
    let load: [f64; 5] = std::array::from_fn(|i| LOAD[i].mu(external_load_n));
    let dir: [f64; 3] = std::array::from_fn(|i| DIRECTION[i].mu(direction_cm3_min));
    let mut strengths = [(0.0, Output::Off); 15];
    let mut n = 0;
    for &(l, d, o) in &RULES {
        let w = load[l].min(dir[d]);
        if w > 0.0 {
            strengths[n] = (w, o);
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

/// Is the load assistive? `flow_demand_m3_s` is the signed controller output.
pub fn is_assistive(external_load_n: f64, flow_demand_m3_s: f64) -> bool {
    infer(external_load_n, flow_demand_m3_s * 6.0e7) > THRESHOLD
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each rule of Table 5.4 fired alone at the peak of its two inputs gives its consequent.
    #[test]
    fn every_rule_of_table_5_4_gives_its_consequent() {
        let load_peak = [-5000.0, -500.0, 0.0, 500.0, 5000.0];
        let dir_peak = [-1000.0, 0.0, 1000.0];
        for (n, &(l, d, o)) in RULES.iter().enumerate() {
            let y = infer(load_peak[l], dir_peak[d]);
            let got = if y > THRESHOLD {
                Output::On
            } else if y < 0.4 {
                Output::Off
            } else {
                Output::DeadZone
            };
            assert_eq!(got, o, "rule {} gives {y}", n + 1);
        }
    }

    #[test]
    fn bench_compression_load_is_assistive_backwards_only() {
        // 1500 N compression load, rod at rest: p_A·A_A − p_B·A_B ≈ +1500 N (Figure 5.11b/c)
        assert!(!is_assistive(1500.0, 1.0e-4), "forward against the load");
        assert!(is_assistive(1500.0, -1.0e-4), "backward with the load");
        assert!(!is_assistive(-1500.0, -1.0e-4));
        assert!(is_assistive(-1500.0, 1.0e-4));
    }
}
