//! `vsdeha sweep --plan FILE`: a grid of missions × actuator parameters × turbulence draws,
//! every case one mission flown with one actuator variant on the four elevons, gathered into
//! one table (`results.csv`, `results.json`) and one chart.
//!
//! The cases run on this machine's cores (`--engine local`), or on a Dask cluster
//! (`--engine dask`): a local one of `--workers` processes, or the cluster whose scheduler
//! `--scheduler` names. Dask because it is pure Python from PyPI (installed into `.venv` by
//! `scripts/python-env.sh`, which the tests' command runs), its `LocalCluster` is the same
//! engine on one machine as on many, and one client reaches a cluster however it was started:
//! `dask scheduler` and `dask worker` over SSH, or as Slurm, PBS or Kubernetes jobs through
//! dask-jobqueue. Ray runs its own cluster services and a large wheel, a Slurm array needs
//! slurmctld and munge: neither can be set up by the README's commands. On Dask each case is
//! this same program (`vsdeha sweep-case`) run by a worker on the expanded plan, so a case gives
//! the same numbers whichever engine runs it; a cluster's workers must see the repository's
//! files at the same paths (a shared file system, as on a Slurm cluster).

use crate::actuator_run::{resolve, ActuatorSpec};
use crate::mission::{fly, Run, Totals};
use crate::plots::{bar_chart, BarGroup};
use aircraft::mission::Mission;
use aircraft::AircraftData;
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Engine {
    /// this machine's cores, one case a core
    Local,
    /// a Dask cluster: a local one of --workers processes, or --scheduler's
    Dask,
}

#[derive(Args)]
pub struct SweepArgs {
    /// the plan: missions, actuators and their parameter grids, turbulence draws
    #[arg(long)]
    pub plan: PathBuf,
    /// output directory
    #[arg(long, default_value = "out/sweep")]
    pub out: PathBuf,
    /// where the cases run
    #[arg(long, value_enum, default_value_t = Engine::Local)]
    pub engine: Engine,
    /// with --engine dask: the address of a running Dask scheduler (tcp://host:8786); without
    /// it a local cluster is started
    #[arg(long)]
    pub scheduler: Option<String>,
    /// with --engine dask and no --scheduler: the local cluster's worker processes (default:
    /// the machine's cores)
    #[arg(long)]
    pub workers: Option<usize>,
}

/// The plan file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanFile {
    pub description: String,
    /// mission files, relative to the resources directory
    pub missions: Vec<String>,
    /// each case's turbulent segments draw from their own seeds plus one of these (0: the
    /// mission as written)
    #[serde(default = "as_written")]
    pub turbulence_seed_offsets: Vec<u64>,
    /// keep every case's timeseries (by default only the table is kept)
    #[serde(default)]
    pub keep_timeseries: bool,
    #[serde(rename = "actuator")]
    pub actuators: Vec<PlanActuator>,
}

fn as_written() -> Vec<u64> {
    vec![0]
}

/// An actuator and its grid: every combination of its parameters' values (FMU parameter names,
/// SI units, set as the FMU declares them).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanActuator {
    /// an FMU this project packages, or an FMU file
    pub name: String,
    #[serde(default)]
    pub parameters: BTreeMap<String, Vec<f64>>,
}

/// One case of the grid, as a worker runs it.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Case {
    pub index: usize,
    /// as the plan names it
    pub mission: String,
    pub mission_path: PathBuf,
    pub actuator: String,
    pub fmu: PathBuf,
    pub parameters: Vec<(String, f64)>,
    pub seed_offset: u64,
    /// where its timeseries is written
    pub out: PathBuf,
}

/// The expanded plan: what `vsdeha sweep-case` reads.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Cases {
    pub plan: PathBuf,
    pub resources: PathBuf,
    pub keep_timeseries: bool,
    pub cases: Vec<Case>,
}

/// One case's line of the table.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Row {
    pub case: usize,
    pub mission: String,
    pub actuator: String,
    pub seed_offset: u64,
    pub parameters: BTreeMap<String, f64>,
    pub completed: bool,
    pub error: Option<String>,
    pub flown_s: f64,
    #[serde(flatten)]
    pub totals: Totals,
}

/// Every combination of `parameters`' values, the last name varying fastest.
fn combinations(parameters: &BTreeMap<String, Vec<f64>>) -> Vec<Vec<(String, f64)>> {
    parameters.iter().fold(vec![vec![]], |acc, (name, values)| {
        acc.iter()
            .flat_map(|c| {
                values.iter().map(move |&v| {
                    let mut c = c.clone();
                    c.push((name.clone(), v));
                    c
                })
            })
            .collect()
    })
}

/// Reads the plan, packages its actuators into `out/fmu`, and expands the grid: missions
/// (outer), then actuators, their parameter combinations, then the seed offsets. Every variant
/// is instantiated once before anything is flown, so a parameter the FMU lacks or refuses is
/// named now, with the plan's line.
pub fn expand(plan: &Path, resources: &Path, out: &Path) -> Result<Cases, String> {
    let text = std::fs::read_to_string(plan).map_err(|e| format!("{}: {e}", plan.display()))?;
    let origin = plan.display().to_string();
    let file: PlanFile = aircraft::toml_file::parse(&text, &origin)?;
    let line_of = |needle: &str| {
        text.lines()
            .position(|l| l.contains(needle))
            .map_or(0, |i| i + 1)
    };
    if file.missions.is_empty() || file.actuators.is_empty() {
        return Err(format!(
            "{origin}: a plan needs at least one mission and one [[actuator]]"
        ));
    }
    if file.turbulence_seed_offsets.is_empty() {
        return Err(format!(
            "{origin}: line {}: field 'turbulence_seed_offsets' is empty (leave it out for the missions as written)",
            line_of("turbulence_seed_offsets")
        ));
    }
    let mut missions = Vec::new();
    for m in &file.missions {
        let path = resources.join(m);
        let loaded = Mission::load(&path, resources)
            .map_err(|e| format!("{origin}: line {}: mission '{m}': {e}", line_of(m)))?;
        missions.push((m.clone(), path, loaded));
    }
    let fmu_dir = out.join("fmu");
    let mut variants: Vec<(ActuatorSpec, Vec<(String, f64)>)> = Vec::new();
    for a in &file.actuators {
        let at = line_of(&format!("\"{}\"", a.name));
        let spec = resolve(&a.name, resources, &fmu_dir)
            .map_err(|e| format!("{origin}: line {at}: {e}"))?;
        for (name, values) in &a.parameters {
            if values.is_empty() || values.iter().any(|v| !v.is_finite()) {
                return Err(format!(
                    "{origin}: line {}: actuator '{}': parameter '{name}' needs finite values",
                    line_of(name),
                    a.name
                ));
            }
        }
        for parameters in combinations(&a.parameters) {
            // the FMU's own checks: the name, its type, its range
            crate::fmu_elevons::FmuElevons::new(
                &spec.path,
                &parameters,
                [1.0; 4],
                [0.0; 4],
                [0.0; 4],
                1e-3,
                0.0,
                1,
            )
            .map_err(|e| format!("{origin}: line {at}: actuator '{}': {e}", a.name))?;
            variants.push((spec.clone(), parameters));
        }
    }
    let mut cases = Vec::new();
    for (mission, path, _) in &missions {
        for (spec, parameters) in &variants {
            for &seed_offset in &file.turbulence_seed_offsets {
                let index = cases.len();
                cases.push(Case {
                    index,
                    mission: mission.clone(),
                    mission_path: path.clone(),
                    actuator: spec.name().to_string(),
                    fmu: spec.path.clone(),
                    parameters: parameters.clone(),
                    seed_offset,
                    out: out.join("cases").join(index.to_string()),
                });
            }
        }
    }
    Ok(Cases {
        plan: plan.to_path_buf(),
        resources: resources.to_path_buf(),
        keep_timeseries: file.keep_timeseries,
        cases,
    })
}

/// Flies one case; a flight that ends early is a row with its error, a case that cannot be
/// flown at all an error.
pub fn run_case(cases: &Cases, index: usize) -> Result<Row, String> {
    let case = cases.cases.get(index).ok_or_else(|| {
        format!(
            "case {index}: the plan has {} cases (0–{})",
            cases.cases.len(),
            cases.cases.len().saturating_sub(1)
        )
    })?;
    let mission =
        Mission::load(&case.mission_path, &cases.resources)?.with_seed_offset(case.seed_offset);
    let data = AircraftData::load(&cases.resources.join(&mission.file.aircraft))?;
    let spec = ActuatorSpec {
        name: case.actuator.clone(),
        path: case.fmu.clone(),
        parameters: case.parameters.clone(),
    };
    let run: Run = fly(&spec, &mission, &data, &case.out, 1, &ProgressBar::hidden())?;
    if !cases.keep_timeseries {
        let _ = std::fs::remove_dir_all(&case.out);
        // the last case out leaves no empty folder behind
        if let Some(parent) = case.out.parent() {
            let _ = std::fs::remove_dir(parent);
        }
    }
    Ok(Row {
        case: case.index,
        mission: case.mission.clone(),
        actuator: case.actuator.clone(),
        seed_offset: case.seed_offset,
        parameters: case.parameters.iter().cloned().collect(),
        completed: run.completed,
        error: run.error.clone(),
        flown_s: run.flown_s,
        totals: Totals::of(&run),
    })
}

/// The table: one line a case, a column a swept parameter (empty where the case's actuator
/// has none of that name), the four elevons' figures in SI units.
pub fn csv(rows: &[Row]) -> String {
    let names: BTreeSet<&str> = rows
        .iter()
        .flat_map(|r| r.parameters.keys().map(|k| k.as_str()))
        .collect();
    let mut s = String::from("case,mission,actuator,turbulence_seed_offset");
    for n in &names {
        let _ = write!(s, ",{n}");
    }
    s.push_str(",completed,flown_s,energy_engine_shaft_j,energy_electrical_j,energy_hydraulic_input_j,standby_engine_shaft_w,motion_engine_shaft_j,heat_j,peak_power_w,error\n");
    let o = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
    for r in rows {
        let _ = write!(
            s,
            "{},{},{},{}",
            r.case, r.mission, r.actuator, r.seed_offset
        );
        for n in &names {
            let _ = write!(s, ",{}", o(r.parameters.get(*n).copied()));
        }
        let t = &r.totals;
        let _ = writeln!(
            s,
            ",{},{},{},{},{},{},{},{},{},{}",
            r.completed,
            r.flown_s,
            o(t.energy_engine_shaft_j),
            o(t.energy_electrical_j),
            o(t.energy_hydraulic_input_j),
            o(t.standby_engine_shaft_w),
            o(t.motion_engine_shaft_j),
            o(t.heat_j),
            o(t.peak_power_w),
            // one field: quoted, inner quotes doubled
            r.error
                .as_deref()
                .map_or(String::new(), |e| format!("\"{}\"", e.replace('"', "\"\"")))
        );
    }
    s
}

/// The Python the Dask engine runs: `VSDEHA_PYTHON`, else the repository's `.venv`.
fn python(repo: &Path) -> PathBuf {
    std::env::var_os("VSDEHA_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo.join(".venv/bin/python"))
}

/// Runs every case on Dask through `scripts/sweep_dask.py`; the rows in case order.
fn on_dask(
    a: &SweepArgs,
    cases_file: &Path,
    repo: &Path,
    count: usize,
) -> Result<Vec<Row>, String> {
    let script = repo.join("scripts/sweep_dask.py");
    if !script.is_file() {
        return Err(format!("{}: the Dask driver is missing", script.display()));
    }
    let py = python(repo);
    let setup = "bash scripts/python-env.sh (the tests' command, bash .ci/run, runs it too)";
    let has_dask = std::process::Command::new(&py)
        .args(["-c", "import distributed"])
        .output()
        .map_err(|e| {
            format!(
                "{}: {e}: install the Python environment: {setup}",
                py.display()
            )
        })?;
    if !has_dask.status.success() {
        return Err(format!(
            "{}: Dask distributed is not installed there: {setup}",
            py.display()
        ));
    }
    let exe = std::env::current_exe().map_err(|e| format!("this program's path: {e}"))?;
    let rows_file = a.out.join("rows.json");
    let mut cmd = std::process::Command::new(&py);
    cmd.arg(&script)
        .arg("--vsdeha")
        .arg(&exe)
        .arg("--cases")
        .arg(cases_file)
        .arg("--count")
        .arg(count.to_string())
        .arg("--rows")
        .arg(&rows_file);
    match (&a.scheduler, a.workers) {
        (Some(s), _) => {
            cmd.arg("--scheduler").arg(s);
        }
        (None, w) => {
            let w =
                w.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
            cmd.arg("--workers").arg(w.to_string());
        }
    }
    let status = cmd.status().map_err(|e| format!("{}: {e}", py.display()))?;
    if !status.success() {
        return Err(format!(
            "the Dask driver {} failed ({status})",
            script.display()
        ));
    }
    let text =
        std::fs::read_to_string(&rows_file).map_err(|e| format!("{}: {e}", rows_file.display()))?;
    let replies: Vec<Result<Row, String>> = serde_json::from_str::<Vec<serde_json::Value>>(&text)
        .map_err(|e| format!("{}: {e}", rows_file.display()))?
        .into_iter()
        .map(|v| match v.get("failed") {
            Some(e) => Err(e.as_str().unwrap_or("a case failed").to_string()),
            None => serde_json::from_value(v).map_err(|e| e.to_string()),
        })
        .collect();
    replies.into_iter().collect()
}

pub fn run(resources: &Path, a: SweepArgs) -> Result<Vec<Row>, String> {
    if a.engine == Engine::Local && (a.scheduler.is_some() || a.workers.is_some()) {
        return Err("--scheduler and --workers are for --engine dask".into());
    }
    if a.workers == Some(0) {
        return Err("--workers 0: a cluster needs at least one worker".into());
    }
    std::fs::create_dir_all(&a.out).map_err(|e| format!("{}: {e}", a.out.display()))?;
    // absolute paths: a worker process may start elsewhere
    let absolute = |p: &Path| std::path::absolute(p).map_err(|e| format!("{}: {e}", p.display()));
    let (resources, out, plan) = (absolute(resources)?, absolute(&a.out)?, absolute(&a.plan)?);
    let cases = expand(&plan, &resources, &out)?;
    let cases_file = out.join("cases.json");
    std::fs::write(
        &cases_file,
        serde_json::to_string_pretty(&cases).map_err(|e| e.to_string())?,
    )
    .map_err(|e| format!("{}: {e}", cases_file.display()))?;
    let n = cases.cases.len();
    eprintln!(
        "sweep: {n} cases ({}), on {}",
        plan.display(),
        match (a.engine, &a.scheduler) {
            (Engine::Local, _) => "this machine's cores".to_string(),
            (Engine::Dask, Some(s)) => format!("the Dask cluster at {s}"),
            (Engine::Dask, None) => "a local Dask cluster".to_string(),
        }
    );
    let started = std::time::Instant::now();
    let rows = match a.engine {
        Engine::Local => {
            let bar = ProgressBar::new(n as u64);
            bar.set_style(
                ProgressStyle::with_template("sweep [{bar:30}] {pos}/{len} cases, ETA {eta}")
                    .unwrap_or_else(|_| ProgressStyle::default_bar())
                    .progress_chars("=> "),
            );
            let rows = (0..n)
                .into_par_iter()
                .map(|k| {
                    let r = run_case(&cases, k);
                    bar.inc(1);
                    r
                })
                .collect::<Result<Vec<Row>, String>>()?;
            bar.finish_and_clear();
            rows
        }
        Engine::Dask => {
            let repo = resources.parent().unwrap_or(Path::new("."));
            on_dask(&a, &cases_file, repo, n)?
        }
    };
    let wall = started.elapsed().as_secs_f64();
    if rows.iter().enumerate().any(|(k, r)| r.case != k) || rows.len() != n {
        return Err(format!(
            "the engine returned {} rows for {n} cases, or out of order",
            rows.len()
        ));
    }
    let write = |name: &str, text: String| {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))
    };
    write("results.csv", csv(&rows))?;
    write(
        "results.json",
        serde_json::to_string_pretty(&serde_json::json!({
            "plan": plan,
            "cases": n,
            "rows": rows,
        }))
        .map_err(|e| e.to_string())?,
    )?;
    if let Err(e) = chart(&out, &rows) {
        eprintln!("warning: no sweep chart: {e}");
    }
    print!("{}", markdown(&rows));
    println!(
        "\n{n} cases in {wall:.0} s of wall time; wrote {}/results.csv, results.json, energy.png/svg",
        out.display()
    );
    Ok(rows)
}

/// A case's draw: its mission's name and the seed offset.
fn draw(r: &Row) -> String {
    let name = Path::new(&r.mission)
        .file_stem()
        .map_or(r.mission.clone(), |s| s.to_string_lossy().into_owned());
    format!("{name}, seeds +{}", r.seed_offset)
}

/// A case's variant: its actuator and parameter values.
fn variant(r: &Row) -> String {
    let mut s = r.actuator.clone();
    for (n, v) in &r.parameters {
        let _ = write!(s, " {n}={v}");
    }
    s
}

fn markdown(rows: &[Row]) -> String {
    let mut md = String::from(
        "| case | mission | seed offset | actuator and parameters | engine shaft kJ | standby W | motion kJ | completed |\n|---|---|---|---|---|---|---|---|\n",
    );
    let kj = |v: Option<f64>| v.map_or("—".to_string(), |v| format!("{:.1}", v / 1e3));
    for r in rows {
        let t = &r.totals;
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {} |",
            r.case,
            r.mission,
            r.seed_offset,
            variant(r),
            kj(t.energy_engine_shaft_j.or(t.energy_electrical_j)),
            t.standby_engine_shaft_w
                .map_or("—".to_string(), |w| format!("{w:.0}")),
            kj(t.motion_engine_shaft_j),
            if r.completed { "yes" } else { "no" }
        );
    }
    md
}

/// Each variant's energy at the engine shaft (the electrical where it reports none), one bar a
/// mission and seed offset, logarithmic: how much a parameter moves it beside the others.
fn chart(out: &Path, rows: &[Row]) -> Result<(), String> {
    let mut variants: Vec<String> = Vec::new();
    let mut draws: Vec<String> = Vec::new();
    for r in rows {
        let (v, d) = (variant(r), draw(r));
        if !variants.contains(&v) {
            variants.push(v);
        }
        if !draws.contains(&d) {
            draws.push(d);
        }
    }
    let labels: Vec<String> = (1..=variants.len()).map(|k| format!("v{k}")).collect();
    let groups: Vec<BarGroup> = variants
        .iter()
        .zip(&labels)
        .map(|(v, label)| BarGroup {
            name: label,
            values: draws
                .iter()
                .map(|d| {
                    rows.iter()
                        .find(|r| {
                            &variant(r) == v && &format!("{} +{}", r.mission, r.seed_offset) == d
                        })
                        .and_then(|r| {
                            r.totals
                                .energy_engine_shaft_j
                                .or(r.totals.energy_electrical_j)
                        })
                        .map_or(f64::NAN, |e| e / 1e3)
                })
                .collect(),
        })
        .collect();
    let names: Vec<&str> = draws.iter().map(|d| d.as_str()).collect();
    let key: Vec<String> = variants
        .iter()
        .zip(&labels)
        .map(|(v, l)| format!("{l} {v}"))
        .collect();
    std::fs::write(out.join("variants.txt"), key.join("\n") + "\n")
        .map_err(|e| format!("{}: {e}", out.display()))?;
    bar_chart(
        &out.join("energy"),
        "the four elevons' energy at the engine shaft, each variant (variants.txt)",
        "energy [kJ]",
        &names,
        &groups,
    )
}

#[derive(Args)]
pub struct CaseArgs {
    /// the expanded plan (cases.json, written by vsdeha sweep)
    #[arg(long)]
    pub cases: PathBuf,
    /// which case
    #[arg(long)]
    pub case: usize,
}

/// `vsdeha sweep-case`: one case of an expanded plan, its row printed as JSON (what a Dask
/// worker runs).
pub fn run_one(a: CaseArgs) -> Result<(), String> {
    let text =
        std::fs::read_to_string(&a.cases).map_err(|e| format!("{}: {e}", a.cases.display()))?;
    let cases: Cases =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", a.cases.display()))?;
    let row = run_case(&cases, a.case)?;
    println!(
        "{}",
        serde_json::to_string(&row).map_err(|e| e.to_string())?
    );
    Ok(())
}
