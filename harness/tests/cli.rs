//! The `vsdeha` command as a user meets it: a user's mistake (a bad argument, file or FMU)
//! ends with exit code 2 and one line naming what was wrong, never a panic or a backtrace; the
//! design tool writes what the book says it writes.

mod common;

use common::{repo, resources, vsdeha};
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
    common::scratch("cli", name)
}

/// Exit code 2 and a message on standard error containing every one of `expected`, with no
/// panic and no backtrace.
fn refused(args: &[&str], expected: &[&str]) -> String {
    let out = vsdeha(args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    for e in expected {
        assert!(err.contains(e), "{args:?}: '{e}' not in: {err}");
    }
    for never in ["panicked", "backtrace", "RUST_BACKTRACE"] {
        assert!(!err.contains(never), "{args:?}: {err}");
    }
    err
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn no_subcommand_or_an_unknown_flag_prints_the_usage() {
    refused(&[], &["Usage"]);
    refused(&["bench", "--bogus"], &["--bogus", "Usage"]);
    refused(&["frobnicate"], &["frobnicate"]);
}

#[test]
fn bench_refuses_a_missing_file_an_unknown_key_and_an_unknown_case() {
    let d = scratch("bench");
    let missing = d.join("missing.toml");
    refused(
        &["bench", "--scenario", path(&missing), "--out", path(&d)],
        &["vsdeha: ", "missing.toml"],
    );
    let text = std::fs::read_to_string(resources().join("scenarios/bench-fig7-1.toml")).unwrap();
    let bad = text.replace(
        "duration_s = 110.0\n",
        "duration_s = 110.0\nduration_min = 2.0\n",
    );
    let line = bad
        .lines()
        .position(|l| l.starts_with("duration_min"))
        .unwrap()
        + 1;
    let file = d.join("unknown-key.toml");
    std::fs::write(&file, &bad).unwrap();
    refused(
        &["bench", "--scenario", path(&file), "--out", path(&d)],
        &["duration_min", &format!("line {line}")],
    );
    let negative = text.replace("duration_s = 110.0\n", "duration_s = -1.0\n");
    std::fs::write(&file, negative).unwrap();
    refused(
        &["bench", "--scenario", path(&file), "--out", path(&d)],
        &["duration_s", "positive"],
    );
    refused(
        &[
            "bench",
            "--scenario",
            path(&resources().join("scenarios/bench-fig7-1.toml")),
            "--case",
            "no-such-case",
            "--out",
            path(&d),
        ],
        &["no case named 'no-such-case'"],
    );
}

#[test]
fn an_unknown_fmu_is_named_with_the_ones_there_are() {
    refused(
        &["model-description", "--model", "nope"],
        &["no FMU named 'nope'", "vsdeha"],
    );
    refused(&["fuzz", "--fmu", "nope"], &["no FMU named 'nope'"]);
    let d = scratch("package");
    refused(
        &[
            "package",
            "--library",
            path(&d.join("libnothing.so")),
            "--out",
            path(&d),
        ],
        &["libnothing.so"],
    );
}

#[test]
fn roll_turn_refuses_bad_steps_actuators_and_sweep_ranges_before_flying() {
    let d = scratch("roll-turn");
    refused(
        &["roll-turn", "--step-ms", "0", "--out", path(&d)],
        &["--step-ms 0", "(0, 10] ms"],
    );
    refused(
        &["roll-turn", "--actuator", "nope", "--out", path(&d)],
        &["actuator 'nope'", "neither an FMU this project packages"],
    );
    // a file that is not an FMU
    let readme = repo().join("README.md");
    refused(
        &["roll-turn", "--actuator", path(&readme), "--out", path(&d)],
        &["README.md"],
    );
    // the sweep's ranges are checked before anything is flown: nothing is written
    refused(
        &[
            "roll-turn",
            "--actuator",
            "nope",
            "--sweep",
            "--sweep-leakage-lpm",
            "7",
            "--out",
            path(&d),
        ],
        &["--sweep-leakage-lpm 7", "[0, 6] L/min"],
    );
    refused(
        &[
            "roll-turn",
            "--sweep",
            "--sweep-supply-mpa",
            "2",
            "--out",
            path(&d),
        ],
        &["--sweep-supply-mpa 2", "(2, 50] MPa"],
    );
    assert!(!d.join("summary.json").exists());
}

/// Ranges the tools cannot use are refused before any work: the pump maps' speed range, the
/// timing's repetitions, a design requirements file that is not there.
#[test]
fn pumps_timing_and_design_refuse_what_they_cannot_use() {
    refused(
        &[
            "pumps",
            "--dry-run",
            "--min-rpm",
            "1700",
            "--max-rpm",
            "1610",
        ],
        &["--min-rpm 1700", "0 < min < max"],
    );
    refused(
        &["pumps", "--dry-run", "--min-rpm", "NaN"],
        &["--min-rpm NaN"],
    );
    refused(&["timing", "--repeat", "0"], &["--repeat 0"]);
    let d = scratch("design-missing");
    refused(
        &[
            "design-dhp",
            "--requirements",
            path(&d.join("none.toml")),
            "--database",
            path(&resources().join("pumps/database/azpw-like")),
            "--out",
            path(&d),
        ],
        &["none.toml"],
    );
}

#[test]
fn aircraft_refuses_a_mach_or_alpha_outside_the_tables() {
    refused(&["aircraft", "--mach", "2"], &["--mach 2", "Mach"]);
    refused(&["aircraft", "--alpha", "45"], &["--alpha 45", "α"]);
}

/// A resources folder whose sizing duty has a negative margin: `vsdeha sizing` names the file
/// and the field.
#[test]
fn sizing_names_a_bad_duty_field() {
    let d = scratch("sizing");
    std::fs::create_dir_all(d.join("sizing")).unwrap();
    let duty = std::fs::read_to_string(resources().join("sizing/elevon.toml")).unwrap();
    std::fs::write(
        d.join("sizing/elevon.toml"),
        duty.replace("margin = 1.5", "margin = -1.5"),
    )
    .unwrap();
    refused(
        &["--resources", path(&d), "sizing"],
        &["elevon.toml", "margin"],
    );
}

/// The sweep's grid: every supply (outer) with every leakage (inner), named by both, the piston
/// resized per supply by §5.2: A = F_d / (⅔·(p_s − p_r)), F_d 35 080.5 N, p_r 1 MPa — 2.6310e-3
/// m² at 21 MPa, 1.5477e-3 m² at 35 MPa.
#[test]
fn the_sweep_grid_resizes_the_piston_per_supply() {
    let duty =
        vsdeha_harness::sizing::ElevonDuty::load(&resources().join("sizing/elevon.toml")).unwrap();
    let g = vsdeha_harness::sweep::grid(&duty, &[21.0, 35.0], &[0.1, 0.5]);
    let names: Vec<&str> = g.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "sha_21MPa_0.1Lpm",
            "sha_21MPa_0.5Lpm",
            "sha_35MPa_0.1Lpm",
            "sha_35MPa_0.5Lpm"
        ]
    );
    for (v, by_hand) in g.iter().zip([2.6310e-3, 2.6310e-3, 1.5477e-3, 1.5477e-3]) {
        assert!(
            (v.piston_area_m2 / by_hand - 1.0).abs() < 1e-4,
            "{}: {}",
            v.name,
            v.piston_area_m2
        );
    }
}

/// `vsdeha design-dhp` on Appendix B writes the ranking (one row a candidate, by average
/// efficiency, rank 1 first), the summary with the same candidates, and each candidate's maps
/// and heat-maps (PNG and SVG).
#[test]
fn design_dhp_writes_its_ranking_summary_maps_and_heat_maps() {
    let d = scratch("design");
    let out = vsdeha(&[
        "design-dhp",
        "--requirements",
        path(&resources().join("design/appendix-b.toml")),
        "--database",
        path(&resources().join("pumps/database/azpw-like")),
        "--out",
        path(&d),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut ranking = csv::Reader::from_path(d.join("ranking.csv")).unwrap();
    let header = ranking.headers().unwrap().clone();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (rank, eff) = (col("rank"), col("average_efficiency"));
    let rows: Vec<csv::StringRecord> = ranking.records().map(|r| r.unwrap()).collect();
    assert_eq!(rows.len(), 7, "Appendix B's seven candidates");
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r[rank], (k + 1).to_string());
    }
    let effs: Vec<f64> = rows.iter().map(|r| r[eff].parse().unwrap()).collect();
    assert!(effs.windows(2).all(|w| w[0] >= w[1]), "{effs:?}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["candidates"].as_array().unwrap().len(), 7);
    let dirs: Vec<PathBuf> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir())
        .collect();
    assert_eq!(dirs.len(), 7, "{dirs:?}");
    for dir in &dirs {
        for file in [
            "maps/spec.json",
            "maps/selection.csv",
            "maps/speed_rpm.csv",
            "maps/efficiency.csv",
            "selection.png",
            "selection.svg",
            "efficiency.png",
            "efficiency.svg",
        ] {
            assert!(dir.join(file).is_file(), "{}: {file}", dir.display());
        }
    }
}

/// `vsdeha motor` prints the elevon PMSM as scaled from its reference: l* = (48/200)^(1/3.5) =
/// 0.6652, and a winding whose back-EMF at the rated 185 rad/s is 85 % of 270 V/√3; a motor
/// file whose pole pairs are zero is refused, naming the file and the field.
#[test]
fn motor_prints_the_scaled_machine_and_refuses_a_bad_file() {
    let out = vsdeha(&["motor", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let m = &v["machine"];
    let l = m["length_scale"].as_f64().unwrap();
    // by hand: (48 / 200)^(1/3.5) = exp(ln 0.24 / 3.5) = exp(−0.40775) = 0.66515
    assert!((l - 0.66515).abs() < 1e-5, "{l}");
    // 85 % of 270 V / √3 = 0.85 × 155.885 V = 132.50 V at 185 rad/s
    let emf = m["pole_pairs"].as_f64().unwrap() * m["flux_linkage_wb"].as_f64().unwrap() * 185.0;
    assert!((emf - 132.50).abs() < 0.01, "{emf} V");
    let dir = scratch("motor");
    let copy = dir.join("resources");
    std::fs::create_dir_all(copy.join("motor")).unwrap();
    let text = std::fs::read_to_string(resources().join("motor/pmsm-elevon.toml")).unwrap();
    std::fs::write(
        copy.join("motor/pmsm-elevon.toml"),
        text.replace("pole_pairs = 4 ", "pole_pairs = 0 "),
    )
    .unwrap();
    refused(
        &["--resources", path(&copy), "motor"],
        &["pmsm-elevon.toml", "winding.pole_pairs"],
    );
}

#[test]
fn the_response_commands_refuse_a_bad_requirement_file_and_bad_arguments() {
    let d = scratch("response");
    let text =
        std::fs::read_to_string(resources().join("requirements/elevon-actuator.toml")).unwrap();
    let bad = text.replace("[step]\n", "[step]\nrise_time_s = 0.1\n");
    let line = bad
        .lines()
        .position(|l| l.starts_with("rise_time_s"))
        .unwrap()
        + 1;
    let file = d.join("unknown-key.toml");
    std::fs::write(&file, &bad).unwrap();
    for cmd in ["step-response", "frequency-response"] {
        refused(
            &[cmd, "--requirement", path(&file), "--out", path(&d)],
            &["rise_time_s", &format!("line {line}")],
        );
    }
    let negative = text.replace("time_to_5pct_max_s = 0.17", "time_to_5pct_max_s = -0.17");
    std::fs::write(&file, negative).unwrap();
    refused(
        &[
            "step-response",
            "--requirement",
            path(&file),
            "--out",
            path(&d),
        ],
        &["step.time_to_5pct_max_s", "positive"],
    );
    let surface = text.replace("surface = \"LOE\"", "surface = \"RUD\"");
    std::fs::write(&file, surface).unwrap();
    refused(
        &[
            "step-response",
            "--requirement",
            path(&file),
            "--out",
            path(&d),
        ],
        &["load.surface 'RUD'", "LOE"],
    );
    refused(
        &["step-response", "--step-ms", "0", "--out", path(&d)],
        &["--step-ms 0"],
    );
    refused(
        &[
            "step-response",
            "--stiffness-nm-per-rad=-5",
            "--out",
            path(&d),
        ],
        &["--stiffness-nm-per-rad -5", "≥ 0"],
    );
    refused(
        &[
            "step-response",
            "--surface-inertia-kg-m2=nan",
            "--out",
            path(&d),
        ],
        &["--surface-inertia-kg-m2 NaN", "≥ 0"],
    );
    refused(
        &[
            "frequency-response",
            "--frequency-hz",
            "200",
            "--out",
            path(&d),
        ],
        &["--frequency-hz 200", "a tenth"],
    );
    refused(
        &["step-response", "--actuator", "nope", "--out", path(&d)],
        &["actuator 'nope'"],
    );
}

#[test]
fn failures_refuses_an_unknown_surface_fault_or_severity_before_flying() {
    let d = scratch("failures-refused");
    let out = path(&d);
    refused(
        &["failures", "--surface", "XYZ", "--out", out],
        &["--surface XYZ", "LOE"],
    );
    refused(
        &["failures", "--fault-time-s", "100", "--out", out],
        &["--fault-time-s 100", "within the flight"],
    );
    refused(
        &[
            "failures",
            "--actuator",
            "sha",
            "--fault",
            "nope",
            "--out",
            out,
        ],
        &["--fault nope", "supply_lost"],
    );
    refused(
        &[
            "failures",
            "--actuator",
            "sha",
            "--fault",
            "spool_jammed=5",
            "--out",
            out,
        ],
        &["spool_jammed=5", "outside"],
    );
    refused(
        &[
            "failures",
            "--actuator",
            "sha",
            "--fault",
            "spool_jammed=x",
            "--out",
            out,
        ],
        &["'x' is not a number"],
    );
    assert!(!d.join("fmea.json").exists());
}

#[test]
fn mission_refuses_a_missing_file_and_an_unknown_manoeuvre_before_flying() {
    let d = scratch("mission-refused");
    let out = path(&d);
    refused(
        &["mission", "--mission", "nowhere.toml", "--out", out],
        &["nowhere.toml"],
    );
    let text = std::fs::read_to_string(resources().join("missions/short.toml")).unwrap();
    let bad = d.join("bad.toml");
    std::fs::write(&bad, text.replacen("\"roll-360\"", "\"loop\"", 1)).unwrap();
    refused(
        &["mission", "--mission", path(&bad), "--out", out],
        &["bad.toml", "line", "'loop' is not in", "roll-360"],
    );
    assert!(!d.join("summary.json").exists());
}

#[test]
fn sweep_mission_and_tradeoff_refuse_a_missing_plan_bad_engines_and_thread_counts() {
    refused(&["sweep"], &["--plan"]);
    refused(
        &["sweep", "--plan", "no/such/plan.toml"],
        &["no/such/plan.toml"],
    );
    refused(
        &[
            "sweep",
            "--plan",
            "resources/sweeps/short.toml",
            "--workers",
            "2",
        ],
        &["--engine dask"],
    );
    refused(
        &[
            "sweep",
            "--plan",
            "resources/sweeps/short.toml",
            "--engine",
            "dask",
            "--workers",
            "2",
            "--scheduler",
            "tcp://localhost:8786",
        ],
        &["--workers", "--scheduler"],
    );
    refused(
        &[
            "sweep",
            "--plan",
            "resources/sweeps/short.toml",
            "--engine",
            "ray",
        ],
        &["ray"],
    );
    refused(&["mission", "--elevon-threads", "0"], &["--elevon-threads"]);
    refused(&["mission", "--elevon-threads", "5"], &["--elevon-threads"]);
    // the trade-off's engine flags run its --mission flights: without one they are refused
    // before anything is flown
    for flags in [
        &["--engine", "dask"][..],
        &["--workers", "2"],
        &["--scheduler", "tcp://localhost:8786"],
    ] {
        let args: Vec<&str> = ["tradeoff"].iter().chain(flags).copied().collect();
        refused(&args, &["--mission"]);
    }
}

/// The FMU library is found beside the program and never rebuilt; one named with
/// `--fmu-library` that is missing, or is not this project's build, is refused naming it, and
/// nothing is packaged.
#[test]
fn a_missing_or_foreign_fmu_library_is_refused_by_name() {
    let dir = scratch("library");
    let missing = dir.join("libnone.so");
    refused(
        &[
            "--fmu-library",
            path(&missing),
            "package",
            "--out",
            path(&dir.join("a")),
        ],
        &["libnone.so", "missing", "cargo build --release"],
    );
    let foreign = dir.join("libforeign.so");
    std::fs::write(&foreign, b"\x7fELF not ours").unwrap();
    refused(
        &[
            "--fmu-library",
            path(&foreign),
            "package",
            "--out",
            path(&dir.join("b")),
        ],
        &["libforeign.so", "not this project's FMU library"],
    );
    assert!(!dir.join("a").exists() && !dir.join("b").exists());
}
