//! `vsdeha design-dhp`: the digital hydraulic pump design method of thesis Ch. 4 — Phase 1
//! (displacements by optimisation), Phase 2 (database units, combination maps), Phase 3
//! (average efficiency, ranking, motor peaks, isolated combinations) — with the map generator
//! the FMUs' maps come from (`vsdeha::pump::maps`).

pub mod candidate;
pub mod database;
pub mod gear_loss_model;
pub mod heatmap;
pub mod phase1;
pub mod phase3;
mod report;
pub mod requirements;

pub use candidate::{
    best_feasible, design_all, drive_losses, evaluate, evaluate_candidate, load_databases,
    CandidateResult, Evaluated, TableCheck,
};

use crate::pumps::thesis_tables::BenchTables;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use requirements::{Candidate, DesignFile};
use serde::Serialize;
use std::path::{Path, PathBuf};
use vsdeha::pump::maps::Criterion;

#[derive(Args)]
pub struct DesignArgs {
    /// requirements file (resources/design/*.toml)
    #[arg(long)]
    requirements: PathBuf,
    /// pump database: a directory of unit files (`resources/pumps/database/<set>`); give it
    /// more than once to draw from several
    #[arg(long, required = true)]
    database: Vec<PathBuf>,
    /// output directory
    #[arg(long, default_value = "out/design")]
    out: PathBuf,
}

#[derive(Serialize)]
struct Summary<'a> {
    description: &'a str,
    database: String,
    criterion: Criterion,
    wall_clock_s: f64,
    candidates: Vec<CandidateResult>,
}

pub(crate) fn cm3(v: f64) -> f64 {
    (v * 1.0e6 * 1.0e4).round() / 1.0e4
}

fn slug(k: usize, c: &Candidate) -> String {
    format!(
        "{}-{}-units-{}",
        k + 1,
        c.units,
        c.pattern.name().replace(' ', "-")
    )
}

pub fn run(resources: &Path, a: DesignArgs) -> Result<(), String> {
    let started = std::time::Instant::now();
    let file = DesignFile::load(&a.requirements).map_err(|e| e.to_string())?;
    let db = load_databases(&a.database)?;
    let losses = drive_losses(&file, resources)?;
    let tables = if file.compare_with_thesis_tables_6_3_to_6_5 {
        Some(BenchTables::load(resources).map_err(|e| e.to_string())?)
    } else {
        None
    };
    std::fs::create_dir_all(&a.out).map_err(|e| format!("{}: {e}", a.out.display()))?;
    let bar = ProgressBar::new(file.candidates.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} candidates {msg}")
            .map_err(|e| e.to_string())?,
    );
    let mut results = Vec::new();
    for (k, c) in file.candidates.iter().enumerate() {
        bar.set_message(format!("{} × {}", c.units, c.pattern.name()));
        let dir = a.out.join(slug(k, c));
        results.push(evaluate_candidate(
            &file,
            c,
            &db,
            losses.as_ref(),
            tables.as_ref(),
            &dir,
        )?);
        bar.inc(1);
    }
    bar.finish_and_clear();
    candidate::rank(&mut results);
    report::write_ranking(&a.out.join("ranking.csv"), &results)?;
    let summary = Summary {
        description: &file.description,
        database: a
            .database
            .iter()
            .map(|d| d.display().to_string())
            .collect::<Vec<_>>()
            .join(", "),
        criterion: file.maps.criterion,
        wall_clock_s: started.elapsed().as_secs_f64(),
        candidates: results.clone(),
    };
    let json = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    std::fs::write(a.out.join("summary.json"), json).map_err(|e| e.to_string())?;
    report::print_table(&results);
    println!(
        "wrote {}/ranking.csv, summary.json and per candidate its maps (CSV) and heat-maps (PNG, SVG) in {:.1} s",
        a.out.display(),
        summary.wall_clock_s
    );
    Ok(())
}
