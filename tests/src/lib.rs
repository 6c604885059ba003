//! Shared helpers of the integration tests: the repository's resources and cached runs.

use std::path::PathBuf;
use vsdeha::bench::{run_case, CaseResult, Scenario};
use vsdeha::config::VsdehaConfig;
use vsdeha::motor::MotorModelKind;
use vsdeha::vsdeha::{RodInput, Vsdeha, VsdehaData};

pub fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("resources")
}

pub fn scenario(name: &str) -> Scenario {
    Scenario::load(&resources().join("scenarios").join(name)).expect("scenario loads")
}

/// Runs every case of a shipped scenario.
pub fn run_all(name: &str) -> Vec<CaseResult> {
    let s = scenario(name);
    s.cases
        .iter()
        .map(|c| run_case(&resources(), &s, c, &mut |_| {}).expect("case runs"))
        .collect()
}

pub fn config(name: &str) -> VsdehaConfig {
    VsdehaConfig::load(&resources().join("vsdeha").join(name)).expect("config loads")
}

/// Mean electrical power of the bench DHP idling (cylinder locked, no unit active) with the
/// pump inlets at `suction_pa`, after 2 s of settling, over 3 s.
pub fn idle_power_w(model: MotorModelKind, suction_pa: f64) -> f64 {
    let mut cfg = config("bench.toml");
    cfg.pump.suction_pressure_pa = suction_pa;
    cfg.motor.model = model;
    let data = VsdehaData::load(&cfg, &resources()).expect("data");
    let mut a = Vsdeha::new(cfg, &data, 0.1);
    let hold = RodInput {
        position_reference_m: 0.1,
        external_force_n: 0.0,
        load_stiffness_n_m: 0.0,
    };
    a.advance(2.0, &hold);
    let e0 = a.state.energy.electrical_j();
    a.advance(3.0, &hold);
    assert_eq!(
        a.active_units(),
        0,
        "idling means no unit switched to the supply"
    );
    (a.state.energy.electrical_j() - e0) / 3.0
}

/// Relative difference.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}
