//! An energy balance that can fail, stage by stage. Every case of every shipped
//! bench scenario (the Figure 7.1 cycle, the §7.3 cases of the VSDEHA and the EHA, each with
//! the reduced and the dq drive) closes every conversion stage to 0.1 % of the energy entering it, the
//! hydraulic stage to 1 % of the cylinder's hydraulic energy; the reduced
//! drive's electrical stage is closed by its own definition and reported as such (`None`).

use vsdeha::motor::MotorModelKind;
use vsdeha_harness::bench::{case_config, eha_case_config, BenchActuator, Case};
use vsdeha_tests::{resources, run_all};

const BOUND: f64 = 1e-3;

/// The drive a case of a shipped scenario runs: its own choice or its configuration's.
fn motor_model(scenario_file: &str, case: &Case) -> MotorModelKind {
    let scenario = vsdeha_tests::scenario(scenario_file);
    match scenario.actuator {
        BenchActuator::Vsdeha => {
            case_config(&resources(), &scenario, case)
                .unwrap()
                .motor
                .model
        }
        BenchActuator::Eha => {
            eha_case_config(&resources(), &scenario, case)
                .unwrap()
                .motor
                .model
        }
        other => panic!("{other:?} has no drive model in these scenarios"),
    }
}

#[test]
fn every_stage_of_every_bench_scenario_closes() {
    for scenario in [
        "bench-fig7-1.toml",
        "eha-compare-vsdeha.toml",
        "eha-compare-eha.toml",
    ] {
        let cases = vsdeha_tests::scenario(scenario).cases;
        for (case, c) in cases.iter().zip(run_all(scenario)) {
            let r = c.stage_residuals;
            let name = format!("{scenario} {}", c.name);
            for (stage, v) in [
                ("electrical_to_shaft", r.electrical_to_shaft),
                ("shaft_to_pump", r.shaft_to_pump),
                ("pump_to_cylinder", r.pump_to_cylinder),
                ("cylinder_to_load", r.cylinder_to_load),
            ] {
                if let Some(v) = v {
                    assert!(v.abs() < BOUND, "{name}: {stage} {v:.2e}");
                }
            }
            assert!(r.shaft_to_pump.is_some() && r.pump_to_cylinder.is_some());
            assert!(
                c.hydraulic_balance_residual_j.abs() < 0.01 * c.energy.cylinder_hydraulic_j.abs(),
                "{name}: hydraulic residual {} J of {} J in the cylinder",
                c.hydraulic_balance_residual_j,
                c.energy.cylinder_hydraulic_j
            );
            let reduced = motor_model(scenario, case) == MotorModelKind::Reduced;
            assert_eq!(r.electrical_to_shaft.is_none(), reduced, "{name}");
        }
    }
}

/// The integration terms are what the residual used to be, and the stops made most of them:
/// on the bench cycle the volumes' backward-Euler term is 0.53 J and shrinks with the step
/// (×0.62 at half the step); with the old stop sequencing (`synchronise_stop = false`), where
/// the pump drove the trapped supply line up at every stop, it is 19.5 J (×0.56).
#[test]
fn the_volumes_integration_term_shrinks_with_the_step() {
    let runs = run_all("bench-fig7-1.toml");
    let c = &runs[0];
    assert!(c.energy.integration_j > 0.1, "{} J", c.energy.integration_j);
    let mut scenario = vsdeha_harness::bench::Scenario::load(
        &vsdeha_tests::resources().join("scenarios/bench-fig7-1.toml"),
    )
    .unwrap();
    let mut unsynchronised = scenario.cases[0].clone();
    unsynchronised.synchronise_stop = Some(false);
    let old =
        vsdeha_harness::bench::run_case(&resources(), &scenario, &unsynchronised, &mut |_| {})
            .unwrap();
    assert!(
        old.energy.integration_j > 10.0 * c.energy.integration_j,
        "unsynchronised stops: {} J against {} J",
        old.energy.integration_j,
        c.energy.integration_j
    );
    let mut case = scenario.cases[0].clone();
    case.step_s = Some(2.5e-4);
    scenario.cases = vec![case.clone()];
    let half =
        vsdeha_harness::bench::run_case(&vsdeha_tests::resources(), &scenario, &case, &mut |_| {})
            .unwrap();
    let ratio = half.energy.integration_j / c.energy.integration_j;
    assert!((0.35..0.75).contains(&ratio), "halved step: ×{ratio:.2}");
}

/// A pin of the bookkeeping, not evidence: every stage's energy split by the sign of its
/// power adds back up to the signed integral of eq. 7.1–7.5 (the ledger books both from the
/// same p·dt); with an assistive load the cylinder and the load return energy. The evidence is
/// `work_on_the_load_as_measured_at_the_rod` below.
#[test]
fn gross_and_returned_parts_pin() {
    for c in run_all("bench-fig7-1.toml") {
        let e = &c.energy;
        let p = e.stage_parts();
        for (stage, parts, signed) in [
            ("electrical", p.electrical, e.electrical_j()),
            ("shaft", p.shaft, e.shaft_j()),
            ("dhp_hydraulic", p.pump_hydraulic, e.pump_hydraulic_j),
            (
                "cylinder_hydraulic",
                p.cylinder_hydraulic,
                e.cylinder_hydraulic_j,
            ),
            (
                "cylinder_mechanical",
                p.cylinder_mechanical,
                e.cylinder_mechanical_j,
            ),
        ] {
            assert!(
                (parts.signed_j() - signed).abs() <= 1e-9 * parts.magnitude_j().max(1.0),
                "{} {stage}: {} − {} against {signed}",
                c.name,
                parts.forward_j,
                parts.returned_j
            );
            assert!(parts.forward_j >= 0.0 && parts.returned_j >= 0.0);
        }
        assert!(
            p.cylinder_mechanical.returned_j > 0.1 * p.cylinder_mechanical.forward_j,
            "{}: the bench's load drives the rod back part of the cycle",
            c.name
        );
    }
}

/// The Figure 7.1 cycle's load is a constant 1500 N against extension, so the work on it is
/// 1500 N times the rod's travel: forward while it extends, returned while the load drives it
/// back. Measured here from the rod positions the case records at every control sample (1 ms;
/// not from the ledger), against the ledger's cylinder-mechanical forward and returned parts:
/// within 2 % (a reversal inside a sample is what the samples miss).
#[test]
fn work_on_the_load_as_measured_at_the_rod() {
    let force_n = 1500.0;
    let mut scenario = vsdeha_tests::scenario("bench-fig7-1.toml");
    scenario.output_interval_s = 1e-3;
    for case in &scenario.cases {
        let c =
            vsdeha_harness::bench::run_case(&resources(), &scenario, case, &mut |_| {}).unwrap();
        let x = c.columns.iter().position(|n| n == "position_m").unwrap();
        let f = c
            .columns
            .iter()
            .position(|n| n == "external_force_n")
            .unwrap();
        assert!(c.rows.iter().all(|r| r[f] == force_n), "{}: load", c.name);
        let (mut out, mut back) = (0.0, 0.0);
        for w in c.rows.windows(2) {
            let dx = w[1][x] - w[0][x];
            if dx > 0.0 {
                out += force_n * dx;
            } else {
                back -= force_n * dx;
            }
        }
        let p = c.energy.stage_parts().cylinder_mechanical;
        for (what, measured, booked) in [
            ("forward", out, p.forward_j),
            ("returned", back, p.returned_j),
        ] {
            assert!(
                (measured / booked - 1.0).abs() <= 0.02,
                "{} {what}: 1500 N × travel {measured:.2} J, ledger {booked:.2} J",
                c.name
            );
        }
    }
}

/// The bench runs any architecture through the surface-actuator interface: the elevon SHA's
/// scenario (`bench-sha.toml`), and the same duty on the DHA and the DEHA, each step settles,
/// every stage of its ledger closes to 1e-3, and the work on the load is the constant 10 kN
/// times the net travel (+20 mm then −30 mm: −100 J where the rod stops on its reference; the
/// DHA and DEHA hold within their bands, so the travel is the final position's).
#[test]
fn the_bench_runs_the_sha_dha_and_deha() {
    use vsdeha_harness::bench::{run_case, Scenario};
    let sha = Scenario::load(&resources().join("scenarios/bench-sha.toml")).unwrap();
    for (actuator, config) in [
        (BenchActuator::Sha, "sha/sha.toml"),
        (BenchActuator::Dha, "dha/dha.toml"),
        (BenchActuator::Deha, "deha/deha.toml"),
    ] {
        let mut s = sha.clone();
        s.actuator = actuator;
        s.config = config.into();
        let c = run_case(&resources(), &s, &s.cases[0], &mut |_| {}).unwrap();
        assert_eq!(c.steps.len(), 2, "{actuator:?}");
        for step in &c.steps {
            assert!(step.settling_time_s.is_some(), "{actuator:?}: {step:?}");
        }
        let r = c.stage_residuals;
        for v in [r.pump_to_cylinder, r.cylinder_to_load]
            .into_iter()
            .flatten()
        {
            assert!(v.abs() < BOUND, "{actuator:?}: {r:?}");
        }
        assert!(
            c.energy_balance_residual < BOUND,
            "{actuator:?}: {}",
            c.energy_balance_residual
        );
        let work = c.energies.mechanical_output_j;
        let travel = c.steps[1].final_position_m - 0.05;
        assert!(
            (work - 1.0e4 * travel).abs() < 0.5 && (travel + 0.01).abs() < 5e-4,
            "{actuator:?}: {work} J on the load, 10 kN × {travel} m"
        );
    }
}
