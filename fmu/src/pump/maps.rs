//! Map generator (thesis Ch. 4, Phase 2 Steps 3–4) and the maps the pump-unit selector reads.
//!
//! For every operating point (pressure × flow) each combination of units is checked for the
//! speed it needs (eq. 4.12) inside the motor's speed range (eq. 4.18); of those that can, the
//! one of best overall efficiency η = p·q/(T·ω) (eq. 4.15) is selected. Below the smallest flow
//! any combination reaches at minimum speed, the map keeps the combination of smallest flow at
//! minimum speed (the actuator then moves in small discrete steps, §7.1, Figure 7.3b); above
//! the largest, every unit at maximum speed.

use super::curve::{combination_flow, combination_speed, combination_torque, UnitCurve};
use crate::motor::losses::LossTables;
use crate::table::read_csv;
use crate::ModelError;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Grid and speed range of a map set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MapSpec {
    pub max_pressure_pa: f64,
    pub pressure_step_pa: f64,
    pub max_flow_m3_s: f64,
    pub flow_step_m3_s: f64,
    pub min_speed_rad_s: f64,
    pub max_speed_rad_s: f64,
    #[serde(default)]
    pub criterion: Criterion,
}

/// What "best efficiency" means when the selector ranks combinations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Criterion {
    /// pump overall efficiency p·q/(T·ω), eq. 4.15
    #[default]
    Pump,
    /// hydraulic output over electrical input p·q/(T·ω + drive losses), with the Annex B
    /// losses of motor and inverter; this is how Table 6.5 reads, and it favours a large unit
    /// at low speed over a small one at high speed, as Table 6.3 does
    Electrical,
}

/// Selection, speed, efficiency and torque maps over pressure × flow.
#[derive(Debug, Clone, PartialEq)]
pub struct PumpMaps {
    pub spec: MapSpec,
    pub pressures_pa: Vec<f64>,
    pub flows_m3_s: Vec<f64>,
    /// unit-combination bit mask, `[pressure][flow]`
    pub selection: Vec<Vec<u8>>,
    pub speed_rad_s: Vec<Vec<f64>>,
    pub efficiency: Vec<Vec<f64>>,
    pub torque_nm: Vec<Vec<f64>>,
    /// some combination meets the point inside the speed range (eq. 4.18); where none does, the
    /// cell holds the nearest the pump can do (see [`select`])
    pub feasible: Vec<Vec<bool>>,
}

/// The selector's answer for one operating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Selection {
    pub combination: u8,
    pub speed_rad_s: f64,
    pub efficiency: f64,
    pub torque_nm: f64,
    /// a combination meets the point inside the speed range (eq. 4.18)
    pub feasible: bool,
}

/// One combination at one operating point: the speed it needs (eq. 4.12), `None` outside the
/// speed range (eq. 4.18), else its efficiency under the spec's criterion and its torque.
pub fn evaluate(
    units: &[UnitCurve],
    spec: &MapSpec,
    losses: Option<&LossTables>,
    combination: usize,
    p: f64,
    q: f64,
) -> Option<Selection> {
    let w = combination_speed(units, combination, q, p);
    if !(spec.min_speed_rad_s..=spec.max_speed_rad_s).contains(&w) {
        return None;
    }
    Some(Selection {
        combination: combination as u8,
        speed_rad_s: w,
        efficiency: efficiency(units, spec, losses, combination, w, p, q),
        torque_nm: combination_torque(units, combination, w, p),
        feasible: true,
    })
}

/// The spec's criterion for `combination` delivering `q` at speed `w` against `p`. Efficiency
/// needs a pressure: at (almost) zero differential it is taken at 1 bar.
fn efficiency(
    units: &[UnitCurve],
    spec: &MapSpec,
    losses: Option<&LossTables>,
    combination: usize,
    w: f64,
    p: f64,
    q: f64,
) -> f64 {
    let p_rank = p.max(1.0e5);
    let t = combination_torque(units, combination, w, p_rank);
    let drive_loss = match (spec.criterion, losses) {
        (Criterion::Electrical, Some(l)) => l.total_w(w, t),
        _ => 0.0,
    };
    p_rank * q.max(0.0) / (t.max(1e-9) * w + drive_loss)
}

/// Best combination at one operating point (eq. 4.15–4.18).
pub fn select(
    units: &[UnitCurve],
    spec: &MapSpec,
    losses: Option<&LossTables>,
    p: f64,
    q: f64,
) -> Selection {
    let none = Selection {
        combination: 0,
        speed_rad_s: 0.0,
        efficiency: 0.0,
        torque_nm: 0.0,
        feasible: true,
    };
    if q <= 0.0 {
        return none;
    }
    let n_comb = 1usize << units.len();
    let mut best: Option<Selection> = None;
    for c in 1..n_comb {
        if let Some(s) = evaluate(units, spec, losses, c, p, q) {
            if best.is_none_or(|b| s.efficiency > b.efficiency + 1e-12) {
                best = Some(s);
            }
        }
    }
    if let Some(b) = best {
        return b;
    }
    // outside every combination's range: smallest flow at minimum speed, or all at maximum
    let w_min = spec.min_speed_rad_s;
    let (c_small, q_small) = (1..n_comb)
        .map(|c| (c, combination_flow(units, c, w_min, p)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((1, 0.0));
    let (c, w) = if q < q_small {
        (c_small, w_min)
    } else {
        (n_comb - 1, spec.max_speed_rad_s)
    };
    let q_delivered = combination_flow(units, c, w, p);
    Selection {
        combination: c as u8,
        speed_rad_s: w,
        efficiency: efficiency(units, spec, losses, c, w, p, q_delivered),
        torque_nm: combination_torque(units, c, w, p),
        feasible: false,
    }
}

/// Pressure axis, flow axis and values of one map file.
type MapFile = (Vec<f64>, Vec<f64>, Vec<Vec<f64>>);

impl PumpMaps {
    /// Generates the four maps for a set of units over a grid.
    pub fn generate(units: &[UnitCurve], spec: MapSpec, losses: Option<&LossTables>) -> Self {
        let np = (spec.max_pressure_pa / spec.pressure_step_pa).round() as usize + 1;
        let nq = (spec.max_flow_m3_s / spec.flow_step_m3_s).round() as usize + 1;
        let pressures_pa: Vec<f64> = (0..np).map(|i| i as f64 * spec.pressure_step_pa).collect();
        let flows_m3_s: Vec<f64> = (0..nq).map(|j| j as f64 * spec.flow_step_m3_s).collect();
        let mut m = PumpMaps {
            spec,
            selection: vec![vec![0; nq]; np],
            speed_rad_s: vec![vec![0.0; nq]; np],
            efficiency: vec![vec![0.0; nq]; np],
            torque_nm: vec![vec![0.0; nq]; np],
            feasible: vec![vec![true; nq]; np],
            pressures_pa,
            flows_m3_s,
        };
        for i in 0..np {
            for j in 0..nq {
                let s = select(units, &spec, losses, m.pressures_pa[i], m.flows_m3_s[j]);
                m.selection[i][j] = s.combination;
                m.speed_rad_s[i][j] = s.speed_rad_s;
                m.efficiency[i][j] = s.efficiency;
                m.torque_nm[i][j] = s.torque_nm;
                m.feasible[i][j] = s.feasible;
            }
        }
        m
    }

    fn index(axis: &[f64], step: f64, x: f64) -> usize {
        ((x / step).round().max(0.0) as usize).min(axis.len() - 1)
    }

    /// Nearest map cell for system pressure `p` and flow demand `q` (both clamped to the grid).
    pub fn cell(&self, p: f64, q: f64) -> (usize, usize) {
        (
            Self::index(&self.pressures_pa, self.spec.pressure_step_pa, p),
            Self::index(&self.flows_m3_s, self.spec.flow_step_m3_s, q),
        )
    }

    pub fn combination_at(&self, p: f64, q: f64) -> u8 {
        let (i, j) = self.cell(p, q);
        self.selection[i][j]
    }

    /// Writes the maps as CSV files (pressure rows in bar, flow columns in L/min) into `dir`.
    pub fn write_csv(&self, dir: &Path, comment: &str) -> std::io::Result<()> {
        std::fs::create_dir_all(dir)?;
        let header = {
            let mut h = String::from("pressure_bar");
            for q in &self.flows_m3_s {
                h.push_str(&format!(",q_{:.1}_lpm", q / crate::LPM));
            }
            h
        };
        let write = |name: &str,
                     what: &str,
                     cell: &dyn Fn(usize, usize) -> String|
         -> std::io::Result<()> {
            let mut s = format!("# {comment}\n# {what}\n{header}\n");
            for i in 0..self.pressures_pa.len() {
                s.push_str(&format!("{}", (self.pressures_pa[i] / crate::BAR).round()));
                for j in 0..self.flows_m3_s.len() {
                    s.push(',');
                    s.push_str(&cell(i, j));
                }
                s.push('\n');
            }
            std::fs::write(dir.join(name), s)
        };
        write(
            "selection.csv",
            "unit-combination bit mask (bit 0 = first unit)",
            &|i, j| self.selection[i][j].to_string(),
        )?;
        write("speed_rpm.csv", "shaft speed [rpm]", &|i, j| {
            format!("{:.1}", self.speed_rad_s[i][j] / crate::RPM)
        })?;
        write(
            "efficiency.csv",
            "efficiency of the selection criterion (spec.json) [-]",
            &|i, j| format!("{:.4}", self.efficiency[i][j]),
        )?;
        write("torque_nm.csv", "shaft torque [N.m]", &|i, j| {
            format!("{:.3}", self.torque_nm[i][j])
        })?;
        write(
            "feasible.csv",
            "1: a combination meets the point inside the speed range (eq. 4.18); 0: the nearest the pump can do",
            &|i, j| u8::from(self.feasible[i][j]).to_string(),
        )?;
        std::fs::write(
            dir.join("spec.json"),
            serde_json::to_string_pretty(&self.spec).unwrap_or_default(),
        )
    }

    /// Reads maps written by [`PumpMaps::write_csv`].
    pub fn read_csv(dir: &Path) -> Result<Self, ModelError> {
        let spec_path = dir.join("spec.json");
        let spec_text = std::fs::read_to_string(&spec_path).map_err(|source| ModelError::Io {
            path: spec_path.clone(),
            source,
        })?;
        let spec: MapSpec =
            serde_json::from_str(&spec_text).map_err(|e| ModelError::parse(&spec_path, e))?;
        let load = |name: &str, scale: f64| -> Result<MapFile, ModelError> {
            let path = dir.join(name);
            let (header, rows) = read_csv(&path)?;
            let flows = header
                .iter()
                .skip(1)
                .map(|h| {
                    h.trim_start_matches("q_")
                        .trim_end_matches("_lpm")
                        .parse::<f64>()
                        .map(|v| v * crate::LPM)
                        .map_err(|_| {
                            ModelError::parse(&path, format!("column '{h}' is not q_<L/min>_lpm"))
                        })
                })
                .collect::<Result<Vec<_>, _>>()?;
            let pressures = rows.iter().map(|r| r[0] * crate::BAR).collect();
            let values = rows
                .iter()
                .map(|r| r[1..].iter().map(|v| v * scale).collect())
                .collect();
            Ok((pressures, flows, values))
        };
        let (pressures_pa, flows_m3_s, sel) = load("selection.csv", 1.0)?;
        let (_, _, speed_rad_s) = load("speed_rpm.csv", crate::RPM)?;
        let (_, _, efficiency) = load("efficiency.csv", 1.0)?;
        let (_, _, torque_nm) = load("torque_nm.csv", 1.0)?;
        let (_, _, feasible) = load("feasible.csv", 1.0)?;
        let shape_ok = |m: &Vec<Vec<f64>>| {
            m.len() == pressures_pa.len() && m.iter().all(|r| r.len() == flows_m3_s.len())
        };
        if !(shape_ok(&sel)
            && shape_ok(&speed_rad_s)
            && shape_ok(&efficiency)
            && shape_ok(&torque_nm)
            && shape_ok(&feasible))
            || pressures_pa.is_empty()
        {
            return Err(ModelError::parse(dir, "map files disagree in shape"));
        }
        let selection = sel
            .iter()
            .map(|r| r.iter().map(|&v| v as u8).collect())
            .collect();
        Ok(PumpMaps {
            spec,
            pressures_pa,
            flows_m3_s,
            selection,
            speed_rad_s,
            efficiency,
            torque_nm,
            feasible: feasible
                .iter()
                .map(|r| r.iter().map(|&v| v != 0.0).collect())
                .collect(),
        })
    }
}
