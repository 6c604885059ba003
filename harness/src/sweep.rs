//! `vsdeha roll-turn --sweep`: the SHA's energy is decided by its null leakage and its supply
//! pressure, which no thesis number fixes, so the comparison is repeated over a grid of both.
//! At each supply the piston is resized by the §5.2 rule (`resources/sizing/elevon.toml`): a
//! designer at 35 MPa would not keep the 21 MPa piston. Every other actuator flown in the same
//! command is held against each SHA variant: the energy saving SHA ÷ actuator on LOE, both
//! levels.

use crate::actuator_run::{resolve, run_one, ActuatorSpec, RunSummary};
use crate::sizing::ElevonDuty;
use aircraft::scenario::RollTurn;
use aircraft::AircraftData;
use indicatif::ProgressBar;
use rayon::prelude::*;
use serde::Serialize;
use std::io::Write;
use std::path::Path;

/// One SHA variant and what it gives.
#[derive(Debug, Clone, Serialize)]
pub struct SweepRow {
    pub supply_pressure_mpa: f64,
    pub null_leakage_lpm: f64,
    pub piston_area_m2: f64,
    pub sha_loe_hydraulic_input_j: Option<f64>,
    pub sha_loe_electrical_j: Option<f64>,
    pub sha_loe_response_time_s: Option<f64>,
    pub max_bank_deg: f64,
    pub altitude_dev_m: f64,
    /// per other actuator: LOE saving SHA ÷ actuator, hydraulic input
    pub saving_hydraulic: std::collections::BTreeMap<String, Option<f64>>,
    /// per other actuator: LOE saving SHA ÷ actuator, electrical
    pub saving_electrical: std::collections::BTreeMap<String, Option<f64>>,
}

fn saving(sha: Option<f64>, other: Option<f64>) -> Option<f64> {
    match (sha, other) {
        (Some(a), Some(b)) if b.abs() > 0.0 => Some(a / b),
        _ => None,
    }
}

/// The sweep's ranges: null leakage in [0, 6] L/min (a Moog 77x-class valve's null leakage is
/// a fraction of a L/min), supply in (2, 50] MPa (the SHA FMU's declared range). Checked before
/// anything is flown.
pub fn check_ranges(supplies_mpa: &[f64], leakages_lpm: &[f64]) -> Result<(), String> {
    for &l in leakages_lpm {
        if !(l.is_finite() && (0.0..=6.0).contains(&l)) {
            return Err(format!("--sweep-leakage-lpm {l}: must lie in [0, 6] L/min"));
        }
    }
    for &p in supplies_mpa {
        if !(p.is_finite() && p > 2.0 && p <= 50.0) {
            return Err(format!("--sweep-supply-mpa {p}: must lie in (2, 50] MPa"));
        }
    }
    Ok(())
}

/// One SHA of the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Variant {
    pub name: String,
    pub supply_pressure_mpa: f64,
    pub null_leakage_lpm: f64,
    /// the piston §5.2 sizes for this supply, m²
    pub piston_area_m2: f64,
}

/// The sweep's grid: every supply (outer) with every leakage (inner), each SHA's piston resized
/// for its supply by the duty.
pub fn grid(duty: &ElevonDuty, supplies_mpa: &[f64], leakages_lpm: &[f64]) -> Vec<Variant> {
    supplies_mpa
        .iter()
        .flat_map(|&p| {
            leakages_lpm.iter().map(move |&l| Variant {
                name: format!("sha_{p}MPa_{l}Lpm"),
                supply_pressure_mpa: p,
                null_leakage_lpm: l,
                piston_area_m2: duty.sha_piston_area_m2(p * 1e6),
            })
        })
        .collect()
}

/// Flies every SHA variant, writes `sweep.csv` into the output directory and prints the table.
pub fn run(
    resources: &Path,
    out: &Path,
    supplies_mpa: &[f64],
    leakages_lpm: &[f64],
    data: &AircraftData,
    scenario: &RollTurn,
    others: &[RunSummary],
) -> Result<Vec<SweepRow>, String> {
    let duty_path = resources.join("sizing/elevon.toml");
    let duty = ElevonDuty::load(&duty_path).map_err(|e| e.to_string())?;
    check_ranges(supplies_mpa, leakages_lpm)?;
    let sha = resolve("sha", resources, &out.join("fmu"))?;
    let specs: Vec<_> = grid(&duty, supplies_mpa, leakages_lpm)
        .into_iter()
        .map(|v| {
            let spec = ActuatorSpec {
                name: v.name,
                path: sha.path.clone(),
                parameters: vec![
                    ("supply_pressure".into(), v.supply_pressure_mpa * 1e6),
                    ("null_leakage".into(), v.null_leakage_lpm * vsdeha::LPM),
                    ("piston_area".into(), v.piston_area_m2),
                ],
            };
            (
                v.supply_pressure_mpa,
                v.null_leakage_lpm,
                v.piston_area_m2,
                spec,
            )
        })
        .collect();
    let bar = ProgressBar::new(specs.len() as u64);
    let results: Vec<Result<SweepRow, String>> = specs
        .par_iter()
        .map(|(p, l, area, spec)| {
            let hidden = ProgressBar::hidden();
            let (summary, _) = run_one(spec, data, scenario, &hidden)
                .map_err(|e| format!("{}: {e}", spec.name))?;
            bar.inc(1);
            let loe = &summary.surfaces["LOE"];
            let mut row = SweepRow {
                supply_pressure_mpa: *p,
                null_leakage_lpm: *l,
                piston_area_m2: *area,
                sha_loe_hydraulic_input_j: loe.energy_hydraulic_input_j,
                sha_loe_electrical_j: loe.energy_electrical_j,
                sha_loe_response_time_s: loe.response_time_s,
                max_bank_deg: summary.max_bank_deg,
                altitude_dev_m: summary.altitude_dev_m,
                saving_hydraulic: Default::default(),
                saving_electrical: Default::default(),
            };
            // ADMIRE's ideal actuator has no hydraulics to compare
            for o in others
                .iter()
                .filter(|o| o.actuator != "sha" && o.actuator != "ideal")
            {
                let s = &o.surfaces["LOE"];
                row.saving_hydraulic.insert(
                    o.actuator.clone(),
                    saving(loe.energy_hydraulic_input_j, s.energy_hydraulic_input_j),
                );
                row.saving_electrical.insert(
                    o.actuator.clone(),
                    saving(loe.energy_electrical_j, s.energy_electrical_j),
                );
            }
            Ok(row)
        })
        .collect();
    bar.finish_and_clear();
    let rows = results.into_iter().collect::<Result<Vec<_>, _>>()?;
    write_csv(&out.join("sweep.csv"), &rows).map_err(|e| format!("sweep.csv: {e}"))?;
    Ok(rows)
}

fn write_csv(path: &Path, rows: &[SweepRow]) -> std::io::Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    let names: Vec<&String> = rows
        .first()
        .map(|r| r.saving_hydraulic.keys().collect())
        .unwrap_or_default();
    let mut header = vec![
        "supply_pressure_mpa".to_string(),
        "null_leakage_lpm".into(),
        "piston_area_m2".into(),
        "sha_loe_hydraulic_input_j".into(),
        "sha_loe_electrical_j".into(),
        "max_bank_deg".into(),
        "altitude_dev_m".into(),
    ];
    for n in &names {
        header.push(format!("saving_hydraulic_{n}"));
        header.push(format!("saving_electrical_{n}"));
    }
    writeln!(f, "{}", header.join(","))?;
    let opt = |v: Option<f64>| v.map(|x| x.to_string()).unwrap_or_default();
    for r in rows {
        write!(
            f,
            "{},{},{},{},{},{},{}",
            r.supply_pressure_mpa,
            r.null_leakage_lpm,
            r.piston_area_m2,
            opt(r.sha_loe_hydraulic_input_j),
            opt(r.sha_loe_electrical_j),
            r.max_bank_deg,
            r.altitude_dev_m
        )?;
        for n in &names {
            write!(
                f,
                ",{},{}",
                opt(r.saving_hydraulic[*n]),
                opt(r.saving_electrical[*n])
            )?;
        }
        writeln!(f)?;
    }
    f.flush()
}

/// The sweep as a table: the LOE saving of every other actuator against each SHA variant.
pub fn print(rows: &[SweepRow]) {
    let Some(first) = rows.first() else { return };
    let names: Vec<&String> = first.saving_hydraulic.keys().collect();
    print!(
        "\nSHA sweep, LOE energy saving SHA ÷ actuator (hydraulic input):\n{:>7} {:>8} {:>10} {:>9}",
        "supply", "leakage", "area m²", "SHA J"
    );
    for n in &names {
        print!(" {n:>8}");
    }
    println!();
    for r in rows {
        print!(
            "{:>4} MPa {:>4} L/min {:>10.3e} {:>9.0}",
            r.supply_pressure_mpa,
            r.null_leakage_lpm,
            r.piston_area_m2,
            r.sha_loe_hydraulic_input_j.unwrap_or(f64::NAN)
        );
        for n in &names {
            match r.saving_hydraulic[*n] {
                Some(v) => print!(" {v:>8.1}"),
                None => print!(" {:>8}", "—"),
            }
        }
        println!();
    }
}
