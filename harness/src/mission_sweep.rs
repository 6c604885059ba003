//! `vsdeha sweep --plan FILE`: a grid of missions × actuator parameters × turbulence draws,
//! every case one mission flown with one actuator variant on the four elevons, gathered into
//! one table (`results.csv`, `results.json`) and one chart.
//!
//! The cases run on this machine's cores (`--engine local`), or on a Dask cluster
//! (`--engine dask`, the book says why Dask): a local one of `--workers` processes, or the
//! cluster whose scheduler `--scheduler` names. On Dask each case is this same program
//! (`vsdeha sweep-case`) run by a worker on the expanded plan, so a case gives the same numbers
//! whichever engine runs it; a cluster's workers must see the repository's files at the same
//! paths (a shared file system, as on a Slurm cluster).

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
use toml::Spanned;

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
    #[command(flatten)]
    pub on: Where,
}

/// Where a set of cases runs.
#[derive(Args, Clone, Debug)]
pub struct Where {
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
    pub missions: Vec<Spanned<String>>,
    /// each case's turbulent segments draw from their own seeds plus one of these (0: the
    /// mission as written)
    #[serde(default = "as_written")]
    pub turbulence_seed_offsets: Spanned<Vec<u64>>,
    /// keep every case's timeseries (by default only the table is kept)
    #[serde(default)]
    pub keep_timeseries: bool,
    #[serde(rename = "actuator")]
    pub actuators: Vec<PlanActuator>,
}

fn as_written() -> Spanned<Vec<u64>> {
    Spanned::new(0..0, vec![0])
}

/// An actuator and its grid (FMU parameter names, SI units, set as the FMU declares them):
/// every one of its `variants` (parameters that go together, a supply pressure and the piston
/// sized for it, say) with every combination of its `parameters`' values.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanActuator {
    /// an FMU this project packages, or an FMU file
    pub name: Spanned<String>,
    #[serde(default)]
    pub parameters: BTreeMap<Spanned<String>, Vec<f64>>,
    #[serde(default)]
    pub variants: Vec<Spanned<BTreeMap<String, f64>>>,
    /// give each case's SHA the piston the §5.2 rule sizes for its supply pressure
    /// (`resources/sizing/elevon.toml`), as the roll-turn sweep does: a designer at 35 MPa
    /// would not keep the 21 MPa piston
    #[serde(default)]
    pub piston_sized_for_supply: bool,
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
    /// the requirement whose settling time the holds are measured from (None: the elevon's,
    /// resources/requirements/elevon-actuator.toml)
    #[serde(default)]
    pub requirement: Option<PathBuf>,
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
    /// false: the case could not be flown at all (`error` says why)
    pub flown: bool,
    /// flown to the mission's end
    pub completed: bool,
    pub error: Option<String>,
    pub flown_s: f64,
    #[serde(flatten)]
    pub totals: Totals,
    /// the mission's calm holds, as `vsdeha mission` measures them
    #[serde(default)]
    pub calm_holds: Vec<CalmHold>,
}

/// A calm hold of a case's mission: its trim and residual oscillation.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct CalmHold {
    pub segment: String,
    pub mach: f64,
    pub altitude_m: f64,
    pub residual: crate::closed_loop::Residual,
}

/// Every combination of `parameters`' values, the last name varying fastest.
fn combinations(parameters: &BTreeMap<Spanned<String>, Vec<f64>>) -> Vec<Vec<(String, f64)>> {
    parameters.iter().fold(vec![vec![]], |acc, (name, values)| {
        acc.iter()
            .flat_map(|c| {
                values.iter().map(move |&v| {
                    let mut c = c.clone();
                    c.push((name.get_ref().clone(), v));
                    c
                })
            })
            .collect()
    })
}

/// Reads the plan, packages its actuators into `out/fmu`, and expands the grid: missions
/// (outer), then actuators, their variants and parameter combinations, then the seed offsets.
/// Before anything is flown each value is set on an instance of its FMU alone, then each
/// variant's parameters together, so a parameter the FMU lacks or refuses is named with the
/// plan's line where it is written.
pub fn expand(plan: &Path, resources: &Path, out: &Path) -> Result<Cases, String> {
    let text = std::fs::read_to_string(plan).map_err(|e| format!("{}: {e}", plan.display()))?;
    let origin = plan.display().to_string();
    let file: PlanFile = aircraft::toml_file::parse(&text, &origin)?;
    let line = |span: std::ops::Range<usize>| aircraft::toml_file::line(&text, span.start);
    if file.missions.is_empty() || file.actuators.is_empty() {
        return Err(format!(
            "{origin}: a plan needs at least one mission and one [[actuator]]"
        ));
    }
    if file.turbulence_seed_offsets.get_ref().is_empty() {
        return Err(format!(
            "{origin}: line {}: field 'turbulence_seed_offsets' is empty (leave it out for the missions as written)",
            line(file.turbulence_seed_offsets.span())
        ));
    }
    for m in &file.missions {
        Mission::load(&resources.join(m.get_ref()), resources).map_err(|e| {
            format!(
                "{origin}: line {}: mission '{}': {e}",
                line(m.span()),
                m.get_ref()
            )
        })?;
    }
    let fmu_dir = out.join("fmu");
    let mut variants: Vec<(ActuatorSpec, Vec<(String, f64)>)> = Vec::new();
    for a in &file.actuators {
        let (name, at) = (a.name.get_ref(), line(a.name.span()));
        let spec =
            resolve(name, resources, &fmu_dir).map_err(|e| format!("{origin}: line {at}: {e}"))?;
        // the FMU's own checks of a parameter: its name, its type, its range
        let check = |parameters: &[(String, f64)], at: usize| {
            let start = crate::fmu_elevons::InstanceStart {
                name: "plan-check",
                surface_inertia_kg_m2: 1.0,
                command_rad: 0.0,
                hinge_moment_nm: 0.0,
            };
            crate::fmu_elevons::FmuElevons::named(&spec.path, parameters, &[start], 1e-3, 0.0, 1)
                .map(|_| ())
                .map_err(|e| format!("{origin}: line {at}: actuator '{name}': {e}"))
        };
        for (parameter, values) in &a.parameters {
            let at = line(parameter.span());
            if values.is_empty() {
                return Err(format!(
                    "{origin}: line {at}: actuator '{name}': parameter '{}' has no values",
                    parameter.get_ref()
                ));
            }
            for &v in values {
                check(&[(parameter.get_ref().clone(), v)], at)?;
            }
        }
        let mut together: Vec<Vec<(String, f64)>> = Vec::new();
        for v in &a.variants {
            let at = line(v.span());
            if let Some(p) = a
                .parameters
                .keys()
                .find(|p| v.get_ref().contains_key(p.get_ref()))
            {
                return Err(format!(
                    "{origin}: line {at}: actuator '{name}': parameter '{}' is both in a variant and in the grid (line {})",
                    p.get_ref(),
                    line(p.span())
                ));
            }
            let parameters: Vec<(String, f64)> =
                v.get_ref().iter().map(|(n, v)| (n.clone(), *v)).collect();
            check(&parameters, at)?;
            together.push(parameters);
        }
        if together.is_empty() {
            together.push(vec![]);
        }
        let duty = a
            .piston_sized_for_supply
            .then(|| crate::sizing::ElevonDuty::load(&resources.join("sizing/elevon.toml")))
            .transpose()
            .map_err(|e| e.to_string())?;
        for variant in &together {
            for grid in combinations(&a.parameters) {
                let mut parameters: Vec<(String, f64)> =
                    variant.iter().cloned().chain(grid).collect();
                if let Some(duty) = &duty {
                    let named = |n: &str| parameters.iter().find(|(p, _)| p == n).map(|(_, v)| *v);
                    if named("piston_area").is_some() {
                        return Err(format!(
                            "{origin}: line {at}: actuator '{name}': piston_sized_for_supply sizes piston_area: give one or the other"
                        ));
                    }
                    let supply = named("supply_pressure").ok_or_else(|| {
                        format!(
                            "{origin}: line {at}: actuator '{name}': piston_sized_for_supply needs supply_pressure in its parameters or variants"
                        )
                    })?;
                    parameters.push(("piston_area".into(), duty.sha_piston_area_m2(supply)));
                }
                check(&parameters, at)?;
                variants.push((spec.clone(), parameters));
            }
        }
    }
    let mut cases = Vec::new();
    for mission in &file.missions {
        for (spec, parameters) in &variants {
            for &seed_offset in file.turbulence_seed_offsets.get_ref() {
                let index = cases.len();
                cases.push(Case {
                    index,
                    mission: mission.get_ref().clone(),
                    mission_path: resources.join(mission.get_ref()),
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
        requirement: None,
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
    let timeseries = cases.keep_timeseries.then_some(case.out.as_path());
    // the holds' figures as `vsdeha mission` measures them, from the requirement's settling
    let requirement = cases
        .requirement
        .clone()
        .unwrap_or_else(|| cases.resources.join("requirements/elevon-actuator.toml"));
    let settle_s = crate::response::requirement::Requirement::load(&requirement)?
        .residual_oscillation
        .settle_s;
    let run: Run = fly(
        &spec,
        &mission,
        &data,
        timeseries,
        1,
        settle_s,
        &ProgressBar::hidden(),
    )?;
    Ok(Row {
        case: case.index,
        mission: case.mission.clone(),
        actuator: case.actuator.clone(),
        seed_offset: case.seed_offset,
        parameters: case.parameters.iter().cloned().collect(),
        flown: true,
        completed: run.completed,
        error: run.error.clone(),
        flown_s: run.flown_s,
        totals: Totals::of(&run),
        calm_holds: run
            .segments
            .iter()
            .filter(|g| g.turbulence == "calm")
            .filter_map(|g| {
                g.hold.as_ref().map(|h| CalmHold {
                    segment: g.name.clone(),
                    mach: g.mach,
                    altitude_m: g.altitude_m,
                    residual: h.residual,
                })
            })
            .collect(),
    })
}

impl Row {
    /// A case that could not be flown at all: its row says why.
    fn failed(case: &Case, error: String) -> Row {
        Row {
            case: case.index,
            mission: case.mission.clone(),
            actuator: case.actuator.clone(),
            seed_offset: case.seed_offset,
            parameters: case.parameters.iter().cloned().collect(),
            flown: false,
            completed: false,
            error: Some(error),
            flown_s: 0.0,
            totals: Totals::default(),
            calm_holds: Vec::new(),
        }
    }
}

/// A CSV field: quoted, inner quotes doubled, when it holds a comma, a quote or a line break.
fn field(s: &str) -> std::borrow::Cow<'_, str> {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\"")).into()
    } else {
        s.into()
    }
}

/// A figure's CSV field: empty where there is none (or it is not finite).
fn number(v: Option<f64>) -> String {
    v.filter(|v| v.is_finite())
        .map_or(String::new(), |v| v.to_string())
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
        let _ = write!(s, ",{}", field(n));
    }
    s.push_str(",flown,completed,flown_s,energy_engine_shaft_j,energy_electrical_j,energy_hydraulic_input_j,standby_engine_shaft_w,motion_engine_shaft_j,heat_j,peak_power_w,error\n");
    for r in rows {
        let _ = write!(
            s,
            "{},{},{},{}",
            r.case,
            field(&r.mission),
            field(&r.actuator),
            r.seed_offset
        );
        for n in &names {
            let _ = write!(s, ",{}", number(r.parameters.get(*n).copied()));
        }
        let t = &r.totals;
        let _ = writeln!(
            s,
            ",{},{},{},{},{},{},{},{},{},{},{}",
            r.flown,
            r.completed,
            number(Some(r.flown_s)),
            number(t.energy_engine_shaft_j),
            number(t.energy_electrical_j),
            number(t.energy_hydraulic_input_j),
            number(t.standby_engine_shaft_w),
            number(t.motion_engine_shaft_j),
            number(t.heat_j),
            number(t.peak_power_w),
            field(r.error.as_deref().unwrap_or(""))
        );
    }
    s
}

/// `p` as an absolute path: a worker process may start elsewhere.
pub fn absolute(p: &Path) -> Result<PathBuf, String> {
    std::path::absolute(p).map_err(|e| format!("{}: {e}", p.display()))
}

/// The repository: where `scripts/` and `.venv` are (beside the resources in use, else the
/// one this program was built from).
pub(crate) fn repository(resources: &Path) -> PathBuf {
    let beside = resources.parent().unwrap_or(Path::new("."));
    if beside.join("scripts/sweep_dask.py").is_file() {
        beside.to_path_buf()
    } else {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
    }
}

/// The Python the Dask engine runs: `VSDEHA_PYTHON`, else the repository's `.venv`.
pub(crate) fn python(repo: &Path) -> PathBuf {
    std::env::var_os("VSDEHA_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo.join(".venv/bin/python"))
}

/// Runs every case on Dask through `scripts/sweep_dask.py`; the rows in case order (a case
/// the cluster could not run, its row saying why).
fn on_dask(a: &Where, cases: &Cases, cases_file: &Path, repo: &Path) -> Result<Vec<Row>, String> {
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
    let rows_file = cases_file.with_file_name("rows.json");
    let mut cmd = std::process::Command::new(&py);
    cmd.arg(&script)
        .arg("--vsdeha")
        .arg(&exe)
        .arg("--cases")
        .arg(cases_file)
        .arg("--count")
        .arg(cases.cases.len().to_string())
        .arg("--rows")
        .arg(&rows_file);
    match &a.scheduler {
        Some(s) => cmd.arg("--scheduler").arg(s),
        None => cmd
            .arg("--workers")
            .arg(a.workers().unwrap_or_else(crate::cores).to_string()),
    };
    // the driver's own output (its progress bar) goes to standard error
    let status = cmd
        .stdout(std::process::Stdio::from(std::io::stderr()))
        .status()
        .map_err(|e| format!("{}: {e}", py.display()))?;
    if !status.success() {
        return Err(format!(
            "the Dask driver {} failed ({status})",
            script.display()
        ));
    }
    let text =
        std::fs::read_to_string(&rows_file).map_err(|e| format!("{}: {e}", rows_file.display()))?;
    let replies: Vec<serde_json::Value> =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", rows_file.display()))?;
    if replies.len() != cases.cases.len() {
        return Err(format!(
            "{}: {} rows for {} cases",
            rows_file.display(),
            replies.len(),
            cases.cases.len()
        ));
    }
    Ok(replies
        .into_iter()
        .zip(&cases.cases)
        .map(|(v, case)| match v.get("failed") {
            Some(e) => Row::failed(case, e.as_str().unwrap_or("the case failed").to_string()),
            None => serde_json::from_value(v)
                .unwrap_or_else(|e| Row::failed(case, format!("its row: {e}"))),
        })
        .collect())
}

/// Every case's row of a plan's run: `out`/results.csv and results.json.
pub fn write_results(out: &Path, plan: &Path, rows: &[Row]) -> Result<(), String> {
    crate::write_file(&out.join("results.csv"), &csv(rows))?;
    crate::write_file(
        &out.join("results.json"),
        &serde_json::to_string_pretty(&serde_json::json!({
            "plan": plan,
            "cases": rows.len(),
            "rows": rows,
        }))
        .map_err(|e| e.to_string())?,
    )
}

impl Where {
    /// The flags go together.
    pub fn check(&self) -> Result<(), String> {
        if self.engine == Engine::Local && (self.scheduler.is_some() || self.workers.is_some()) {
            return Err("--scheduler and --workers are for --engine dask".into());
        }
        if self.scheduler.is_some() && self.workers.is_some() {
            return Err(
                "--workers sizes a local cluster: a running one (--scheduler) has its own".into(),
            );
        }
        if self.workers == Some(0) {
            return Err("--workers 0: a cluster needs at least one worker".into());
        }
        Ok(())
    }

    /// How many workers fly the cases: this machine's cores, a local cluster's workers; None
    /// for a running cluster, which has its own.
    pub fn workers(&self) -> Option<usize> {
        match (self.engine, &self.scheduler) {
            (Engine::Local, _) => Some(crate::cores()),
            (Engine::Dask, None) => Some(self.workers.unwrap_or_else(crate::cores)),
            (Engine::Dask, Some(_)) => None,
        }
    }

    /// Where, in words.
    pub fn describe(&self) -> String {
        match (self.engine, &self.scheduler) {
            (Engine::Local, _) => "this machine's cores".to_string(),
            (Engine::Dask, Some(s)) => format!("the Dask cluster at {s}"),
            (Engine::Dask, None) => "a local Dask cluster".to_string(),
        }
    }

    /// Writes `cases` to `cases_file` and runs every one; the rows in case order (a case that
    /// could not be flown, its row saying why).
    pub fn execute(&self, cases: &Cases, cases_file: &Path) -> Result<Vec<Row>, String> {
        crate::write_file(
            cases_file,
            &serde_json::to_string_pretty(cases).map_err(|e| e.to_string())?,
        )?;
        Ok(match self.engine {
            Engine::Local => {
                let bar = ProgressBar::new(cases.cases.len() as u64);
                bar.set_style(
                    ProgressStyle::with_template("cases [{bar:30}] {pos}/{len}, ETA {eta}")
                        .unwrap_or_else(|_| ProgressStyle::default_bar())
                        .progress_chars("=> "),
                );
                let rows: Vec<Row> = cases
                    .cases
                    .par_iter()
                    .map(|case| {
                        let r =
                            run_case(cases, case.index).unwrap_or_else(|e| Row::failed(case, e));
                        bar.inc(1);
                        r
                    })
                    .collect();
                bar.finish_and_clear();
                rows
            }
            Engine::Dask => on_dask(self, cases, cases_file, &repository(&cases.resources))?,
        })
    }
}

pub fn run(resources: &Path, a: SweepArgs) -> Result<Vec<Row>, String> {
    a.on.check()?;
    std::fs::create_dir_all(&a.out).map_err(|e| format!("{}: {e}", a.out.display()))?;
    // absolute paths: a worker process may start elsewhere
    let (resources, out, plan) = (absolute(resources)?, absolute(&a.out)?, absolute(&a.plan)?);
    let cases = expand(&plan, &resources, &out)?;
    let n = cases.cases.len();
    eprintln!(
        "sweep: {n} case{} ({}), on {}",
        if n == 1 { "" } else { "s" },
        plan.display(),
        a.on.describe()
    );
    let started = std::time::Instant::now();
    let rows = a.on.execute(&cases, &out.join("cases.json"))?;
    let wall = started.elapsed().as_secs_f64();
    write_results(&out, &plan, &rows)?;
    if let Err(e) = chart(&out, &rows) {
        eprintln!("warning: no sweep chart: {e}");
    }
    print!("{}", markdown(&rows));
    println!(
        "\n{n} case{} in {wall:.0} s of wall time; wrote {}/results.csv, results.json, energy.png/svg",
        if n == 1 { "" } else { "s" },
        out.display()
    );
    let failed: Vec<String> = rows
        .iter()
        .filter(|r| !r.flown)
        .map(|r| format!("case {}: {}", r.case, r.error.as_deref().unwrap_or("")))
        .collect();
    if !failed.is_empty() {
        return Err(format!(
            "{} of {n} cases could not be flown (results.csv has each one's error); the first: {}",
            failed.len(),
            failed[0]
        ));
    }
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
    use crate::mission::kj;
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
            crate::failures::opt(t.standby_engine_shaft_w, 0),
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
                        .find(|r| &variant(r) == v && &draw(r) == d)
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
    crate::write_file(&out.join("variants.txt"), &(key.join("\n") + "\n"))?;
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
