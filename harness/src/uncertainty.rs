//! `vsdeha uncertainty --plan FILE`: the verdict with its uncertainty. The plan names
//! parameters whose ranges the data files carry beside their values (`key = { value, range }`,
//! read by [`vsdeha::data_file::range_in`]); SALib samples them jointly (Sobol' sequence,
//! Saltelli's scheme, `scripts/uncertainty.py`), every row is evaluated, and SALib gives each
//! output's first-order and total Sobol indices.
//!
//! The parameters this evaluates without flying: what prices a flown energy at the engine
//! shaft (the generator's efficiency, the central pump's standby, efficiency, rated flow and
//! sharing: re-priced from the parts each FMU booked, as `roll_turn::engine_shaft_sensitivity`
//! does), what weighs the installation (`resources/installation/parts.toml`, through each
//! FMU's own parts list) and what prices its fuel (`resources/installation/fuel.toml`). The
//! outputs: each architecture's four elevons' roll-turn E(1 h) at the shaft and the fuel of
//! that hour (mass carried, shaft energy, heat), from a `vsdeha roll-turn` summary; with
//! `--mission`, the mission's too, segment by segment.
//!
//! The parameters it flies: those a plan names with the FMU parameter that sets them, each
//! architecture flown in the plan's mission with the sampled values its configuration carries,
//! on the sweep engine (this machine's cores or Dask); the priced ones then re-price each
//! flight, giving the flown mission's energy at the shaft.

use crate::standby::{BoundaryParameters, ShaftParts};
use crate::trade::{fuel, Condition, FuelFile};
use aircraft::Surface;
use clap::Args;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use vsdeha::fmi::model::FmuModel;
use vsdeha::installation::InstallationLaws;

#[derive(Args)]
pub struct UncertaintyArgs {
    /// the plan: the parameters sampled, the sample's size and seed
    #[arg(long, default_value = "resources/uncertainty/roll-turn-hour.toml")]
    pub plan: PathBuf,
    /// the summary.json of a `vsdeha roll-turn` run (the main job writes it)
    #[arg(long, default_value = "out/roll-turn/summary.json")]
    pub roll_turn: PathBuf,
    /// the summary.json of a `vsdeha mission` run: its energies and fuel too, re-priced
    /// segment by segment (the sortie: `vsdeha mission`, about 4 min here)
    #[arg(long)]
    pub mission: Option<PathBuf>,
    /// output directory
    #[arg(long, default_value = "out/uncertainty")]
    pub out: PathBuf,
    /// the Python with SALib (default: VSDEHA_PYTHON, else the repository's .venv/bin/python)
    #[arg(long)]
    pub python: Option<PathBuf>,
    /// where a plan's flights run (a plan with flown parameters)
    #[command(flatten)]
    pub on: crate::mission_sweep::Where,
}

/// One parameter of a plan: where its range is written.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanParameter {
    /// the data file, relative to resources/
    pub file: String,
    /// the dotted key in it
    pub key: String,
    /// the FMU parameter that sets it: the value is flown, in the plan's mission, by every
    /// actuator whose configuration carries the key
    #[serde(default)]
    pub fmu_parameter: Option<String>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plan {
    pub description: String,
    /// N of Saltelli's scheme: N·(D + 2) rows (a power of two)
    pub base_samples: u32,
    pub seed: u64,
    /// the fuel method, relative to resources/
    pub fuel: String,
    /// the mission the flown parameters are flown in, relative to resources/
    #[serde(default)]
    pub mission: Option<String>,
    #[serde(rename = "parameter")]
    pub parameters: Vec<PlanParameter>,
}

/// What a sampled value sets.
#[derive(Debug, Clone, PartialEq)]
enum Target {
    Generator,
    PumpStandby,
    PumpEfficiency,
    PumpRatedFlow,
    PumpSharing,
    /// a key of the installation laws
    Laws(String),
    /// a key of the fuel method
    Fuel(String),
    /// an FMU parameter, flown by the actuators named
    Flown {
        parameter: String,
        actuators: Vec<String>,
    },
}

const PRICED: [(&str, Target); 5] = [
    ("engine_shaft.generator.efficiency", Target::Generator),
    (
        "engine_shaft.central_pump.standby_power_w",
        Target::PumpStandby,
    ),
    (
        "engine_shaft.central_pump.rated_overall_efficiency",
        Target::PumpEfficiency,
    ),
    (
        "engine_shaft.central_pump.rated_flow_m3_s",
        Target::PumpRatedFlow,
    ),
    (
        "engine_shaft.central_pump.actuators_sharing_standby",
        Target::PumpSharing,
    ),
];

/// A plan's parameter resolved: its name, range and target.
#[derive(Debug, Clone)]
struct Resolved {
    name: String,
    range: [f64; 2],
    target: Target,
}

/// The line of `needle` in `text` (1-based), for errors.
fn line_of(text: &str, needle: &str) -> usize {
    text.find(needle)
        .map_or(0, |i| text[..i].matches('\n').count() + 1)
}

/// The line of `needle` in the `k`-th `[[parameter]]` entry of `text` (1-based), for errors:
/// a key two entries name is found in its own.
fn entry_line(text: &str, k: usize, needle: &str) -> usize {
    let start = text
        .match_indices("[[parameter]]")
        .nth(k)
        .map_or(0, |(i, _)| i);
    text[start..]
        .find(needle)
        .map_or(0, |i| text[..start + i].matches('\n').count() + 1)
}

fn resolve(
    resources: &Path,
    plan_path: &Path,
    text: &str,
    plan: &Plan,
) -> Result<Vec<Resolved>, String> {
    let mut out: Vec<Resolved> = Vec::new();
    for (k, p) in plan.parameters.iter().enumerate() {
        let at = || {
            format!(
                "{} line {}",
                plan_path.display(),
                entry_line(text, k, &format!("\"{}\"", p.key))
            )
        };
        let range = vsdeha::data_file::range_in(&resources.join(&p.file), &p.key)
            .map_err(|e| format!("{}: {e}", at()))?
            .ok_or(format!(
                "{}: {} writes '{}' without a range ({{ value = …, range = [lo, hi] }})",
                at(),
                p.file,
                p.key
            ))?
            .range;
        let target = match (p.file.as_str(), &p.fmu_parameter) {
            (_, Some(parameter)) => {
                if plan.mission.is_none() {
                    return Err(format!(
                        "{}: '{}' is flown, and the plan names no mission to fly it in (mission = \"missions/….toml\")",
                        at(),
                        p.key
                    ));
                }
                let actuators = same_range_everywhere(resources, &p.key, range, false, &at)?;
                if let Some((other, id)) = out.iter().find_map(|r| match &r.target {
                    Target::Flown {
                        parameter: q,
                        actuators: a,
                    } if q == parameter => a
                        .iter()
                        .find(|id| actuators.contains(id))
                        .map(|id| (r.name.clone(), id.clone())),
                    _ => None,
                }) {
                    return Err(format!(
                        "{}: '{parameter}' of {id} is already flown by '{other}'",
                        at()
                    ));
                }
                if actuators.is_empty() {
                    return Err(format!(
                        "{}: no actuator's configuration writes '{}'",
                        at(),
                        p.key
                    ));
                }
                for id in &actuators {
                    accepts(resources, id, parameter, range).map_err(|e| {
                        format!(
                            "{} line {}: {e}",
                            plan_path.display(),
                            entry_line(text, k, &format!("\"{parameter}\""))
                        )
                    })?;
                }
                Target::Flown {
                    parameter: parameter.clone(),
                    actuators,
                }
            }
            (f, None) if f == vsdeha::installation::LAWS_FILE => Target::Laws(p.key.clone()),
            (f, None) if f == plan.fuel => Target::Fuel(p.key.clone()),
            _ => {
                let t = PRICED
                    .iter()
                    .find(|(k, _)| *k == p.key)
                    .map(|(_, t)| t.clone())
                    .ok_or(format!(
                        "{}: '{}' of {} is neither a weighing law, the fuel method's nor an engine-shaft price this command evaluates without flying ({})",
                        at(),
                        p.key,
                        p.file,
                        PRICED.map(|(k, _)| k).join(", ")
                    ))?;
                same_range_everywhere(resources, &p.key, range, true, &at)?;
                t
            }
        };
        let name = format!("{}:{}", p.file, p.key);
        if out.iter().any(|r| r.name == name) {
            return Err(format!("{}: '{name}' is named twice", at()));
        }
        out.push(Resolved {
            name,
            range,
            target,
        });
    }
    if out.is_empty() {
        return Err(format!("{}: no parameter", plan_path.display()));
    }
    // a flown key is flown by every architecture that carries it: one of another range (another
    // part) needs an entry of its own, or it would stay at its value beside its rivals' draws
    for (k, p) in plan.parameters.iter().enumerate() {
        if p.fmu_parameter.is_none() {
            continue;
        }
        let flying: Vec<&String> = plan
            .parameters
            .iter()
            .zip(&out)
            .filter(|(q, _)| q.key == p.key)
            .flat_map(|(_, r)| match &r.target {
                Target::Flown { actuators, .. } => actuators.iter().collect(),
                _ => Vec::new(),
            })
            .collect();
        for kind in vsdeha::fmi::MODELS {
            let config = kind.resources[0];
            if let Ok(Some(r)) = vsdeha::data_file::range_in(&resources.join(config), &p.key) {
                if !flying.iter().any(|id| *id == kind.identifier) {
                    return Err(format!(
                        "{} line {}: {config} writes '{}' with the range {:?}, which no entry flies: name that file in an entry of its own",
                        plan_path.display(),
                        entry_line(text, k, &format!("\"{}\"", p.key)),
                        p.key,
                        r.range
                    ));
                }
            }
        }
    }
    Ok(out)
}

/// The FMU configurations carrying `key` with `range` (one part, one draw for every
/// architecture that has it). With `one_aircraft` every configuration carrying the key must
/// carry that range (a part of the aircraft's, as its generator); without, one of another
/// range is another part (another architecture's electronics), left to another entry.
fn same_range_everywhere(
    resources: &Path,
    key: &str,
    range: [f64; 2],
    one_aircraft: bool,
    at: &dyn Fn() -> String,
) -> Result<Vec<String>, String> {
    let mut carrying = Vec::new();
    for kind in vsdeha::fmi::MODELS {
        let config = kind.resources[0];
        match vsdeha::data_file::range_in(&resources.join(config), key) {
            Ok(Some(r)) if r.range == range => carrying.push(kind.identifier.to_string()),
            Ok(Some(_)) if !one_aircraft => {}
            Ok(Some(r)) => {
                return Err(format!(
                    "{}: {config} gives '{key}' the range {:?}, the plan's file {:?}",
                    at(),
                    r.range,
                    range
                ))
            }
            Ok(None) => return Err(format!("{}: {config} writes '{key}' without a range", at())),
            Err(_) => {} // this architecture has no such part
        }
    }
    Ok(carrying)
}

/// The FMU `id` has a Real parameter `parameter` and accepts both ends of `range`.
fn accepts(resources: &Path, id: &str, parameter: &str, range: [f64; 2]) -> Result<(), String> {
    let kind = vsdeha::fmi::model_by_identifier(id).ok_or(format!("'{id}': no such FMU"))?;
    let mut model = (kind.instantiate)(resources)?;
    let vr = model
        .variables()
        .iter()
        .find(|v| {
            v.name == parameter
                && v.causality == vsdeha::fmi::model::Causality::Parameter
                && v.var_type == vsdeha::fmi::model::VarType::Real
        })
        .map(|v| v.value_reference)
        .ok_or(format!("{id}.fmu has no Real parameter '{parameter}'"))?;
    for x in range {
        model
            .set_real(vr, x)
            .map_err(|e| format!("{id}.fmu refuses {parameter} = {x}: {e}"))?;
    }
    Ok(())
}

/// Sets the `value` of the ranged entry at dotted `key` in `v`.
fn set_ranged(v: &mut serde_json::Value, key: &str, value: f64) -> Result<(), String> {
    let mut at = v;
    for part in key.split('.') {
        at = at.get_mut(part).ok_or(format!("no key '{key}'"))?;
    }
    let slot = at.get_mut("value").ok_or(format!("'{key}' has no value"))?;
    *slot = serde_json::json!(value);
    Ok(())
}

fn with_values<T: Serialize + serde::de::DeserializeOwned>(
    base: &T,
    values: &[(&str, f64)],
) -> Result<T, String> {
    let mut v = serde_json::to_value(base).map_err(|e| e.to_string())?;
    for (k, x) in values {
        set_ranged(&mut v, k, *x)?;
    }
    serde_json::from_value(v).map_err(|e| e.to_string())
}

/// One architecture's booked parts in the roll-turn: the four elevons' shaft parts, the
/// boundary's parameters, the heat over the energy drawn.
struct Booked {
    actuator: String,
    parts: Vec<ShaftParts>,
    boundary: BoundaryParameters,
    heat_fraction: f64,
}

/// The boundary's parameters a run priced its energies with.
fn boundary_of(run: &serde_json::Value, path: &Path) -> Result<BoundaryParameters, String> {
    serde_json::from_value(run["boundary_parameters"].clone()).map_err(|e| {
        format!(
            "{}: {}: boundary_parameters: {e}",
            path.display(),
            run["actuator"].as_str().unwrap_or("?")
        )
    })
}

fn booked(summary: &serde_json::Value, path: &Path) -> Result<Vec<Booked>, String> {
    let runs = summary["runs"]
        .as_array()
        .ok_or(format!("{}: no runs", path.display()))?;
    runs.iter()
        // ADMIRE's ideal actuator books no boundary: nothing to price or weigh
        .filter(|r| !r["boundary_parameters"].is_null())
        .map(|r| {
            let name = r["actuator"].as_str().unwrap_or("?").to_string();
            let err = |what: &str| format!("{}: {name}: no {what}", path.display());
            let num = |v: &serde_json::Value, what: &str| v.as_f64().ok_or(err(what));
            let (mut parts, mut drawn, mut heat) = (Vec::new(), 0.0, 0.0);
            for e in Surface::ELEVONS {
                let s = &r["surfaces"][e.code()];
                parts.push(
                    serde_json::from_value(s["engine_shaft_parts"].clone())
                        .map_err(|x| err(&format!("engine_shaft_parts ({x})")))?,
                );
                drawn += num(&s["energy_engine_shaft_j"], "energy_engine_shaft_j")?;
                heat +=
                    num(&s["heat_j"]["fluid"], "heat")? + num(&s["heat_j"]["electronics"], "heat")?;
            }
            Ok(Booked {
                actuator: name,
                parts,
                boundary: boundary_of(r, path)?,
                heat_fraction: if drawn > 0.0 { heat / drawn } else { 0.0 },
            })
        })
        .collect()
}

/// One architecture's mission as booked: per segment the four elevons' bus and pump parts,
/// shaft energy and heat, and its duration.
pub struct MissionBooked {
    pub actuator: String,
    pub boundary: BoundaryParameters,
    /// (duration s, bus drawn J, pump delivered J, shaft J, heat J) per segment
    pub segments: Vec<[f64; 5]>,
}

pub fn mission_booked(
    summary: &serde_json::Value,
    path: &Path,
) -> Result<Vec<MissionBooked>, String> {
    let runs = summary["runs"]
        .as_array()
        .ok_or(format!("{}: no runs", path.display()))?;
    if let Some(r) = runs.iter().find(|r| r.get("boundary_parameters").is_none()) {
        return Err(format!(
            "{}: {} has no boundary_parameters: the summary is an earlier program's, fly the mission again",
            path.display(),
            r["actuator"].as_str().unwrap_or("?")
        ));
    }
    let mut out = Vec::new();
    for r in runs.iter().filter(|r| !r["boundary_parameters"].is_null()) {
        let name = r["actuator"].as_str().unwrap_or("?").to_string();
        if r["completed"].as_bool() != Some(true) {
            return Err(format!(
                "{}: {name}'s mission did not complete",
                path.display()
            ));
        }
        let err = |what: &str| format!("{}: {name}: no {what}", path.display());
        let num = |v: &serde_json::Value, what: &str| v.as_f64().ok_or(err(what));
        let boundary = boundary_of(r, path)?;
        let mut segments = Vec::new();
        for seg in r["segments"].as_array().ok_or(err("segments"))? {
            let mut x = [
                num(&seg["duration_s"], "segment duration")?,
                0.0,
                0.0,
                0.0,
                0.0,
            ];
            for e in Surface::ELEVONS {
                let s = &seg["surfaces"][e.code()];
                x[1] += num(
                    &s["energy_bus_drawn_j"],
                    "energy_bus_drawn_j (fly the mission again with this program)",
                )?;
                // an FMU without a central pump books none
                x[2] += s["energy_pump_delivered_j"].as_f64().unwrap_or(0.0);
                x[3] += num(&s["energy_engine_shaft_j"], "energy_engine_shaft_j")?;
                x[4] += num(&s["heat_fluid_j"], "heat")? + num(&s["heat_electronics_j"], "heat")?;
            }
            segments.push(x);
        }
        out.push(MissionBooked {
            actuator: name,
            boundary,
            segments,
        });
    }
    Ok(out)
}

/// A booked segment's four elevons' shaft energy under boundary parameters `p`, J: each
/// elevon's standby share charged for the segment's time.
pub fn segment_energy(x: &[f64; 5], p: &BoundaryParameters) -> Result<f64, String> {
    elevons_price(p, x[1], x[2], x[0])
}

/// The four elevons' shaft energy for their bus and pump parts, J, each elevon charged the
/// pump's standby share for `duration_s`.
fn elevons_price(
    p: &BoundaryParameters,
    bus_j: f64,
    pump_j: f64,
    duration_s: f64,
) -> Result<f64, String> {
    let elevons = Surface::ELEVONS.len() as f64;
    p.price(bus_j, pump_j, elevons * duration_s)
        .ok_or("the sampled pump leaves it no efficiency".into())
}

/// Boundary parameters `b` with the row's priced values.
fn sampled(b: &BoundaryParameters, params: &[Resolved], row: &[f64]) -> BoundaryParameters {
    let mut p = *b;
    for (r, &x) in params.iter().zip(row) {
        match (&r.target, p.pump.as_mut()) {
            (Target::Generator, _) => p.generator_efficiency = x,
            (Target::PumpStandby, Some(q)) => q.standby_w = x,
            (Target::PumpEfficiency, Some(q)) => q.rated_efficiency = x,
            (Target::PumpRatedFlow, Some(q)) => q.rated_flow_m3_s = x,
            (Target::PumpSharing, Some(q)) => q.sharing = x.round() as u32,
            _ => {}
        }
    }
    p
}

/// The four elevons' E(1 h) at the shaft under boundary parameters `p`, J.
fn hour_energy(b: &Booked, p: &BoundaryParameters) -> Result<f64, String> {
    b.parts
        .iter()
        .map(|s| {
            s.at_shaft(p)
                .map(|(standby, motion)| standby * 3600.0 + motion)
                .ok_or(format!(
                    "{}: the sampled pump leaves it no efficiency",
                    b.actuator
                ))
        })
        .sum()
}

/// Runs `scripts/uncertainty.py` with `args` and reads the JSON it wrote to `out`.
fn run_python(
    py: &Path,
    script: &Path,
    args: &[&str],
    out: &Path,
) -> Result<serde_json::Value, String> {
    let run = std::process::Command::new(py)
        .arg(script)
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .map_err(|e| {
            format!(
                "{}: {e} (set up the Python with `bash scripts/python-env.sh`)",
                py.display()
            )
        })?;
    if !run.status.success() {
        return Err(format!(
            "{} {} {}: {}",
            py.display(),
            script.display(),
            args.join(" "),
            String::from_utf8_lossy(&run.stderr).trim()
        ));
    }
    let text = std::fs::read_to_string(out).map_err(|e| format!("{}: {e}", out.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: {e}", out.display()))
}

/// Quantile `q` of sorted values (linear between order statistics).
fn quantile(sorted: &[f64], q: f64) -> f64 {
    let x = q * (sorted.len() - 1) as f64;
    let (i, f) = (x.floor() as usize, x - x.floor());
    if i + 1 < sorted.len() {
        sorted[i] + f * (sorted[i + 1] - sorted[i])
    } else {
        sorted[i]
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct Spread {
    pub median: f64,
    pub p5: f64,
    pub p95: f64,
}

fn spread(v: &[f64]) -> Spread {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    Spread {
        median: quantile(&s, 0.5),
        p5: quantile(&s, 0.05),
        p95: quantile(&s, 0.95),
    }
}

/// The evaluated outputs of every row: `energy:<actuator>` (J) and `fuel:<actuator>` (kg) of
/// the roll-turn's hour, `sortie-energy:` and `sortie-fuel:` of a mission's summary,
/// `flown-energy:` and `flown-heat:` of the flown mission.
pub struct Evaluation {
    pub outputs: BTreeMap<String, Vec<f64>>,
}

/// Condition `c`, trimmed under the fuel method `base`, with the factors of the sampled `f`.
fn rescaled(c: &Condition, f: &FuelFile, base: &FuelFile) -> Condition {
    Condition {
        sfc_kg_n_s: c.sfc_kg_n_s * f.sfc_factor.value / base.sfc_factor.value,
        kp_n_w: c.kp_n_w * f.kp_factor.value / base.kp_factor.value,
        ..*c
    }
}

/// The flights of a plan's flown parameters: one case per architecture and distinct set of
/// flown values (a row whose flown values another row has shares its flight).
pub struct Flights {
    /// the mission, as the plan names it
    pub mission: String,
    /// per architecture, each sample row's case
    pub case_of: BTreeMap<String, Vec<usize>>,
    pub rows: Vec<crate::mission_sweep::Row>,
    /// where they ran, on how many workers (unknown on a running cluster), and the wall time
    pub engine: String,
    pub workers: Option<usize>,
    pub wall_s: f64,
}

/// Flies the plan's flown parameters: every booked architecture in the plan's mission, each
/// with the sampled values of the flown parameters its configuration carries (an architecture
/// none applies to is flown once, as its data file writes it).
fn fly(
    resources: &Path,
    a: &UncertaintyArgs,
    plan: &Plan,
    params: &[Resolved],
    rows: &[Vec<f64>],
    actuators: &[String],
) -> Result<Option<Flights>, String> {
    let (plan_path, out, on) = (a.plan.as_path(), a.out.as_path(), &a.on);
    use crate::mission_sweep::{Case, Cases};
    let flown: Vec<(usize, &str, &[String])> = params
        .iter()
        .enumerate()
        .filter_map(|(i, p)| match &p.target {
            Target::Flown {
                parameter,
                actuators,
            } => Some((i, parameter.as_str(), actuators.as_slice())),
            _ => None,
        })
        .collect();
    let Some(mission) = &plan.mission else {
        return Ok(None);
    };
    if flown.is_empty() {
        return Err(format!(
            "{}: the plan names a mission and no flown parameter (fmu_parameter = …)",
            plan_path.display()
        ));
    }
    use crate::mission_sweep::absolute;
    let (resources, out) = (absolute(resources)?, absolute(&out.join("flights"))?);
    aircraft::mission::Mission::load(&resources.join(mission), &resources)
        .map_err(|e| format!("{}: mission '{mission}': {e}", plan_path.display()))?;
    let mut cases: Vec<Case> = Vec::new();
    let mut known: BTreeMap<(String, Vec<u64>), usize> = BTreeMap::new();
    let mut case_of = BTreeMap::new();
    for act in actuators {
        let spec = crate::actuator_run::resolve(act, &resources, &out.join("fmu"))?;
        let mut of_row = Vec::with_capacity(rows.len());
        for row in rows {
            let parameters: Vec<(String, f64)> = flown
                .iter()
                .filter(|(_, _, on)| on.contains(act))
                .map(|(i, name, _)| (name.to_string(), row[*i]))
                .collect();
            let key = (
                act.clone(),
                parameters.iter().map(|(_, v)| v.to_bits()).collect(),
            );
            let index = *known.entry(key).or_insert_with(|| {
                let index = cases.len();
                cases.push(Case {
                    index,
                    mission: mission.clone(),
                    mission_path: resources.join(mission),
                    actuator: act.clone(),
                    fmu: spec.path.clone(),
                    parameters,
                    seed_offset: 0,
                    out: out.join("cases").join(index.to_string()),
                });
                index
            });
            of_row.push(index);
        }
        case_of.insert(act.clone(), of_row);
    }
    let cases = Cases {
        plan: absolute(plan_path)?,
        resources,
        requirement: None,
        keep_timeseries: false,
        cases,
    };
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    eprintln!(
        "uncertainty: {} flights of {mission}, on {}",
        cases.cases.len(),
        on.describe()
    );
    let started = std::time::Instant::now();
    let flown_rows = on.execute(&cases, &out.join("cases.json"))?;
    let wall_s = started.elapsed().as_secs_f64();
    crate::mission_sweep::write_results(&out, &cases.plan, &flown_rows)?;
    if let Some(r) = flown_rows.iter().find(|r| !(r.flown && r.completed)) {
        return Err(format!(
            "flight {} ({} with {:?}) did not complete: {}",
            r.case,
            r.actuator,
            r.parameters,
            r.error.as_deref().unwrap_or("no error given")
        ));
    }
    Ok(Some(Flights {
        mission: mission.clone(),
        case_of,
        rows: flown_rows,
        engine: on.describe(),
        workers: on.workers(),
        wall_s,
    }))
}

/// A flight's four elevons' energy at the shaft and their heat under the row's priced values,
/// J: what a price changes is the generator's or the pump's loss, so it is heat too.
fn flight_energy(
    r: &crate::mission_sweep::Row,
    params: &[Resolved],
    row: &[f64],
) -> Result<(f64, f64), String> {
    let t = &r.totals;
    let what = |w: &str| format!("flight {} ({}): no {w}", r.case, r.actuator);
    let b = t.boundary_parameters.ok_or(what("boundary parameters"))?;
    let bus = t.energy_bus_drawn_j.ok_or(what("bus energy"))?;
    let (booked, heat) = (
        t.energy_engine_shaft_j.ok_or(what("engine-shaft energy"))?,
        t.heat_j.ok_or(what("heat"))?,
    );
    let pump = t.energy_pump_delivered_j.unwrap_or(0.0);
    let e = elevons_price(&sampled(&b, params, row), bus, pump, r.flown_s)
        .map_err(|e| format!("{}: {e}", r.actuator))?;
    Ok((e, heat + (e - booked)))
}

/// What the rows are evaluated against: the roll-turn's booked parts, the fuel method and the
/// hour's condition, the mission's booked segments and conditions, the flights.
#[derive(Clone, Copy)]
struct Against<'a> {
    roll_turn: &'a [Booked],
    fuel_file: &'a FuelFile,
    condition: &'a Condition,
    mission: Option<(&'a [MissionBooked], &'a [Condition])>,
    flights: Option<&'a Flights>,
}

/// Appends `value` to the output `kind:actuator`.
fn record(outputs: &mut BTreeMap<String, Vec<f64>>, kind: &str, actuator: &str, value: f64) {
    outputs
        .entry(format!("{kind}:{actuator}"))
        .or_default()
        .push(value);
}

/// Every row of `rows` (values in the order of `params`) evaluated.
fn evaluate(
    resources: &Path,
    params: &[Resolved],
    rows: &[Vec<f64>],
    against: Against,
) -> Result<Evaluation, String> {
    let Against {
        roll_turn: booked,
        fuel_file,
        condition,
        mission,
        flights,
    } = against;
    let laws0 = InstallationLaws::load(&resources.join(vsdeha::installation::LAWS_FILE))
        .map_err(|e| e.to_string())?;
    let mut models: Vec<(String, Box<dyn FmuModel>)> = booked
        .iter()
        .map(|b| {
            let kind = vsdeha::fmi::model_by_identifier(&b.actuator).ok_or(format!(
                "{}: not an actuator this project packages, so it has no installation to weigh",
                b.actuator
            ))?;
            Ok((b.actuator.clone(), (kind.instantiate)(resources)?))
        })
        .collect::<Result<_, String>>()?;
    let mut outputs: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    let n = Surface::ELEVONS.len() as f64;
    for (i, row) in rows.iter().enumerate() {
        let mut laws_values = Vec::new();
        let mut fuel_values = Vec::new();
        for (p, &x) in params.iter().zip(row) {
            match &p.target {
                Target::Laws(k) => laws_values.push((k.as_str(), x)),
                Target::Fuel(k) => fuel_values.push((k.as_str(), x)),
                _ => {}
            }
        }
        let laws = with_values(&laws0, &laws_values)?;
        laws.validate()?;
        let f = with_values(fuel_file, &fuel_values)?;
        let c = rescaled(condition, &f, fuel_file);
        for (b, (_, model)) in booked.iter().zip(models.iter_mut()) {
            let p = sampled(&b.boundary, params, row);
            if let Some(q) = p.pump {
                // the central share the installation charges follows the same pump
                use vsdeha::fmi::engine_shaft_rows::{PUMP_RATED_FLOW, PUMP_SHARING};
                model.set_real(PUMP_RATED_FLOW, q.rated_flow_m3_s)?;
                model.set_integer(PUMP_SHARING, q.sharing as i32)?;
            }
            let energy = hour_energy(b, &p)?;
            let installed = model
                .installation_by(&laws)
                .unwrap_or_else(|| Ok(Default::default()))?;
            let split = fuel(
                &f,
                &[c],
                n * installed.mass_kg(),
                &[energy],
                &[energy * b.heat_fraction],
            );
            record(&mut outputs, "energy", &b.actuator, energy);
            record(&mut outputs, "fuel", &b.actuator, split.total_kg());
            if let Some(f) = flights {
                let r = &f.rows[f.case_of[&b.actuator][i]];
                let (energy, heat) = flight_energy(r, params, row)?;
                record(&mut outputs, "flown-energy", &b.actuator, energy);
                record(&mut outputs, "flown-heat", &b.actuator, heat);
            }
            if let Some((m, conds)) = mission {
                let mb = m.iter().find(|m| m.actuator == b.actuator).ok_or(format!(
                    "{}: flown in the roll-turn but not in the mission",
                    b.actuator
                ))?;
                let p = sampled(&mb.boundary, params, row);
                let (mut shaft, mut heat) = (Vec::new(), Vec::new());
                for x in &mb.segments {
                    let e = segment_energy(x, &p).map_err(|e| format!("{}: {e}", b.actuator))?;
                    // what the prices change is the generator's and the pump's loss: heat
                    heat.push(x[4] + (e - x[3]));
                    shaft.push(e);
                }
                let conds: Vec<Condition> =
                    conds.iter().map(|c| rescaled(c, &f, fuel_file)).collect();
                let split = fuel(&f, &conds, n * installed.mass_kg(), &shaft, &heat);
                record(
                    &mut outputs,
                    "sortie-energy",
                    &b.actuator,
                    shaft.iter().sum(),
                );
                record(&mut outputs, "sortie-fuel", &b.actuator, split.total_kg());
            }
        }
    }
    Ok(Evaluation { outputs })
}

/// P(A < B) over the rows, for every pair of architectures (ADMIRE's ideal actuator left out).
fn win_matrix(e: &Evaluation, kind: &str, actuators: &[String]) -> Vec<Vec<f64>> {
    actuators
        .iter()
        .map(|a| {
            actuators
                .iter()
                .map(|b| {
                    let (x, y) = (
                        &e.outputs[&format!("{kind}:{a}")],
                        &e.outputs[&format!("{kind}:{b}")],
                    );
                    x.iter().zip(y).filter(|(p, q)| p < q).count() as f64 / x.len() as f64
                })
                .collect()
        })
        .collect()
}

pub fn run(resources: &Path, a: UncertaintyArgs) -> Result<(), String> {
    a.on.check()?;
    let text =
        std::fs::read_to_string(&a.plan).map_err(|e| format!("{}: {e}", a.plan.display()))?;
    let plan: Plan = vsdeha::data_file::parse_toml(&a.plan, &text).map_err(|e| e.to_string())?;
    if !plan.base_samples.is_power_of_two() || plan.base_samples < 2 {
        return Err(format!(
            "{} line {}: base_samples must be a power of two (Sobol' sequence), got {}",
            a.plan.display(),
            line_of(&text, "base_samples"),
            plan.base_samples
        ));
    }
    let params = resolve(resources, &a.plan, &text, &plan)?;
    let summary = crate::trade::read_summary(&a.roll_turn, "roll-turn")?;
    let booked = booked(&summary, &a.roll_turn)?;
    let fuel_file = FuelFile::load(&resources.join(&plan.fuel))?;
    let scenario = summary["scenario"]
        .as_str()
        .ok_or("the roll-turn summary names no scenario")?;
    let condition = crate::trade::hour_condition(resources, &fuel_file, scenario)?;

    std::fs::create_dir_all(&a.out).map_err(|e| format!("{}: {e}", a.out.display()))?;
    let problem = serde_json::json!({
        "names": params.iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
        "bounds": params.iter().map(|p| p.range).collect::<Vec<_>>(),
        "base_samples": plan.base_samples,
        "seed": plan.seed,
    });
    let problem_path = a.out.join("problem.json");
    crate::write_file(&problem_path, &problem.to_string())?;
    let repo = crate::mission_sweep::repository(resources);
    let py = a
        .python
        .clone()
        .unwrap_or_else(|| crate::mission_sweep::python(&repo));
    let script = repo.join("scripts/uncertainty.py");
    let sample_path = a.out.join("sample.json");
    let started = std::time::Instant::now();
    let sample = run_python(
        &py,
        &script,
        &["sample", "--problem", &problem_path.to_string_lossy()],
        &sample_path,
    )?;
    let rows: Vec<Vec<f64>> =
        serde_json::from_value(sample["rows"].clone()).map_err(|e| e.to_string())?;
    let mission = match &a.mission {
        Some(path) => {
            let m = crate::trade::read_summary(path, "mission")?;
            Some((
                mission_booked(&m, path)?,
                crate::trade::mission_conditions(resources, &fuel_file, &m)?,
            ))
        }
        None => None,
    };
    let actuators: Vec<String> = booked.iter().map(|b| b.actuator.clone()).collect();
    let flights = fly(resources, &a, &plan, &params, &rows, &actuators)?;
    let evaluation = evaluate(
        resources,
        &params,
        &rows,
        Against {
            roll_turn: &booked,
            fuel_file: &fuel_file,
            condition: &condition,
            mission: mission.as_ref().map(|(m, c)| (m.as_slice(), c.as_slice())),
            flights: flights.as_ref(),
        },
    )?;
    let outputs_path = a.out.join("outputs.json");
    crate::write_file(
        &outputs_path,
        &serde_json::json!({ "outputs": evaluation.outputs }).to_string(),
    )?;
    let indices_path = a.out.join("indices.json");
    let indices = run_python(
        &py,
        &script,
        &[
            "analyze",
            "--problem",
            &problem_path.to_string_lossy(),
            "--outputs",
            &outputs_path.to_string_lossy(),
        ],
        &indices_path,
    )?;
    let wall = started.elapsed().as_secs_f64();
    report(
        &a,
        &plan,
        &params,
        (&rows, &evaluation, &indices["indices"]),
        wall,
        flights.as_ref(),
    )
}

/// The output kinds a run has, each with its label, unit and the scale to it.
fn kinds(e: &Evaluation) -> Vec<(&'static str, &'static str, &'static str, f64)> {
    let mut k = vec![
        ("energy", "roll-turn E(1 h) at the shaft", "kJ", 1e-3),
        ("fuel", "the fuel of that hour", "kg", 1.0),
    ];
    if e.outputs.keys().any(|k| k.starts_with("flown-")) {
        k.push(("flown-energy", "the flown mission at the shaft", "kJ", 1e-3));
        k.push(("flown-heat", "the flown mission's heat", "kJ", 1e-3));
    }
    if e.outputs.keys().any(|k| k.starts_with("sortie-")) {
        k.push(("sortie-energy", "the mission at the shaft", "kJ", 1e-3));
        k.push(("sortie-fuel", "the mission's fuel", "kg", 1.0));
    }
    k
}

/// `sampled`: the rows, their evaluation and its indices.
fn report(
    a: &UncertaintyArgs,
    plan: &Plan,
    params: &[Resolved],
    sampled: (&[Vec<f64>], &Evaluation, &serde_json::Value),
    wall_s: f64,
    flights: Option<&Flights>,
) -> Result<(), String> {
    let (rows, e, indices) = sampled;
    let actuators: Vec<String> = e
        .outputs
        .keys()
        .filter_map(|k| k.strip_prefix("energy:"))
        .map(String::from)
        .collect();
    println!(
        "{}: {} parameters, {} rows (N = {}, seed {}), {:.1} s",
        a.plan.display(),
        params.len(),
        rows.len(),
        plan.base_samples,
        plan.seed,
        wall_s
    );
    let flights_json = flights.map(|f| {
        // what one flight costs a worker here, and so what N workers would take
        let per_flight_s = f.workers.map(|w| f.wall_s * w as f64 / f.rows.len() as f64);
        println!(
            "  {} flights of {} on {}: {:.1} s of wall time",
            f.rows.len(),
            f.mission,
            f.engine,
            f.wall_s
        );
        if let Some(s) = per_flight_s {
            println!(
                "  {s:.2} s a flight a worker: on N workers these flights would take about {:.0} s ÷ N (an estimate)",
                s * f.rows.len() as f64
            );
        }
        serde_json::json!({
            "mission": f.mission,
            "flights": f.rows.len(),
            "engine": f.engine,
            "wall_clock_s": f.wall_s,
            "seconds_per_flight_per_worker": per_flight_s,
        })
    });
    println!("\nranges (each written beside its value in its data file):");
    for p in params {
        let flown = match &p.target {
            Target::Flown {
                parameter,
                actuators,
            } => format!("  flown as {parameter} by {}", actuators.join(", ")),
            _ => String::new(),
        };
        println!("  {:<72} [{}, {}]{flown}", p.name, p.range[0], p.range[1]);
    }
    let mut spreads: BTreeMap<&str, BTreeMap<String, Spread>> = BTreeMap::new();
    let mut matrices = BTreeMap::new();
    let mut top = BTreeMap::new();
    for (kind, label, unit, scale) in kinds(e) {
        println!("\n{label}, four elevons, {unit}: median [5 %, 95 %]");
        for act in &actuators {
            let s = spread(&e.outputs[&format!("{kind}:{act}")]);
            println!(
                "  {:<8} {:>10.2} [{:>9.2}, {:>9.2}]",
                act,
                s.median * scale,
                s.p5 * scale,
                s.p95 * scale
            );
            spreads.entry(kind).or_default().insert(act.clone(), s);
        }
        let m = win_matrix(e, kind, &actuators);
        println!("  P(row less than column):");
        print!("  {:<8}", "");
        for b in &actuators {
            print!(" {b:>7}");
        }
        println!();
        for (act, row) in actuators.iter().zip(&m) {
            print!("  {act:<8}");
            for (b, p) in actuators.iter().zip(row) {
                if b == act {
                    print!(" {:>7}", "—");
                } else {
                    print!(" {p:>7.3}");
                }
            }
            println!();
        }
        matrices.insert(kind, m);
        println!("  the three largest total Sobol indices (first-order in brackets):");
        for act in &actuators {
            let key = format!("{kind}:{act}");
            let ix = &indices[&key];
            let st: Vec<f64> = serde_json::from_value(ix["ST"].clone()).unwrap_or_default();
            let s1: Vec<f64> = serde_json::from_value(ix["S1"].clone()).unwrap_or_default();
            let mut order: Vec<usize> = (0..st.len()).collect();
            order.sort_by(|&i, &j| st[j].total_cmp(&st[i]));
            let best: Vec<String> = order
                .iter()
                .take(3)
                .filter(|&&i| st[i] >= 0.005)
                .map(|&i| format!("{} {:.2} ({:.2})", short(&params[i].name), st[i], s1[i]))
                .collect();
            let rest = if best.len() < 3 {
                " (no other above 0.005)"
            } else {
                ""
            };
            println!("    {act:<8} {}{rest}", best.join("; "));
            top.insert(key, best);
        }
        // charts: the spread, and the total indices of the parameters that move some
        // architecture's output by 1 % or more
        let groups: Vec<crate::plots::BarGroup> = actuators
            .iter()
            .map(|act| {
                let s = &spreads[kind][act];
                crate::plots::BarGroup {
                    name: act,
                    values: vec![s.p5 * scale, s.median * scale, s.p95 * scale],
                }
            })
            .collect();
        let _ = crate::plots::bar_chart(
            &a.out.join(format!("{kind}-spread")),
            &format!("{label}: 5 %, median, 95 %"),
            unit,
            &["5 %", "median", "95 %"],
            &groups,
        );
        let st = |i: usize, act: &str| {
            indices[format!("{kind}:{act}")]["ST"][i]
                .as_f64()
                .unwrap_or(0.0)
        };
        let shown: Vec<(usize, String)> = (0..params.len())
            .filter(|&i| actuators.iter().any(|act| st(i, act) >= 0.01))
            .map(|i| {
                // the table's first five letters and the key's first eight: the chart's labels
                let key = short(&params[i].name);
                let mut parts = key.rsplit('.');
                let last: String = parts.next().unwrap_or("").chars().take(8).collect();
                let table: String = parts.next().unwrap_or("").chars().take(5).collect();
                (
                    i,
                    if table.is_empty() {
                        last
                    } else {
                        format!("{table}.{last}")
                    },
                )
            })
            .collect();
        let groups: Vec<crate::plots::BarGroup> = shown
            .iter()
            .map(|(i, n)| crate::plots::BarGroup {
                name: n,
                values: actuators.iter().map(|act| st(*i, act).max(1e-4)).collect(),
            })
            .collect();
        let series: Vec<&str> = actuators.iter().map(String::as_str).collect();
        let _ = crate::plots::bar_chart(
            &a.out.join(format!("{kind}-total-indices")),
            &format!("{label}: total Sobol indices"),
            "S_T",
            &series,
            &groups,
        );
    }
    // every row with its values and outputs
    let mut csv = params
        .iter()
        .map(|p| p.name.clone())
        .collect::<Vec<_>>()
        .join(",");
    for k in e.outputs.keys() {
        csv += &format!(",{k}");
    }
    csv += "\n";
    for (i, row) in rows.iter().enumerate() {
        let mut line: Vec<String> = row.iter().map(|x| x.to_string()).collect();
        line.extend(e.outputs.values().map(|v| v[i].to_string()));
        csv += &line.join(",");
        csv += "\n";
    }
    crate::write_file(&a.out.join("cases.csv"), &csv)?;
    let json = serde_json::json!({
        "plan": a.plan,
        "description": plan.description,
        "rows": rows.len(),
        "wall_clock_s": wall_s,
        "flights": flights_json,
        "parameters": params.iter().map(|p| serde_json::json!({"name": p.name, "range": p.range})).collect::<Vec<_>>(),
        "spread": spreads,
        "actuators": actuators,
        "p_less": matrices,
        "indices": indices,
        "top_total_indices": top,
    });
    crate::write_file(
        &a.out.join("uncertainty.json"),
        &serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?,
    )?;
    println!(
        "\nwrote {0}/uncertainty.json, cases.csv, and per output its spread and total indices (PNG, SVG)",
        a.out.display()
    );
    Ok(())
}

/// A parameter's name without its file.
fn short(name: &str) -> String {
    name.rsplit(':').next().unwrap_or(name).to_string()
}
