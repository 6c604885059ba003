//! Reconstruction of the bench pump-unit curves from the thesis maps (SPEC §2).
//!
//! The thesis gives the unit curves only as figures (6.5, 6.6), but each cell of Tables
//! 6.3/6.4 says "combination c at speed n delivers q at p". With the linear model of eq. 4.9
//! per unit, q = (a0 + a1·p)·ω + b1·p + b2·p², all cells together are a linear least-squares
//! problem in the twelve coefficients of the three units; the pressure dependence is smooth
//! by construction, which matters at 20–40 bar where unit P2 is rarely selected.
//!
//! Torque: Table 6.6 cannot be fitted as printed, because in many cells T·ω is below the
//! hydraulic output p·q (no pump can do that) and in more it is below the ideal D·p/2π. The
//! thesis computed it from electrical input minus the Annex B motor losses, which inflates the
//! losses and deflates the torque. We keep the physics: per unit T = D·p/2π + loss, the loss
//! torque (kv·ω + kc + kp·p) scaled with displacement and never negative, fitted to the cells
//! of Table 6.6 that respect T ≥ D·p/2π.

use super::thesis_tables::{BenchTables, Cell};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use vsdeha::pump::curve::{combination_flow, combination_torque, combination_units, UnitCurve};

/// Bench unit displacements P1, P2, P3 (§6.1), m³/rev.
pub const BENCH_DISPLACEMENTS_M3_REV: [f64; 3] = [2.5e-6, 4.0e-6, 6.0e-6];

// scales that make the least-squares columns O(1)
const P_SCALE: f64 = 1.0e7;
const W_SCALE: f64 = 100.0;

/// Weight of the smoothness rows (second differences over the knots) relative to one cell,
/// for a (per 100 rad/s, in L/min) and b (L/min): the data rule where they are rich, the
/// smoothness where a unit is rarely selected (P2 at 20–40 bar).
const SMOOTH_A: f64 = 3.0;
const SMOOTH_B: f64 = 0.3;

/// Fits a(p), b(p) of each unit at the map's pressure rows as knots.
pub fn fit_flow(cells: &[Cell], displacements: &[f64]) -> Vec<UnitCurve> {
    let mut knots: Vec<f64> = cells.iter().map(|c| c.pressure_pa).collect();
    knots.sort_by(f64::total_cmp);
    knots.dedup();
    let nk = knots.len();
    let n_units = displacements.len();
    let n_par = 2 * nk * n_units;
    let ia = |k: usize, j: usize| 2 * (k * nk + j);
    let n_smooth = if nk >= 3 { 2 * n_units * (nk - 2) } else { 0 };
    let mut a = DMatrix::<f64>::zeros(cells.len() + n_smooth, n_par);
    let mut rhs = DVector::<f64>::zeros(cells.len() + n_smooth);
    for (r, c) in cells.iter().enumerate() {
        let j = knots.iter().position(|&p| p == c.pressure_pa).unwrap_or(0);
        let w = c.speed_rad_s / W_SCALE;
        for k in combination_units(c.mask, n_units) {
            a[(r, ia(k, j))] += w;
            a[(r, ia(k, j) + 1)] += 1.0;
        }
        rhs[r] = c.flow_m3_s / vsdeha::LPM;
    }
    let mut r = cells.len();
    for k in 0..n_units {
        for j in 1..nk.saturating_sub(1) {
            for (off, weight) in [(0, SMOOTH_A), (1, SMOOTH_B)] {
                a[(r, ia(k, j - 1) + off)] = weight;
                a[(r, ia(k, j) + off)] = -2.0 * weight;
                a[(r, ia(k, j + 1) + off)] = weight;
                r += 1;
            }
        }
    }
    let x = a.svd(true, true).solve(&rhs, 1e-12).expect("least squares");
    let to_a = vsdeha::LPM / W_SCALE;
    (0..n_units)
        .map(|k| {
            let av: Vec<f64> = (0..nk).map(|j| x[ia(k, j)] * to_a).collect();
            let bv: Vec<f64> = (0..nk).map(|j| x[ia(k, j) + 1] * vsdeha::LPM).collect();
            // a(0) by linear extrapolation of the first segment
            let a0 = if nk >= 2 {
                av[0] - (av[1] - av[0]) / (knots[1] - knots[0]) * knots[0]
            } else {
                av[0]
            };
            UnitCurve {
                displacement_m3_rev: displacements[k],
                pressure_knots_pa: knots.clone(),
                a: av,
                b: bv,
                a0,
                c0: 0.0,
                d0: 0.0,
                d1: 0.0,
            }
        })
        .collect()
}

/// Ideal torque of a combination, Σ max(a(0), a(p))·p: the effective displacement's.
fn ideal_torque(units: &[UnitCurve], mask: usize, p: f64) -> f64 {
    combination_units(mask, units.len())
        .map(|k| units[k].a(p).max(units[k].a0))
        .sum::<f64>()
        * p
}

/// Fits the loss torque T − D_eff·p/2π = w·(kv·ω + kc + kp·p) (w = the combination's effective
/// displacement over the largest unit's) to every cell of Table 6.6, then keeps only
/// non-negative coefficients.
pub fn fit_torque(cells: &[Cell], units: &mut [UnitCurve]) -> [f64; 3] {
    let displacements: Vec<f64> = units.iter().map(|u| u.ideal_a()).collect();
    let d_ref = displacements.iter().cloned().fold(0.0, f64::max);
    let valid: Vec<&Cell> = cells.iter().collect();
    // columns: kv·ω, kc, kp·p, each summed over the active units with weight D_eff/D_eff,ref
    let mut a = DMatrix::<f64>::zeros(valid.len(), 3);
    let mut rhs = DVector::<f64>::zeros(valid.len());
    for (r, c) in valid.iter().enumerate() {
        let weight: f64 = combination_units(c.mask, units.len())
            .map(|k| displacements[k] / d_ref)
            .sum();
        let basis = [c.speed_rad_s / W_SCALE, 1.0, c.pressure_pa / P_SCALE];
        for j in 0..3 {
            a[(r, j)] = weight * basis[j];
        }
        rhs[r] = c.torque_nm - ideal_torque(units, c.mask, c.pressure_pa);
    }
    let x = a.svd(true, true).solve(&rhs, 1e-12).expect("least squares");
    let raw = [x[0] / W_SCALE, x[1], x[2] / P_SCALE];
    // the physics: no loss coefficient below zero (Table 6.6 sits below the ideal torque, so
    // its pressure slope comes out negative and is dropped; its speed slope is kept)
    for u in units.iter_mut() {
        let s = u.ideal_a() / d_ref;
        u.c0 = raw[0].max(0.0) * s;
        u.d0 = raw[1].max(0.0) * s;
        u.d1 = raw[2].max(0.0) * s;
    }
    raw
}

#[derive(Debug, Clone, Serialize)]
pub struct FitReport {
    pub cells: usize,
    /// [pressure bar, flow L/min, unit mask] of the cells left out of the flow fit
    pub flow_fit_rejected_cells: Vec<[f64; 3]>,
    pub effective_displacements_cm3_rev: Vec<f64>,
    pub flow_rms_error_lpm: f64,
    pub flow_max_error_lpm: f64,
    pub flow_max_error_60_100_bar_lpm: f64,
    pub table_6_6_cells_below_hydraulic_power: usize,
    pub table_6_6_cells_below_ideal_torque: usize,
    /// unconstrained least-squares loss coefficients per unit [kv N·m·s/rad, kc N·m, kp N·m/Pa];
    /// negative ones are set to zero in the curves
    pub torque_loss_coefficients: [f64; 3],
    pub torque_mean_abs_deviation_nm: f64,
    pub torque_mean_deviation_nm: f64,
    pub torque_max_abs_deviation_nm: f64,
    pub reconstructed_cells_below_hydraulic_power: usize,
}

/// Cells whose flow residual exceeds this many times the RMS residual are taken as misprints
/// and dropped from the flow fit, the worst first, at most [`MAX_OUTLIERS`] of them.
const OUTLIER_FACTOR: f64 = 4.0;
const MAX_OUTLIERS: usize = 6;

/// Flow fit with outlier rejection; returns the curves and the rejected cells.
pub fn fit_flow_robust(cells: &[Cell], displacements: &[f64]) -> (Vec<UnitCurve>, Vec<Cell>) {
    let mut kept: Vec<Cell> = cells.to_vec();
    let mut rejected = Vec::new();
    loop {
        let units = fit_flow(&kept, displacements);
        let residual = |c: &Cell| {
            (combination_flow(&units, c.mask, c.speed_rad_s, c.pressure_pa) - c.flow_m3_s).abs()
        };
        let rms =
            (kept.iter().map(|c| residual(c).powi(2)).sum::<f64>() / kept.len() as f64).sqrt();
        let worst = kept
            .iter()
            .enumerate()
            .max_by(|a, b| residual(a.1).total_cmp(&residual(b.1)));
        match worst {
            Some((i, c)) if residual(c) > OUTLIER_FACTOR * rms && rejected.len() < MAX_OUTLIERS => {
                rejected.push(kept.remove(i));
            }
            _ => return (units, rejected),
        }
    }
}

/// Fits the bench units and reports how the fit lands.
pub fn reconstruct_bench(tables: &BenchTables) -> (Vec<UnitCurve>, FitReport) {
    let cells = tables.cells();
    let (mut units, rejected) = fit_flow_robust(&cells, &BENCH_DISPLACEMENTS_M3_REV);
    let loss = fit_torque(&cells, &mut units);
    let mut flow_sq = 0.0;
    let mut flow_max: f64 = 0.0;
    let mut flow_max_hi: f64 = 0.0;
    let (mut dev_abs, mut dev, mut dev_max) = (0.0, 0.0, 0.0_f64);
    let mut below_after = 0;
    let kept: Vec<&Cell> = cells
        .iter()
        .filter(|c| {
            !rejected
                .iter()
                .any(|r| r.pressure_pa == c.pressure_pa && r.flow_m3_s == c.flow_m3_s)
        })
        .collect();
    for c in &kept {
        let q = combination_flow(&units, c.mask, c.speed_rad_s, c.pressure_pa);
        let e = (q - c.flow_m3_s).abs() / vsdeha::LPM;
        flow_sq += e * e;
        flow_max = flow_max.max(e);
        if c.pressure_pa >= 60.0 * vsdeha::BAR {
            flow_max_hi = flow_max_hi.max(e);
        }
        let t = combination_torque(&units, c.mask, c.speed_rad_s, c.pressure_pa);
        dev_abs += (t - c.torque_nm).abs();
        dev += t - c.torque_nm;
        dev_max = dev_max.max((t - c.torque_nm).abs());
        if t * c.speed_rad_s < c.hydraulic_power_w() {
            below_after += 1;
        }
    }
    let n = kept.len() as f64;
    let report = FitReport {
        cells: cells.len(),
        flow_fit_rejected_cells: rejected
            .iter()
            .map(|c| {
                [
                    c.pressure_pa / vsdeha::BAR,
                    c.flow_m3_s / vsdeha::LPM,
                    c.mask as f64,
                ]
            })
            .collect(),
        effective_displacements_cm3_rev: units
            .iter()
            .map(|u| u.effective_displacement_m3_rev() * 1e6)
            .collect(),
        flow_rms_error_lpm: (flow_sq / n).sqrt(),
        flow_max_error_lpm: flow_max,
        flow_max_error_60_100_bar_lpm: flow_max_hi,
        table_6_6_cells_below_hydraulic_power: cells
            .iter()
            .filter(|c| c.shaft_power_w() < c.hydraulic_power_w())
            .count(),
        table_6_6_cells_below_ideal_torque: cells
            .iter()
            .filter(|c| c.torque_nm < ideal_torque(&units, c.mask, c.pressure_pa))
            .count(),
        torque_loss_coefficients: loss,
        torque_mean_abs_deviation_nm: dev_abs / n,
        torque_mean_deviation_nm: dev / n,
        torque_max_abs_deviation_nm: dev_max,
        reconstructed_cells_below_hydraulic_power: below_after,
    };
    (units, report)
}
