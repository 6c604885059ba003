//! One candidate through Phases 1–3 (`evaluate`), every candidate of a file ranked
//! (`design_all`), and what is written per candidate: its maps and heat-maps.

use super::requirements::{Candidate, DesignFile, Pattern};
use super::{cm3, heatmap, phase1, phase3};
use crate::design::database::{self, DatabaseUnit};
use crate::pumps::thesis_tables::BenchTables;
use crate::pumps::thesis_tables::{compare_with_thesis, Agreement};
use serde::Serialize;
use std::path::Path;
use vsdeha::motor::losses::LossTables;
use vsdeha::pump::maps::{Criterion, MapSpec};
use vsdeha::pump::PumpMaps;

/// One candidate carried through the three phases.
#[derive(Debug, Clone, Serialize)]
pub struct CandidateResult {
    pub units: usize,
    pub pattern: &'static str,
    /// Phase 1's displacements (null for a pump given outright)
    pub optimised_displacements_cm3: Option<Vec<f64>>,
    pub calculated_speeds_rpm: Option<[f64; 2]>,
    pub objective: Option<f64>,
    pub database_units: Vec<String>,
    pub database_displacements_cm3: Vec<f64>,
    /// Phase 1 met every constraint (a given pump: always)
    pub feasible: bool,
    pub failed_constraint: Option<String>,
    /// share of the band's cells the database pump serves inside the speed range
    pub served_fraction: f64,
    /// every chosen unit's data reach the system's maximum pressure (else the curves are
    /// extrapolated above their last pressure)
    pub data_cover_max_pressure: bool,
    pub average_efficiency: f64,
    pub average_efficiency_after_post_processing: f64,
    pub isolated_cells_replaced: usize,
    pub max_torque_nm: f64,
    pub speed_at_max_torque_rpm: f64,
    pub max_power_w: f64,
    pub rank: usize,
    /// the bench pump against Tables 6.3–6.5, when the requirements file asks
    #[serde(skip_serializing_if = "Option::is_none")]
    pub thesis_tables: Option<TableCheck>,
    pub dir: String,
}

/// A bench pump's maps held against Tables 6.3–6.5 at their cells.
#[derive(Debug, Clone, Serialize)]
pub struct TableCheck {
    pub table_6_3_and_6_4: Agreement,
    /// cells whose efficiency lies within 0.05 of Table 6.5's
    pub table_6_5_within_0_05_fraction: f64,
    pub table_6_5_mean_abs_difference: f64,
}

/// One candidate through Phases 1–3, before anything is written.
pub struct Evaluated {
    pub result: CandidateResult,
    /// the database units chosen, in the order of the combination bits
    pub units: Vec<DatabaseUnit>,
    /// Phase 2's maps as generated, and after the isolated combinations are removed
    pub raw: PumpMaps,
    pub maps: PumpMaps,
}

/// The units of every database directory given.
pub fn load_databases<P: AsRef<Path>>(dirs: &[P]) -> Result<Vec<DatabaseUnit>, String> {
    let mut db = Vec::new();
    for dir in dirs {
        db.extend(database::load_dir(dir.as_ref()).map_err(|e| e.to_string())?);
    }
    Ok(db)
}

/// The drive's loss tables where the criterion ranks by electrical input (Annex B, the FMUs'
/// motor), none where it ranks by the pump alone.
pub fn drive_losses(file: &DesignFile, resources: &Path) -> Result<Option<LossTables>, String> {
    match file.maps.criterion {
        Criterion::Electrical => LossTables::load(&resources.join("motor"))
            .map(Some)
            .map_err(|e| e.to_string()),
        Criterion::Pump => Ok(None),
    }
}

/// Phases 1–3 for one candidate; writes its maps and heat-maps into `dir`.
pub fn evaluate_candidate(
    file: &DesignFile,
    c: &Candidate,
    db: &[DatabaseUnit],
    losses: Option<&LossTables>,
    tables: Option<&BenchTables>,
    dir: &Path,
) -> Result<CandidateResult, String> {
    let mut e = evaluate(file, c, db, losses, tables)?;
    e.result.dir = dir.display().to_string();
    write_outputs(dir, c, &e)?;
    Ok(e.result)
}

/// Phases 1–3 for one candidate.
pub fn evaluate(
    file: &DesignFile,
    c: &Candidate,
    db: &[DatabaseUnit],
    losses: Option<&LossTables>,
    tables: Option<&BenchTables>,
) -> Result<Evaluated, String> {
    let r = &file.requirements;
    let phase1 = match c.pattern {
        Pattern::Given => None,
        _ => Some(phase1::design(file, c)?),
    };
    let targets = match (&phase1, &c.displacements_m3_rev) {
        (Some(p), _) => p.displacements_m3_rev.clone(),
        (None, Some(d)) => d.clone(),
        (None, None) => return Err("a given pump without displacements".into()),
    };
    let chosen: Vec<DatabaseUnit> = targets
        .iter()
        .map(|&d| database::nearest(db, d).clone())
        .collect();
    let units: Vec<_> = chosen.iter().map(|u| u.curve.clone()).collect();
    let spec = MapSpec {
        max_pressure_pa: file.maps.max_pressure_pa,
        pressure_step_pa: file.maps.pressure_step_pa,
        max_flow_m3_s: r.max_flow_m3_s,
        flow_step_m3_s: file.maps.flow_step_m3_s,
        min_speed_rad_s: r.min_speed_rad_s,
        max_speed_rad_s: r.max_speed_rad_s,
        criterion: file.maps.criterion,
    };
    let raw = PumpMaps::generate(&units, spec, losses);
    let p_lo = file.maps.min_pressure_pa;
    let average = phase3::average_efficiency(&raw, p_lo);
    let mut maps = raw.clone();
    let replaced = phase3::remove_isolated(
        &mut maps,
        &units,
        losses,
        file.post_processing.isolated_efficiency_tolerance,
    );
    let peaks = phase3::peaks(&maps, p_lo);
    let in_band: Vec<usize> = (0..raw.pressures_pa.len())
        .filter(|&i| raw.pressures_pa[i] >= p_lo - 1e-6)
        .collect();
    let served: usize = in_band
        .iter()
        .map(|&i| raw.feasible[i].iter().filter(|&&f| f).count())
        .sum();
    let band_cells = in_band.len() * raw.flows_m3_s.len();
    let result = CandidateResult {
        units: c.units,
        pattern: c.pattern.name(),
        optimised_displacements_cm3: phase1
            .as_ref()
            .map(|p| p.displacements_m3_rev.iter().map(|&d| cm3(d)).collect()),
        calculated_speeds_rpm: phase1.as_ref().map(|p| {
            [
                p.calculated_min_speed_rad_s / vsdeha::RPM,
                p.calculated_max_speed_rad_s / vsdeha::RPM,
            ]
        }),
        objective: phase1.as_ref().map(|p| p.objective),
        database_units: chosen.iter().map(|u| u.name.clone()).collect(),
        database_displacements_cm3: chosen
            .iter()
            .map(|u| cm3(u.curve.displacement_m3_rev))
            .collect(),
        feasible: phase1
            .as_ref()
            .is_none_or(|p| p.failed_constraint.is_none()),
        failed_constraint: phase1.as_ref().and_then(|p| p.failed_constraint.clone()),
        served_fraction: served as f64 / band_cells.max(1) as f64,
        data_cover_max_pressure: chosen.iter().all(|u| {
            u.curve.pressure_knots_pa.last().copied().unwrap_or(0.0) >= r.max_pressure_pa - 1.0
        }),
        average_efficiency: average,
        average_efficiency_after_post_processing: phase3::average_efficiency(&maps, p_lo),
        isolated_cells_replaced: replaced,
        max_torque_nm: peaks.max_torque_nm,
        speed_at_max_torque_rpm: peaks.speed_at_max_torque_rad_s / vsdeha::RPM,
        max_power_w: peaks.max_power_w,
        rank: 0,
        thesis_tables: tables.map(|t| check_tables(&maps, t)),
        dir: String::new(),
    };
    Ok(Evaluated {
        result,
        units: chosen,
        raw,
        maps,
    })
}

/// Every candidate of a requirements file through Phases 1–3, ranked (no files written).
pub fn design_all(
    file: &DesignFile,
    db: &[DatabaseUnit],
    losses: Option<&LossTables>,
) -> Result<Vec<Evaluated>, String> {
    let mut all = file
        .candidates
        .iter()
        .map(|c| evaluate(file, c, db, losses, None))
        .collect::<Result<Vec<_>, _>>()?;
    let mut results: Vec<CandidateResult> = all.iter().map(|e| e.result.clone()).collect();
    rank(&mut results);
    for (e, r) in all.iter_mut().zip(results) {
        e.result.rank = r.rank;
    }
    Ok(all)
}

/// The best-ranked candidate that meets every Phase 1 constraint.
pub fn best_feasible(all: &[Evaluated]) -> Option<&Evaluated> {
    all.iter()
        .filter(|e| e.result.feasible)
        .min_by_key(|e| e.result.rank)
}

/// A candidate's maps (CSV) and heat-maps into `dir`.
fn write_outputs(dir: &Path, c: &Candidate, e: &Evaluated) -> Result<(), String> {
    let labels: Vec<String> = e
        .units
        .iter()
        .map(|u| format!("{}", cm3(u.curve.displacement_m3_rev)))
        .collect();
    let comment = format!(
        "vsdeha design-dhp: {} × {}, units {:?}",
        c.units,
        c.pattern.name(),
        e.result.database_units
    );
    e.raw
        .write_csv(
            &dir.join("maps-phase2"),
            &format!("{comment}, Phase 2 as generated"),
        )
        .map_err(|e| e.to_string())?;
    e.maps
        .write_csv(
            &dir.join("maps"),
            &format!("{comment}, isolated combinations removed"),
        )
        .map_err(|e| e.to_string())?;
    let title = format!(
        "{} × {}: {} cm³/rev",
        c.units,
        c.pattern.name(),
        labels.join(" / ")
    );
    heatmap::selection(
        &dir.join("selection-phase2"),
        &format!("{title}, Phase 2"),
        &e.raw,
        &labels,
    )?;
    heatmap::selection(&dir.join("selection"), &title, &e.maps, &labels)?;
    heatmap::efficiency(&dir.join("efficiency"), &title, &e.maps)
}

/// Table B1's ranking: by average overall efficiency, best first.
pub(super) fn rank(results: &mut [CandidateResult]) {
    let mut order: Vec<usize> = (0..results.len()).collect();
    order.sort_by(|&a, &b| {
        results[b]
            .average_efficiency
            .total_cmp(&results[a].average_efficiency)
    });
    for (r, k) in order.into_iter().enumerate() {
        results[k].rank = r + 1;
    }
}

fn check_tables(maps: &PumpMaps, t: &BenchTables) -> TableCheck {
    let (mut n, mut within, mut sum) = (0usize, 0usize, 0.0);
    for (i, p_bar) in t.efficiency.pressures_bar.iter().enumerate() {
        for (j, q_lpm) in t.efficiency.flows_lpm.iter().enumerate() {
            if *q_lpm <= 0.0 {
                continue;
            }
            let (a, b) = maps.cell(p_bar * vsdeha::BAR, q_lpm * vsdeha::LPM);
            let d = (maps.efficiency[a][b] - t.efficiency.values[i][j]).abs();
            n += 1;
            sum += d;
            if d <= 0.05 {
                within += 1;
            }
        }
    }
    TableCheck {
        table_6_3_and_6_4: compare_with_thesis(maps, t),
        table_6_5_within_0_05_fraction: within as f64 / n.max(1) as f64,
        table_6_5_mean_abs_difference: sum / n.max(1) as f64,
    }
}
