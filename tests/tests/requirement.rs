//! Every elevon actuator FMU against the elevon requirement
//! (resources/requirements/elevon-actuator.toml), as `vsdeha frequency-response` measures it:
//! the 5° step under 500 N·m (time to 5 %, settling, overshoot) and the small-signal point,
//! ±1° at 1 Hz against the LOE's aerodynamic spring. A miss is an ignored test carrying our
//! figure; the book's requirement table gives every line.

use vsdeha_harness::response::{
    frequency_checks, setup, sine, step_cases, step_checks, Check, ResponseArgs, Setup,
};
use vsdeha_tests::{packaged, resources};

fn bench(id: &str) -> Setup {
    let args = ResponseArgs {
        actuators: vec![packaged(id).display().to_string()],
        requirement: resources().join("requirements/elevon-actuator.toml"),
        stiffness_nm_per_rad: None,
        surface_inertia_kg_m2: None,
        step_ms: 1.0,
        out: Some(vsdeha_harness::scratch::path("requirement").expect("a scratch folder")),
    };
    let mut s = setup(&resources(), &args, "unused").expect("the requirement loads");
    vsdeha_harness::response::resolve_actuators(&resources(), &args, &mut s)
        .expect("the FMU resolves");
    s
}

fn assert_met(id: &str, checks: &[Check]) {
    let missed: Vec<String> = checks
        .iter()
        .filter(|c| !c.met)
        .map(|c| format!("{}: {} (required {})", c.line, c.measured, c.required))
        .collect();
    assert!(missed.is_empty(), "{id}: {missed:#?}");
}

/// The step lines: time to 5 % ≤ 0.17 s, settled within 5 % by 1 s, overshoot ≤ 5 %.
fn step(id: &str) {
    let s = bench(id);
    let spec = &s.specs[0];
    let cases = step_cases(spec, &s).expect("the steps run");
    let step_only: Vec<_> = cases.into_iter().filter(|c| c.name == "step").collect();
    let checks = step_checks(&s.req, &step_only);
    assert_eq!(checks.len(), 3);
    assert_met(id, &checks);
}

/// One frequency point of the requirement, at `amplitude_deg` and `frequency_hz`.
fn frequency_point(id: &str, amplitude_deg: f64, frequency_hz: f64) {
    let s = bench(id);
    let p = s
        .req
        .frequency_points
        .iter()
        .find(|p| p.amplitude_deg == amplitude_deg && p.frequency_hz == frequency_hz)
        .expect("the requirement has the point")
        .clone();
    let m = sine(&s.specs[0], &s, p.amplitude_deg, p.frequency_hz).expect("the sine runs");
    let checks = frequency_checks(&s.req, &[(p.amplitude_deg, p.frequency_hz, m)]);
    assert_eq!(checks.len(), 1);
    assert_met(id, &checks);
}

/// The small-signal point: lag ≤ 35°, gain −1.5 to +1 dB at ±1°, 1 Hz.
fn small_signal(id: &str) {
    frequency_point(id, 1.0, 1.0)
}

/// The resolution line: a 0.1° step under 500 N·m followed to within 0.02° after 1 s (the
/// digital actuators' hold bands were 0.23° before their energy designs: none of them moved).
fn resolution(id: &str) {
    let s = bench(id);
    let cases = step_cases(&s.specs[0], &s).expect("the steps run");
    let only: Vec<_> = cases
        .into_iter()
        .filter(|c| c.name == "resolution")
        .collect();
    let checks = step_checks(&s.req, &only);
    assert_eq!(checks.len(), 1);
    assert_met(id, &checks);
}

macro_rules! per_fmu {
    ($id:literal, $step:ident, $freq:ident) => {
        #[test]
        fn $step() {
            step($id)
        }
        #[test]
        fn $freq() {
            small_signal($id)
        }
    };
}

#[test]
fn every_fmu_follows_the_resolution_step() {
    for id in ["ideal", "vsdeha", "eha", "sha", "dha", "deha"] {
        resolution(id);
    }
}

/// The resolution points, ±0.1° and ±0.25° at 1 Hz: lag ≤ 45°, gain −3 to +1 dB.
#[test]
fn the_fmus_follow_the_resolution_sines() {
    for id in ["ideal", "vsdeha", "sha", "dha", "deha"] {
        frequency_point(id, 0.1, 1.0);
        frequency_point(id, 0.25, 1.0);
    }
    frequency_point("eha", 0.25, 1.0);
}

/// A miss: the EHA's pump and motor friction hold the rod through much of a ±0.1° sine
/// (−6.0 dB, lag 45.0°). Of its PI's zeros from 0.5 to 3 rad/s none reaches −3 dB there
/// without overshooting the 5° step by more than 5 % (at 2 rad/s −4.5 dB and 7.3 %, at
/// 3 rad/s −2.7 dB and 10.1 %).
#[test]
#[ignore = "miss: EHA ±0.1° at 1 Hz: gain -6.0 dB against -3 dB"]
fn eha_follows_the_smallest_resolution_sine() {
    frequency_point("eha", 0.1, 1.0);
}

/// The large-signal point, ±5° at 1 Hz: lag ≤ 35°, gain −1.5 to +1 dB.
#[test]
fn the_fmus_follow_the_large_signal_sine() {
    for id in ["ideal", "vsdeha", "eha", "sha", "dha"] {
        frequency_point(id, 5.0, 1.0);
    }
}

/// A miss: the DEHA's energy design stops and restarts its velocity levels through a ±5° sine
/// (−1.94 dB against −1.5 dB); its previous control, whose hold band was 0.23°, met it
/// (−1.37 dB) and missed the resolution step (0.21°) and sines (held still at ±0.1°). Its velocity loop has no feed-forward of
/// the command's rate: the P loop's lag on a ramp, 1.6° here, is what the levels chase.
#[test]
#[ignore = "miss: DEHA ±5° at 1 Hz: gain -1.94 dB against -1.5 dB"]
fn deha_follows_the_large_signal_sine() {
    frequency_point("deha", 5.0, 1.0);
}

/// Our figures beside the two sine misses, each within ±0.3 dB: the EHA's ±0.1° at 1 Hz,
/// −6.03 dB; the DEHA's ±5° at 1 Hz, −1.94 dB.
#[test]
fn sine_misses_pin() {
    for (id, amplitude_deg, pinned_db) in [("eha", 0.1, -6.03), ("deha", 5.0, -1.94)] {
        let s = bench(id);
        let m = sine(&s.specs[0], &s, amplitude_deg, 1.0).expect("the sine runs");
        assert!(
            (m.gain_db - pinned_db).abs() <= 0.3,
            "{id} ±{amplitude_deg}°: {:.2} dB",
            m.gain_db
        );
    }
}

per_fmu!(
    "ideal",
    ideal_meets_the_step,
    ideal_meets_the_small_signal_point
);
per_fmu!("sha", sha_meets_the_step, sha_meets_the_small_signal_point);

per_fmu!("dha", dha_meets_the_step, dha_meets_the_small_signal_point);

per_fmu!(
    "deha",
    deha_meets_the_step,
    deha_meets_the_small_signal_point
);

per_fmu!(
    "vsdeha",
    vsdeha_meets_the_step,
    vsdeha_meets_the_small_signal_point
);
per_fmu!("eha", eha_meets_the_step, eha_meets_the_small_signal_point);

/// The book's requirement table and Bode plots (docs/book/src/requirement.md) are what `vsdeha
/// frequency-response` writes for the six FMUs (docs/frequency-response/ holds the plots' SVGs).
#[test]
fn the_book_holds_the_command_s_requirement_table_and_bode_plots() {
    let out = vsdeha_harness::scratch::path("frequency").expect("a scratch folder");
    let args = vsdeha_harness::response::FrequencyArgs {
        common: ResponseArgs {
            actuators: ["ideal", "vsdeha", "eha", "sha", "dha", "deha"]
                .iter()
                .map(|id| packaged(id).display().to_string())
                .collect(),
            requirement: resources().join("requirements/elevon-actuator.toml"),
            stiffness_nm_per_rad: None,
            surface_inertia_kg_m2: None,
            step_ms: 1.0,
            out: Some(out.clone()),
        },
        amplitudes_deg: vec![],
        frequencies_hz: vec![],
    };
    vsdeha_harness::response::run_frequency(&resources(), args).expect("the command runs");
    let table = std::fs::read_to_string(out.join("requirement.md")).unwrap();
    let book =
        std::fs::read_to_string(resources().join("../docs/book/src/requirement.md")).unwrap();
    assert!(
        book.contains(&table),
        "the book's requirement table is not the command's:\n{table}"
    );
    let docs = resources().join("../docs/frequency-response");
    for id in ["ideal", "vsdeha", "eha", "sha", "dha", "deha"] {
        let name = format!("bode_{id}.svg");
        // without a font the command skips its charts; scripts/build-deps.sh installs one
        let written = std::fs::read(out.join(&name)).unwrap_or_else(|e| {
            panic!(
                "{name} was not written ({e}): is DejaVu Sans installed (scripts/build-deps.sh)?"
            )
        });
        let committed = std::fs::read(docs.join(&name)).unwrap();
        assert!(
            written == committed,
            "docs/frequency-response/{name} is not the command's"
        );
    }
}
