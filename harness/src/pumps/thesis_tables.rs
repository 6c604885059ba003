//! The bench DHP maps as printed in the thesis (Tables 6.3–6.6), read from
//! `resources/thesis/`. They are reference data for the curve reconstruction and the tests.

use serde::Serialize;
use std::path::Path;
use vsdeha::pump::PumpMaps;
use vsdeha::table::read_csv;
use vsdeha::ModelError;

/// One table over pressure (bar) rows × flow (L/min) columns.
#[derive(Debug, Clone)]
pub struct ThesisTable {
    pub pressures_bar: Vec<f64>,
    pub flows_lpm: Vec<f64>,
    /// `values[row][col]`
    pub values: Vec<Vec<f64>>,
}

impl ThesisTable {
    pub fn load(path: &Path) -> Result<Self, ModelError> {
        let (header, rows) = read_csv(path)?;
        let flows_lpm = header
            .iter()
            .skip(1)
            .map(|h| {
                h.split('_')
                    .find_map(|s| s.parse::<f64>().ok())
                    .ok_or_else(|| {
                        ModelError::parse(path, format!("column '{h}' carries no flow value"))
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(ThesisTable {
            pressures_bar: rows.iter().map(|r| r[0]).collect(),
            flows_lpm,
            values: rows.iter().map(|r| r[1..].to_vec()).collect(),
        })
    }
}

/// Tables 6.3 (selection), 6.4 (speed, rpm), 6.5 (efficiency) and 6.6 (torque, N·m).
#[derive(Debug, Clone)]
pub struct BenchTables {
    pub selection: ThesisTable,
    pub speed_rpm: ThesisTable,
    pub efficiency: ThesisTable,
    pub torque_nm: ThesisTable,
}

impl BenchTables {
    pub fn load(resources: &Path) -> Result<Self, ModelError> {
        let dir = resources.join("thesis");
        Ok(BenchTables {
            selection: ThesisTable::load(&dir.join("table_6_3_selection.csv"))?,
            speed_rpm: ThesisTable::load(&dir.join("table_6_4_speed_rpm.csv"))?,
            efficiency: ThesisTable::load(&dir.join("table_6_5_efficiency.csv"))?,
            torque_nm: ThesisTable::load(&dir.join("table_6_6_torque_nm.csv"))?,
        })
    }

    /// Every operating cell with a unit combination: (pressure Pa, flow m³/s, mask, speed rad/s,
    /// torque N·m, efficiency).
    pub fn cells(&self) -> Vec<Cell> {
        let mut out = Vec::new();
        for (i, p_bar) in self.selection.pressures_bar.iter().enumerate() {
            for (j, q_lpm) in self.selection.flows_lpm.iter().enumerate() {
                let label = self.selection.values[i][j] as u32;
                if label == 0 {
                    continue;
                }
                out.push(Cell {
                    pressure_pa: p_bar * vsdeha::BAR,
                    flow_m3_s: q_lpm * vsdeha::LPM,
                    mask: vsdeha::pump::curve::thesis_label_to_mask(label),
                    speed_rad_s: self.speed_rpm.values[i][j] * vsdeha::RPM,
                    torque_nm: self.torque_nm.values[i][j],
                    efficiency: self.efficiency.values[i][j],
                });
            }
        }
        out
    }
}

#[derive(Debug, Clone, Copy)]
pub struct Cell {
    pub pressure_pa: f64,
    pub flow_m3_s: f64,
    pub mask: usize,
    pub speed_rad_s: f64,
    pub torque_nm: f64,
    pub efficiency: f64,
}

impl Cell {
    /// Hydraulic output p·q, W.
    pub fn hydraulic_power_w(&self) -> f64 {
        self.pressure_pa * self.flow_m3_s
    }

    /// Shaft power T·ω of the printed torque, W.
    pub fn shaft_power_w(&self) -> f64 {
        self.torque_nm * self.speed_rad_s
    }
}

/// How a generated map compares with the thesis's Tables 6.3 and 6.4 at their grid.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Agreement {
    pub cells: usize,
    pub selection_agree: usize,
    pub selection_agree_fraction: f64,
    /// among the cells where the combination agrees, those whose speed is within 5 %
    pub speed_within_5pct: usize,
    pub speed_within_5pct_fraction: f64,
    pub speed_max_relative_error_where_agree: f64,
}

/// Samples the maps at the thesis grid (20–100 bar × 1–16 L/min).
pub fn compare_with_thesis(maps: &PumpMaps, tables: &BenchTables) -> Agreement {
    let (mut cells, mut agree, mut speed_ok, mut worst) = (0, 0, 0, 0.0_f64);
    for (i, p_bar) in tables.selection.pressures_bar.iter().enumerate() {
        for (j, q_lpm) in tables.selection.flows_lpm.iter().enumerate() {
            let label = tables.selection.values[i][j] as u32;
            if label == 0 {
                continue;
            }
            cells += 1;
            let (a, b) = maps.cell(p_bar * vsdeha::BAR, q_lpm * vsdeha::LPM);
            if maps.selection[a][b] as usize == vsdeha::pump::curve::thesis_label_to_mask(label) {
                agree += 1;
                let thesis = tables.speed_rpm.values[i][j] * vsdeha::RPM;
                let rel = (maps.speed_rad_s[a][b] - thesis).abs() / thesis;
                worst = worst.max(rel);
                if rel <= 0.05 {
                    speed_ok += 1;
                }
            }
        }
    }
    Agreement {
        cells,
        selection_agree: agree,
        selection_agree_fraction: agree as f64 / cells.max(1) as f64,
        speed_within_5pct: speed_ok,
        speed_within_5pct_fraction: speed_ok as f64 / agree.max(1) as f64,
        speed_max_relative_error_where_agree: worst,
    }
}
