//! `vsdeha failures` on a packaged FMU: the SHA installed as a tandem, its first system's
//! supply lost on the LOE at 6 s, beside its healthy flights simplex and tandem, the case the
//! book's FMEA shows: degraded at once, the flight completed, the tandem's second system
//! costing its pump's standby share (1750 W over 9 actuators, 194.4 W) and a few watts more;
//! the JSON, the CSV and the table carry all three.

use vsdeha_harness::failures::{run, FailuresArgs, Installation};
use vsdeha_tests::{packaged, resources};

#[test]
fn failures_writes_the_fmea_of_a_failed_elevon() {
    let out = vsdeha_harness::scratch::path("failures").expect("a scratch folder");
    let _ = std::fs::remove_dir_all(&out);
    let sha = packaged("sha");
    let cases = run(
        &resources(),
        FailuresArgs {
            scenario: resources().join("scenarios/roll-turn.toml"),
            actuators: vec![sha.to_string_lossy().into_owned()],
            faults: vec!["supply_lost".into()],
            surface: "LOE".into(),
            fault_time_s: 6.0,
            installation: Installation::Installed,
            out: out.clone(),
        },
    )
    .expect("the failures run");
    assert_eq!(cases.len(), 3);
    let forms: Vec<(&str, &str)> = cases
        .iter()
        .map(|c| (c.installation.as_str(), c.fault.as_str()))
        .collect();
    assert_eq!(
        forms,
        [
            ("simplex", "none"),
            ("tandem", "none"),
            ("tandem", "supply_lost")
        ]
    );
    assert_eq!(cases[1].reaction, "none");
    let cost = cases[1].installation_cost_w.expect("the tandem's cost");
    assert!((194.4..200.0).contains(&cost), "{cost} W");
    let c = &cases[2];
    assert_eq!((c.actuator.as_str(), c.surface.as_str()), ("sha", "LOE"));
    assert_eq!(c.reaction, "degraded");
    assert!(c.completed, "{:?}", c.error);
    let after = c.detected_after_s.expect("detected");
    assert!((0.0..2e-3).contains(&after), "detected after {after} s");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("fmea.json")).unwrap()).unwrap();
    let j = &json["cases"][2];
    for key in [
        "max_bank_deg",
        "altitude_dev_m",
        "max_sideslip_deg",
        "energy_hydraulic_input_j",
        "detected_after_s",
        "fault_time_s",
    ] {
        assert!(j[key].is_number(), "{key}");
    }
    let csv = std::fs::read_to_string(out.join("fmea.csv")).unwrap();
    assert_eq!(csv.lines().count(), 4);
    let md = std::fs::read_to_string(out.join("fmea.md")).unwrap();
    assert!(
        md.contains("| sha (tandem) | supply_lost (0) | 0 ms | degraded |"),
        "{md}"
    );
    assert!(json["cases"][1]["installation_cost_w"].is_number());
    assert!(out.join("sha/supply_lost_surface.png").exists());
    assert!(out.join("sha/none_tandem_surface.png").exists());
}
