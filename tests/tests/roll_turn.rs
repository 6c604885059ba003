//! The roll-turn flown with vsdeha.fmu on the four elevons (and ADMIRE's ideal actuator for
//! reference), through the harness, as `vsdeha roll-turn` runs it.

use vsdeha_harness::roll_turn::{run, RollTurnArgs};
use vsdeha_tests::{packaged, packaged_fmu, resources};

#[test]
fn roll_turn_completes_with_the_vsdeha_fmu_on_the_elevons() {
    let out = std::env::temp_dir().join(format!("vsdeha-roll-turn-test-{}", std::process::id()));
    let fmu = packaged_fmu();
    let args = RollTurnArgs {
        scenario: resources().join("scenarios/roll-turn.toml"),
        // packaged paths, not names: a name would rebuild the FMU library inside the test run
        actuators: vec![
            packaged("ideal").display().to_string(),
            fmu.display().to_string(),
        ],
        out: out.clone(),
        step_ms: None,
    };
    let runs = run(&resources(), args).expect("both runs complete");
    assert_eq!(runs.len(), 2);
    for r in &runs {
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
        assert!(
            r.final_bank_deg.abs() <= 3.0,
            "{}: ends at {}° of bank",
            r.actuator,
            r.final_bank_deg
        );
    }
    let vsdeha = &runs[1];
    let loe = &vsdeha.surfaces["LOE"];
    assert!(
        loe.energy_electrical_j.is_some_and(|e| e > 0.0),
        "the FMU reports its electrical energy"
    );
    let ideal = &runs[0].surfaces["LOE"];
    assert!(
        ideal.energy_electrical_j.is_some()
            && ideal.energy_electrical_j == ideal.energy_hydraulic_j,
        "the ideal actuator is lossless: its inputs are the work on the load"
    );
    for file in [
        "summary.json",
        "ideal/timeseries.csv",
        "vsdeha/timeseries.csv",
    ] {
        assert!(out.join(file).is_file(), "{file} written");
    }
    let _ = std::fs::remove_dir_all(out);
}
