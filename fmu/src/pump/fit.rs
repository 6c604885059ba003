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

use super::curve::{combination_flow, combination_torque, combination_units, UnitCurve};
use super::thesis_tables::{BenchTables, Cell};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use std::f64::consts::PI;

/// Bench unit displacements P1, P2, P3 (§6.1), m³/rev.
pub const BENCH_DISPLACEMENTS_M3_REV: [f64; 3] = [2.5e-6, 4.0e-6, 6.0e-6];

// scales that make the least-squares columns O(1)
const P_SCALE: f64 = 1.0e7;
const W_SCALE: f64 = 100.0;

/// Fits the flow coefficients of each unit to the cells.
pub fn fit_flow(cells: &[Cell], displacements: &[f64]) -> Vec<UnitCurve> {
    let n_units = displacements.len();
    let n_par = 4 * n_units;
    let mut a = DMatrix::<f64>::zeros(cells.len(), n_par);
    let mut rhs = DVector::<f64>::zeros(cells.len());
    for (r, c) in cells.iter().enumerate() {
        let (p, w) = (c.pressure_pa / P_SCALE, c.speed_rad_s / W_SCALE);
        for k in combination_units(c.mask, n_units) {
            a[(r, 4 * k)] += w;
            a[(r, 4 * k + 1)] += w * p;
            a[(r, 4 * k + 2)] += p;
            a[(r, 4 * k + 3)] += p * p;
        }
        rhs[r] = c.flow_m3_s / crate::LPM;
    }
    let x = a.svd(true, true).solve(&rhs, 1e-12).expect("least squares");
    (0..n_units)
        .map(|k| UnitCurve {
            displacement_m3_rev: displacements[k],
            a0: x[4 * k] * crate::LPM / W_SCALE,
            a1: x[4 * k + 1] * crate::LPM / (W_SCALE * P_SCALE),
            b1: x[4 * k + 2] * crate::LPM / P_SCALE,
            b2: x[4 * k + 3] * crate::LPM / (P_SCALE * P_SCALE),
            c0: 0.0,
            c1: 0.0,
            d0: 0.0,
            d1: displacements[k] / (2.0 * PI),
        })
        .collect()
}

/// Ideal torque of a combination, Σ D·p/2π.
fn ideal_torque(displacements: &[f64], mask: usize, p: f64) -> f64 {
    combination_units(mask, displacements.len()).map(|k| displacements[k]).sum::<f64>() * p / (2.0 * PI)
}

/// Fits the non-negative loss torque to the physically valid cells of Table 6.6.
pub fn fit_torque(cells: &[Cell], units: &mut [UnitCurve]) -> [f64; 3] {
    let displacements: Vec<f64> = units.iter().map(|u| u.displacement_m3_rev).collect();
    let d_ref = displacements.iter().cloned().fold(0.0, f64::max);
    let valid: Vec<&Cell> =
        cells.iter().filter(|c| c.torque_nm >= ideal_torque(&displacements, c.mask, c.pressure_pa)).collect();
    // columns: kv·ω, kc, kp·p, each summed over the active units with weight D/D_ref
    let mut active = [true; 3];
    let mut coef = [0.0; 3];
    for _ in 0..3 {
        let cols: Vec<usize> = (0..3).filter(|&i| active[i]).collect();
        let mut a = DMatrix::<f64>::zeros(valid.len(), cols.len());
        let mut rhs = DVector::<f64>::zeros(valid.len());
        for (r, c) in valid.iter().enumerate() {
            let weight: f64 = combination_units(c.mask, units.len()).map(|k| displacements[k] / d_ref).sum();
            let basis = [c.speed_rad_s / W_SCALE, 1.0, c.pressure_pa / P_SCALE];
            for (j, &col) in cols.iter().enumerate() {
                a[(r, j)] = weight * basis[col];
            }
            rhs[r] = c.torque_nm - ideal_torque(&displacements, c.mask, c.pressure_pa);
        }
        let x = a.svd(true, true).solve(&rhs, 1e-12).expect("least squares");
        coef = [0.0; 3];
        for (j, &col) in cols.iter().enumerate() {
            coef[col] = x[j];
        }
        let mut changed = false;
        for i in 0..3 {
            if active[i] && coef[i] < 0.0 {
                active[i] = false;
                coef[i] = 0.0;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    let [kv, kc, kp] = [coef[0] / W_SCALE, coef[1], coef[2] / P_SCALE];
    for u in units.iter_mut() {
        let s = u.displacement_m3_rev / d_ref;
        u.c0 = kv * s;
        u.c1 = 0.0;
        u.d0 = kc * s;
        u.d1 = u.ideal_a() + kp * s;
    }
    [kv, kc, kp]
}

/// How the reconstruction compares with the printed tables.
#[derive(Debug, Clone, Serialize)]
pub struct FitReport {
    pub cells: usize,
    pub flow_rms_error_lpm: f64,
    pub flow_max_error_lpm: f64,
    pub flow_max_error_60_100_bar_lpm: f64,
    pub table_6_6_cells_below_hydraulic_power: usize,
    pub table_6_6_cells_below_ideal_torque: usize,
    pub torque_loss_coefficients: [f64; 3],
    pub torque_mean_abs_deviation_nm: f64,
    pub torque_mean_deviation_nm: f64,
    pub torque_max_abs_deviation_nm: f64,
    pub reconstructed_cells_below_hydraulic_power: usize,
}

/// Fits the bench units and reports how the fit lands.
pub fn reconstruct_bench(tables: &BenchTables) -> (Vec<UnitCurve>, FitReport) {
    let cells = tables.cells();
    let mut units = fit_flow(&cells, &BENCH_DISPLACEMENTS_M3_REV);
    let loss = fit_torque(&cells, &mut units);
    let mut flow_sq = 0.0;
    let mut flow_max: f64 = 0.0;
    let mut flow_max_hi: f64 = 0.0;
    let (mut dev_abs, mut dev, mut dev_max) = (0.0, 0.0, 0.0_f64);
    let mut below_after = 0;
    for c in &cells {
        let q = combination_flow(&units, c.mask, c.speed_rad_s, c.pressure_pa);
        let e = (q - c.flow_m3_s).abs() / crate::LPM;
        flow_sq += e * e;
        flow_max = flow_max.max(e);
        if c.pressure_pa >= 60.0 * crate::BAR {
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
    let n = cells.len() as f64;
    let report = FitReport {
        cells: cells.len(),
        flow_rms_error_lpm: (flow_sq / n).sqrt(),
        flow_max_error_lpm: flow_max,
        flow_max_error_60_100_bar_lpm: flow_max_hi,
        table_6_6_cells_below_hydraulic_power: cells.iter().filter(|c| c.shaft_power_w() < c.hydraulic_power_w()).count(),
        table_6_6_cells_below_ideal_torque: cells
            .iter()
            .filter(|c| c.torque_nm < ideal_torque(&BENCH_DISPLACEMENTS_M3_REV, c.mask, c.pressure_pa))
            .count(),
        torque_loss_coefficients: loss,
        torque_mean_abs_deviation_nm: dev_abs / n,
        torque_mean_deviation_nm: dev / n,
        torque_max_abs_deviation_nm: dev_max,
        reconstructed_cells_below_hydraulic_power: below_after,
    };
    (units, report)
}
