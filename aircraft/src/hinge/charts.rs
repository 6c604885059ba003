//! The DATCOM charts: one- and two-variable tables, read clamped.

use serde::{Deserialize, Serialize};
use std::path::Path;

/// A one-variable chart: `values` at increasing `breakpoints`, read by linear interpolation
/// and held at the end values outside them (as Digital DATCOM's lookups are clamped).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Chart1 {
    /// DATCOM figure and where its numbers were taken from
    pub source: String,
    /// what the value is
    pub quantity: String,
    /// "1" (dimensionless) or "1/rad"
    pub unit: String,
    /// name of the argument, checked against what the code passes
    pub variable: String,
    pub breakpoints: Vec<f64>,
    pub values: Vec<f64>,
}

/// A two-variable chart: one row of `values` per row breakpoint, across the column
/// breakpoints; bilinear interpolation, clamped at the edges.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Chart2 {
    pub source: String,
    pub quantity: String,
    pub unit: String,
    pub row_variable: String,
    pub row_breakpoints: Vec<f64>,
    pub column_variable: String,
    pub column_breakpoints: Vec<f64>,
    pub values: Vec<Vec<f64>>,
}

/// A straight-line fit `intercept + slope·variable`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinearFit {
    pub source: String,
    pub quantity: String,
    pub unit: String,
    pub variable: String,
    pub intercept: f64,
    pub slope: f64,
}

/// Fig 6.1.3.1-12a: balance factor on c_hα, by nose shape.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BalanceAlphaCharts {
    pub sharp: Chart1,
    pub elliptic: Chart1,
    pub round: Chart1,
}

/// Fig 6.1.3.2-13a/b/c: balance factor on c_hδ; the elliptic and round noses also vary with t/c.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BalanceDeltaCharts {
    pub sharp: Chart1,
    pub elliptic: Chart2,
    pub round: Chart2,
}

/// Every chart of the method (`resources/aircraft/datcom-hinge-charts.toml`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DatcomCharts {
    /// (c_lα)_theory(t/c), `hinge.f`'s fit to Fig 4.1.1.2-8b
    pub section_lift_slope_theory: LinearFit,
    /// Fig 4.1.1.2-8a: k_lα = c_lα/(c_lα)_theory (log10 Re, tan ½φ′_TE)
    pub lift_slope_ratio: Chart2,
    /// Fig 6.1.1.1-39a: (c_lδ)_theory (t/c, E)
    pub flap_lift_theory: Chart2,
    /// Fig 6.1.1.1-39b: k_lδ = c_lδ/(c_lδ)_theory (k_lα, E)
    pub flap_lift_ratio: Chart2,
    /// Fig 6.1.3.1-11: (c_hα)_theory (t/c, E)
    pub ch_alpha_theory: Chart2,
    /// Fig 6.1.3.1-11: c_hα/(c_hα)_theory (k_lα, E)
    pub ch_alpha_ratio: Chart2,
    /// Fig 6.1.3.2-12: (c_hδ)_theory (t/c, E)
    pub ch_delta_theory: Chart2,
    /// Fig 6.1.3.2-12: c_hδ/(c_hδ)_theory (k_lα, E)
    pub ch_delta_ratio: Chart2,
    pub balance_alpha: BalanceAlphaCharts,
    pub balance_delta: BalanceDeltaCharts,
    /// Fig 6.1.6.1-19a: ΔC_hα/(c_lα·B₂·K_α·cos Λ) (A)
    pub wing_ch_alpha_increment: Chart1,
    /// Fig 6.1.6.1-19b: K_α (η)
    pub wing_k_alpha: Chart1,
    /// Fig 6.1.6.1-19c: B₂ (c_b/c_f normal, E′)
    pub wing_b2: Chart2,
    /// Fig 6.1.6.2-15a: ΔC_hδ/(Δc_l/δ·B₂·K_δ·cos Λ·cos Λ_HL) (E′, A)
    pub wing_ch_delta_increment: Chart2,
    /// Fig 6.1.6.2-15b: K_δ (η)
    pub wing_k_delta: Chart1,
}

// Argument names the code passes; a chart whose axis names differ (say, transposed) is refused.
const T_C: &str = "thickness_ratio";
const E: &str = "flap_chord_ratio";
const E_N: &str = "flap_chord_ratio_normal";
const K_LA: &str = "lift_slope_ratio";
const LOG_RE: &str = "log10_reynolds_mac";
const TAN_TE: &str = "tan_half_te_angle_90_99";
const BAL: &str = "balance_ratio";
const BAL_N: &str = "balance_chord_ratio_normal";
const ETA: &str = "span_station";
const AR: &str = "aspect_ratio";

impl DatcomCharts {
    /// Reads and checks the chart file; errors name the file and, for a parse error, the line.
    pub fn load(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Self::from_toml_str(&text, &path.display().to_string())
    }

    /// Parses chart TOML text; `origin` names it in error messages.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, String> {
        let charts: Self = crate::toml_file::parse(text, origin)?;
        charts.check().map_err(|e| format!("{origin}: {e}"))?;
        Ok(charts)
    }

    /// Every table: breakpoints finite and strictly increasing, one value per breakpoint,
    /// axes named as the code uses them.
    fn check(&self) -> Result<(), String> {
        let two: [(&str, &Chart2, &str, &str); 10] = [
            ("lift_slope_ratio", &self.lift_slope_ratio, LOG_RE, TAN_TE),
            ("flap_lift_theory", &self.flap_lift_theory, T_C, E),
            ("flap_lift_ratio", &self.flap_lift_ratio, K_LA, E),
            ("ch_alpha_theory", &self.ch_alpha_theory, T_C, E),
            ("ch_alpha_ratio", &self.ch_alpha_ratio, K_LA, E),
            ("ch_delta_theory", &self.ch_delta_theory, T_C, E),
            ("ch_delta_ratio", &self.ch_delta_ratio, K_LA, E),
            (
                "balance_delta.elliptic",
                &self.balance_delta.elliptic,
                T_C,
                BAL,
            ),
            ("balance_delta.round", &self.balance_delta.round, T_C, BAL),
            ("wing_b2", &self.wing_b2, BAL_N, E_N),
        ];
        for (name, chart, rows, columns) in two {
            chart
                .check(rows, columns)
                .map_err(|e| format!("[{name}]: {e}"))?;
        }
        self.wing_ch_delta_increment
            .check(E_N, AR)
            .map_err(|e| format!("[wing_ch_delta_increment]: {e}"))?;
        let one: [(&str, &Chart1, &str); 7] = [
            ("balance_alpha.sharp", &self.balance_alpha.sharp, BAL),
            ("balance_alpha.elliptic", &self.balance_alpha.elliptic, BAL),
            ("balance_alpha.round", &self.balance_alpha.round, BAL),
            ("balance_delta.sharp", &self.balance_delta.sharp, BAL),
            ("wing_ch_alpha_increment", &self.wing_ch_alpha_increment, AR),
            ("wing_k_alpha", &self.wing_k_alpha, ETA),
            ("wing_k_delta", &self.wing_k_delta, ETA),
        ];
        for (name, chart, variable) in one {
            chart
                .check(variable)
                .map_err(|e| format!("[{name}]: {e}"))?;
        }
        let fit = &self.section_lift_slope_theory;
        if fit.variable != T_C || !fit.intercept.is_finite() || !fit.slope.is_finite() {
            return Err(format!(
                "[section_lift_slope_theory]: expected finite intercept and slope in {T_C}"
            ));
        }
        Ok(())
    }
}

fn check_axis(name: &str, expected: &str, breakpoints: &[f64]) -> Result<(), String> {
    if name != expected {
        return Err(format!("axis is `{name}`, the code expects `{expected}`"));
    }
    if breakpoints.len() < 2 || breakpoints.iter().any(|b| !b.is_finite()) {
        return Err(format!("`{name}` needs at least two finite breakpoints"));
    }
    if breakpoints.windows(2).any(|w| !(w[1] > w[0])) {
        return Err(format!("`{name}` breakpoints do not increase"));
    }
    Ok(())
}

fn check_values(values: &[f64], count: usize) -> Result<(), String> {
    if values.len() != count {
        return Err(format!("{} values for {count} breakpoints", values.len()));
    }
    if values.iter().any(|v| !v.is_finite()) {
        return Err("a value is not finite".to_string());
    }
    Ok(())
}

impl Chart1 {
    fn check(&self, variable: &str) -> Result<(), String> {
        check_axis(&self.variable, variable, &self.breakpoints)?;
        check_values(&self.values, self.breakpoints.len())
    }

    /// Value at `x`; a lookup outside the breakpoints is held at the end and noted in `clamps`.
    pub fn at(&self, x: f64, clamps: &mut Vec<String>) -> Result<f64, String> {
        note_clamp(&self.quantity, &self.variable, &self.breakpoints, x, clamps);
        interpolate(&self.breakpoints, &self.values, x)
            .ok_or_else(|| format!("chart `{}` is malformed or x = {x}", self.quantity))
    }
}

impl Chart2 {
    fn check(&self, rows: &str, columns: &str) -> Result<(), String> {
        check_axis(&self.row_variable, rows, &self.row_breakpoints)?;
        check_axis(&self.column_variable, columns, &self.column_breakpoints)?;
        check_values_rows(&self.values, self.row_breakpoints.len())?;
        for (i, row) in self.values.iter().enumerate() {
            check_values(row, self.column_breakpoints.len())
                .map_err(|e| format!("row {i}: {e}"))?;
        }
        Ok(())
    }

    /// Bilinear value at (`row`, `column`), clamped at the edges (clamps noted).
    pub fn at(&self, row: f64, column: f64, clamps: &mut Vec<String>) -> Result<f64, String> {
        let bad = || {
            format!(
                "chart `{}` is malformed or ({row}, {column})",
                self.quantity
            )
        };
        note_clamp(
            &self.quantity,
            &self.row_variable,
            &self.row_breakpoints,
            row,
            clamps,
        );
        note_clamp(
            &self.quantity,
            &self.column_variable,
            &self.column_breakpoints,
            column,
            clamps,
        );
        let along_columns = self
            .values
            .iter()
            .map(|r| interpolate(&self.column_breakpoints, r, column))
            .collect::<Option<Vec<f64>>>()
            .ok_or_else(bad)?;
        interpolate(&self.row_breakpoints, &along_columns, row).ok_or_else(bad)
    }
}

fn check_values_rows(rows: &[Vec<f64>], count: usize) -> Result<(), String> {
    if rows.len() != count {
        return Err(format!(
            "{} rows of values for {count} row breakpoints",
            rows.len()
        ));
    }
    Ok(())
}

fn note_clamp(quantity: &str, variable: &str, xs: &[f64], x: f64, clamps: &mut Vec<String>) {
    if let (Some(&lo), Some(&hi)) = (xs.first(), xs.last()) {
        if x < lo || x > hi {
            clamps.push(format!(
                "{quantity}: {variable} = {x:.4} held at [{lo}, {hi}]"
            ));
        }
    }
}

/// Clamped linear interpolation; `None` for a non-finite `x` or mismatched arrays.
pub(super) fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> Option<f64> {
    if xs.len() != ys.len() || !x.is_finite() {
        return None;
    }
    let (&x_first, &y_first) = (xs.first()?, ys.first()?);
    if x <= x_first {
        return Some(y_first);
    }
    for (xw, yw) in xs.windows(2).zip(ys.windows(2)) {
        if x <= xw[1] {
            return Some(yw[0] + (yw[1] - yw[0]) * (x - xw[0]) / (xw[1] - xw[0]));
        }
    }
    ys.last().copied()
}
