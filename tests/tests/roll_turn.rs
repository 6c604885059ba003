//! The roll-turn comparison of §7.4.1 as `vsdeha roll-turn` runs it: every actuator FMU the
//! project packages (ADMIRE's ideal actuator, the VSDEHA, the EHA, the SHA, the DHA and the
//! DEHA) on the four elevons, flown once for all the tests of this file.

use std::path::PathBuf;
use std::sync::OnceLock;
use vsdeha_harness::roll_turn::{run, RunSummary};
use vsdeha_tests::{resources, roll_turn_args};

const ACTUATORS: [&str; 6] = ["ideal", "vsdeha", "eha", "sha", "dha", "deha"];

fn comparison() -> &'static (Vec<RunSummary>, PathBuf) {
    static RUNS: OnceLock<(Vec<RunSummary>, PathBuf)> = OnceLock::new();
    RUNS.get_or_init(|| {
        let out = vsdeha_harness::scratch::path("roll-turn-test").expect("a scratch folder");
        let args = roll_turn_args(
            &ACTUATORS,
            resources().join("scenarios/roll-turn.toml"),
            out.clone(),
        );
        (run(&resources(), args).expect("every run completes"), out)
    })
}

fn run_of(name: &str) -> &'static RunSummary {
    comparison()
        .0
        .iter()
        .find(|r| r.actuator == name)
        .unwrap_or_else(|| panic!("no run '{name}'"))
}

fn loe_hydraulic(name: &str) -> f64 {
    run_of(name).surfaces["LOE"]
        .energy_hydraulic_input_j
        .expect("hydraulic input")
}

/// The manoeuvre is flown with every architecture: bank within 10° of the 60° target, altitude
/// within 100 m, wings level at the end; the files and charts are written.
#[test]
fn every_architecture_completes_the_roll_turn() {
    let (runs, out) = comparison();
    assert_eq!(runs.len(), ACTUATORS.len());
    for r in runs {
        assert!(
            (r.max_bank_deg - 60.0).abs() <= 10.0,
            "{}: bank {}°",
            r.actuator,
            r.max_bank_deg
        );
        assert!(
            r.altitude_dev_m <= 100.0,
            "{}: altitude off by {} m",
            r.actuator,
            r.altitude_dev_m
        );
        for code in ["LOE", "LIE", "RIE", "ROE"] {
            let s = &r.surfaces[code];
            assert!(
                s.energy_hydraulic_input_j.is_some() && s.energy_electrical_j.is_some(),
                "{} {code}: both energies reported",
                r.actuator
            );
        }
    }
    let mut files = vec![
        "summary.json".to_string(),
        "energy_comparison.png".into(),
        "energy_comparison.svg".into(),
        "loe_event_overlay.png".into(),
        "loe_event_overlay.svg".into(),
    ];
    files.extend(ACTUATORS.iter().map(|a| format!("{a}/timeseries.csv")));
    for file in files {
        assert!(out.join(&file).is_file(), "{file} written");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let loe = &json["runs"][0]["surfaces"]["LOE"];
    for key in [
        "energy_hydraulic_input_j",
        "energy_electrical_j",
        "ratio_to_sha_hydraulic",
        "ratio_to_sha_electrical",
        "overshoot_pct",
        "response_time_s",
        "rms_error_deg",
        "peak_hinge_moment_nm",
    ] {
        assert!(loe.get(key).is_some(), "summary.json lacks {key}");
    }
}

/// 4.4 s after the roll-out the aircraft is back within 3° of wings level, with every
/// architecture that tracks its elevon commands (the EHA's below).
#[test]
fn the_aircraft_ends_wings_level() {
    for r in comparison().0.iter().filter(|r| r.actuator != "eha") {
        assert!(
            r.final_bank_deg.abs() <= 3.0,
            "{}: ends at {}° of bank",
            r.actuator,
            r.final_bank_deg
        );
    }
}

/// With the elevon EHA (its position loop designed to the elevon requirement, its pump the
/// 16 cm³/rev the Ch. 4 method designs for the elevon, on the elevon PMSM) the elevons track
/// within RMS 0.43–0.47° over the four (1.05–1.26° with App. A's bench PI), and the aircraft
/// ends within 3° of wings level; the LOE responds to its event in 0.228 s (never with the PI).
#[test]
fn the_aircraft_ends_wings_level_with_the_eha() {
    let r = run_of("eha");
    assert!(
        r.final_bank_deg.abs() <= 3.0,
        "ends at {}° of bank",
        r.final_bank_deg
    );
    for (code, s) in &r.surfaces {
        assert!(
            (0.42..=0.48).contains(&s.rms_error_deg),
            "{code}: RMS {:.3}°",
            s.rms_error_deg
        );
    }
    let response = r.surfaces["LOE"].response_time_s.expect("the LOE responds");
    assert!(
        (0.21..=0.245).contains(&response),
        "LOE response {response:.3} s"
    );
}

/// A pin of the definition, not evidence: `ratio_to_sha_*` is the energy over the SHA's on the
/// same surface and `saving_vs_sha_*` its inverse, as the book's table reads them.
#[test]
fn ratio_definition_pin() {
    let sha = &run_of("sha").surfaces["LIE"];
    for name in ["vsdeha", "dha", "deha"] {
        let s = &run_of(name).surfaces["LIE"];
        let (e, e_sha) = (
            s.energy_hydraulic_input_j.unwrap(),
            sha.energy_hydraulic_input_j.unwrap(),
        );
        assert_eq!(s.ratio_to_sha_hydraulic, Some(e / e_sha), "{name}");
        assert_eq!(s.saving_vs_sha_hydraulic, Some(e_sha / e), "{name}");
    }
    assert_eq!(sha.ratio_to_sha_electrical, Some(1.0));
}

/// The sizing duty is this run's: `resources/sizing/elevon.toml`'s peak hinge moment is the
/// largest of the four elevons' with ADMIRE's ideal actuator (the LIE), to the file's whole
/// newton-metres, and the other three are the ones its comment gives.
#[test]
fn the_sizing_duty_is_the_ideal_actuators_peak_hinge_moment() {
    let duty = vsdeha_harness::sizing::ElevonDuty::load(&resources().join("sizing/elevon.toml"))
        .expect("duty loads");
    let ideal = &run_of("ideal").surfaces;
    let (code, peak) = ideal
        .iter()
        .map(|(c, s)| (c.as_str(), s.peak_hinge_moment_nm))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    assert_eq!(code, "LIE");
    assert!(
        (peak - duty.peak_hinge_moment_nm).abs() <= 0.5,
        "the run's peak {peak:.2} N·m, the sizing file's {} N·m",
        duty.peak_hinge_moment_nm
    );
    for (code, stated) in [("RIE", 967.0), ("LOE", 655.0), ("ROE", 511.0)] {
        let p = ideal[code].peak_hinge_moment_nm;
        assert!(
            (p - stated).abs() <= 0.5,
            "{code}: {p:.2} N·m, the file says {stated}"
        );
    }
}

/// Our figures beside the three misses below, each within ±2 % (a change that moves one fails
/// here, and the book's roll-turn table moves with it): LOE hydraulic input over forward
/// power SHA 4394 J, DHA 2965 J, DEHA 687 J, VSDEHA 95.8 J; savings DHA 1.48×, DEHA 6.40×,
/// VSDEHA 45.9×.
#[test]
fn loe_energies_and_savings_pin() {
    for (name, joules, saving) in [
        ("sha", 4394.0, 1.0),
        ("dha", 2965.0, 1.482),
        ("deha", 686.9, 6.397),
        ("vsdeha", 95.8, 45.86),
    ] {
        let e = loe_hydraulic(name);
        let s = run_of(name).surfaces["LOE"]
            .saving_vs_sha_hydraulic
            .unwrap();
        assert!((e / joules - 1.0).abs() <= 0.02, "{name}: {e:.1} J");
        assert!((s / saving - 1.0).abs() <= 0.02, "{name}: {s:.2}×");
    }
}

/// §7.4.1's ordering, where the model holds it: the SHA's hydraulic input (null leakage at a
/// constant supply, throttling in the valve) above every digital actuator's, and the VSDEHA's
/// (flow on demand, variable speed) below them all.
#[test]
fn sha_spends_most_and_the_vsdeha_least() {
    let (sha, dha, deha, vsdeha) = (
        loe_hydraulic("sha"),
        loe_hydraulic("dha"),
        loe_hydraulic("deha"),
        loe_hydraulic("vsdeha"),
    );
    assert!(
        sha > dha && sha > deha,
        "SHA {sha:.0} J, DHA {dha:.0} J, DEHA {deha:.0} J"
    );
    assert!(
        vsdeha < dha && vsdeha < deha,
        "VSDEHA {vsdeha:.0} J, DHA {dha:.0} J, DEHA {deha:.0} J"
    );
}

/// The thesis's DHA spends more than its DEHA (3.5× against 9.5× less than the SHA). Ours: the
/// DHA 2965 J, the DEHA 586 J on LOE — every force-level switch of the DHA throttles its lines,
/// while the DEHA's velocity levels take what the move needs.
#[test]
fn dha_spends_more_than_the_deha() {
    let (dha, deha) = (loe_hydraulic("dha"), loe_hydraulic("deha"));
    assert!(dha > deha, "DHA {dha:.0} J, DEHA {deha:.0} J");
}

/// Each LOE saving against the SHA within a factor of two of the thesis's (DHA 3.5×, DEHA 9.5×)
/// at the nominal SHA (0.5 L/min null leakage, 21 MPa). Ours: DHA 1.5×, DEHA 6.4× — the DEHA
/// now within, the DHA 2.4 times short (the book, "The roll-turn comparison").
#[test]
#[ignore = "miss: DHA 1.5× (thesis 3.5×) on the LOE; DEHA 6.4× (thesis 9.5×) is within"]
fn digital_savings_within_a_factor_of_two_of_the_thesis() {
    for (name, thesis) in [("dha", 3.5), ("deha", 9.5)] {
        let saving = run_of(name).surfaces["LOE"]
            .saving_vs_sha_hydraulic
            .unwrap();
        assert!(
            saving / thesis <= 2.0 && thesis / saving <= 2.0,
            "{name}: {saving:.1}× against the thesis's {thesis}×"
        );
    }
}

/// The VSDEHA's saving, 22× in the thesis. Ours: 45.9× with the elevon pump the Ch. 4 method
/// designs, 2.08 times the thesis's; the SHA's 0.5 L/min null leakage alone costs 3.2 kJ of its
/// 4.4 kJ (the book, "The roll-turn comparison", and the sweep).
#[test]
#[ignore = "miss: 45.9× against the thesis's 22× (2.08 times)"]
fn vsdeha_saving_within_a_factor_of_two_of_the_thesis() {
    let saving = run_of("vsdeha").surfaces["LOE"]
        .saving_vs_sha_hydraulic
        .unwrap();
    assert!(
        (saving / 22.0) <= 2.0 && 22.0 / saving <= 2.0,
        "{saving:.1}×"
    );
}

/// The comparison at one boundary, LOE at the engine shaft, each within ±2 % (the book's lead
/// table): standby W and motion J, ideal 0.1 / 54, VSDEHA 54.5 / 1104, EHA 25.3 / 298,
/// SHA 397.7 / 1216, DHA 282.4 / 3005, DEHA 342.8 / 3298, the electronics' housekeeping in.
#[test]
fn loe_standby_and_motion_at_the_engine_shaft_pin() {
    for (name, standby, motion) in [
        ("vsdeha", 54.5, 1104.0),
        ("eha", 25.3, 298.0),
        ("sha", 397.7, 1216.0),
        ("dha", 282.4, 3005.0),
        ("deha", 342.8, 3298.0),
    ] {
        let s = &run_of(name).surfaces["LOE"];
        let p = s.standby_power_w.engine_shaft.expect("standby");
        let m = s.motion_energy_j.engine_shaft.expect("motion");
        assert!(
            (p / standby - 1.0).abs() <= 0.02,
            "{name}: standby {p:.1} W"
        );
        assert!((m / motion - 1.0).abs() <= 0.02, "{name}: motion {m:.0} J");
    }
    let ideal = &run_of("ideal").surfaces["LOE"];
    assert!(ideal.standby_power_w.engine_shaft.unwrap() < 0.5);
    assert!((ideal.motion_energy_j.engine_shaft.unwrap() / 54.0 - 1.0).abs() <= 0.02);
}

/// The summary carries the comparison's keys: the energy window's length at the top; per run
/// and surface standby power and motion energy at the three boundaries, the motion of each of
/// the scenario's manoeuvres, the energy drawn at the engine shaft, returned, the heat and the
/// peak power; each actuator's lines of the elevon requirement met.
#[test]
fn summary_json_has_the_boundary_keys() {
    let (_, out) = comparison();
    let text = std::fs::read_to_string(out.join("summary.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert!((v["duration_s"].as_f64().unwrap() - 18.0).abs() < 1e-12);
    for run in v["runs"].as_array().unwrap() {
        for code in ["LOE", "LIE", "RIE", "ROE"] {
            let s = &run["surfaces"][code];
            for key in ["standby_power_w", "motion_energy_j"] {
                for boundary in ["engine_shaft", "electrical", "hydraulic_input"] {
                    assert!(s[key][boundary].is_number(), "{key}.{boundary} of {code}");
                }
            }
            let events = s["motion_events"].as_array().unwrap();
            let names: Vec<&str> = events.iter().map(|e| e["name"].as_str().unwrap()).collect();
            assert_eq!(names, ["roll-in", "turn", "roll-out"]);
            for key in ["energy_engine_shaft_j", "energy_returned_j", "peak_power_w"] {
                assert!(s[key].is_number(), "{key} of {code}");
            }
            assert!(s["heat_j"]["fluid"].is_number() && s["heat_j"]["electronics"].is_number());
        }
    }
    // each actuator against the requirement's seven step, rate and stiffness lines and its five
    // frequency points
    let lines = v["requirement"]["actuators"].as_array().unwrap();
    assert_eq!(lines.len(), ACTUATORS.len());
    for l in lines {
        let (met, of) = (l["met"].as_u64().unwrap(), l["lines"].as_u64().unwrap());
        assert_eq!(of, 12, "{l}");
        assert_eq!(
            met + l["missed"].as_array().unwrap().len() as u64,
            of,
            "{l}"
        );
    }
}

/// The same roll-turn flown twice as long (36 s: 18 s more of trimmed level flight after the
/// roll-out), every actuator, once for the tests below; LOE engine-shaft energy of each run.
fn longer_flight() -> &'static Vec<RunSummary> {
    static RUNS: OnceLock<Vec<RunSummary>> = OnceLock::new();
    RUNS.get_or_init(|| {
        let text = std::fs::read_to_string(resources().join("scenarios/roll-turn.toml")).unwrap();
        let dir = vsdeha_harness::scratch::path("roll-turn-36").expect("a scratch folder");
        std::fs::create_dir_all(&dir).unwrap();
        let scenario = dir.join("roll-turn-36.toml");
        std::fs::write(
            &scenario,
            text.replace("duration_s = 18.0", "duration_s = 36.0"),
        )
        .unwrap();
        let args = roll_turn_args(&ACTUATORS, scenario, dir.join("out"));
        run(&resources(), args).expect("every run completes")
    })
}

/// E(T) = motion + standby·T from the 18 s flight against the 36 s flight's own engine-shaft
/// energy on the LOE, (predicted, flown) J.
fn predicted_and_flown(name: &str) -> (f64, f64) {
    let s = &run_of(name).surfaces["LOE"];
    let long = longer_flight().iter().find(|r| r.actuator == name).unwrap();
    let t = 36.0 - 1e-3;
    let predicted =
        s.motion_energy_j.engine_shaft.unwrap() + s.standby_power_w.engine_shaft.unwrap() * t;
    (
        predicted,
        long.surfaces["LOE"].energy_engine_shaft_j.unwrap(),
    )
}

/// Standby and motion measured on the 18 s flight predict the energy a flight twice as long
/// draws at the engine shaft, within 2 % (LOE): ideal +1.9 %, SHA +0.4 %, DHA +0.3 %, DEHA
/// −0.7 %.
#[test]
fn standby_and_motion_predict_a_flight_twice_as_long() {
    for name in ["ideal", "sha", "dha", "deha"] {
        let (predicted, flown) = predicted_and_flown(name);
        assert!(
            (predicted / flown - 1.0).abs() <= 0.02,
            "{name}: E(36 s) predicted {predicted:.0} J, flown {flown:.0} J"
        );
    }
}

/// The same for the loops whose hold costs less the longer it lasts: over 3 s of level flight
/// the EHA's integrator and the VSDEHA's corrections have not settled as they have over 21 s.
/// Ours (LOE): EHA +4.6 %, VSDEHA +4.9 %.
#[test]
#[ignore = "miss: E(36 s) from the 18 s flight: EHA +4.6 %, VSDEHA +4.9 % on the LOE"]
fn standby_and_motion_predict_a_flight_twice_as_long_digital_and_eha() {
    let misses: Vec<String> = ["eha", "vsdeha"]
        .into_iter()
        .filter_map(|name| {
            let (predicted, flown) = predicted_and_flown(name);
            let off = predicted / flown - 1.0;
            (off.abs() > 0.02).then(|| {
                format!(
                    "{name}: E(36 s) predicted {predicted:.0} J, flown {flown:.0} J ({:+.1} %)",
                    100.0 * off
                )
            })
        })
        .collect();
    assert!(misses.is_empty(), "{misses:#?}");
}

/// Our figures beside that miss, each within ±0.5 point: the prediction's error, EHA +4.6 %,
/// VSDEHA +4.9 % (LOE), the electronics' housekeeping in.
#[test]
fn standby_and_motion_prediction_pin() {
    for (name, pinned_pct) in [("eha", 4.6), ("vsdeha", 4.9)] {
        let (predicted, flown) = predicted_and_flown(name);
        let off = 100.0 * (predicted / flown - 1.0);
        assert!(
            (off - pinned_pct).abs() <= 0.5,
            "{name}: E(36 s) predicted {off:+.2} %, pinned at {pinned_pct:+.1} %"
        );
    }
}

/// The engine-shaft sensitivity is recomputed from the parts each FMU booked (the bus's
/// forward delivery over the generator's efficiency, the pump's standby share, its delivery
/// over its incremental efficiency): at the nominal parameters it gives back each actuator's
/// own standby and motion measured from its engine-shaft energy. A fast FMU books a deferred
/// hold when it ends, at most `MAX_DEFERRED_S` late, while the recomputation counts the pump's
/// standby share by the clock: each of the two standby windows' ends may then differ by that
/// lag's standby, 4·MAX_DEFERRED_S·P over the 7.4 s measured (0.5 %), and the motion by the
/// flight's duration times that and one lag's more.
#[test]
fn the_sensitivity_at_nominal_is_the_measured_energy() {
    let rows = vsdeha_harness::roll_turn::engine_shaft_sensitivity(&comparison().0);
    let nominal = &rows[0];
    assert_eq!(nominal.loe.len(), 5, "every FMU with a supply chain");
    let lag_s = vsdeha::numerics::MAX_DEFERRED_S;
    for (name, [standby, motion, _]) in &nominal.loe {
        let s = &run_of(name).surfaces["LOE"];
        let (p, m) = (
            s.standby_power_w.engine_shaft.unwrap(),
            s.motion_energy_j.engine_shaft.unwrap(),
        );
        let standby_bound_w = 4.0 * lag_s * p / s.standby_measured_over_s;
        assert!(
            (standby - p).abs() <= standby_bound_w.max(1e-6 * p),
            "{name}: standby {standby} against {p} W (bound {standby_bound_w:.3} W)"
        );
        let motion_bound_j = 18.0 * standby_bound_w + 2.0 * lag_s * p;
        assert!(
            (motion - m).abs() <= motion_bound_j.max(1e-6 * m.abs()),
            "{name}: motion {motion} against {m} J (bound {motion_bound_j:.2} J)"
        );
    }
}
