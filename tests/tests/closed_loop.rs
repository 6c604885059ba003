//! The requirement's closed-loop lines (resources/requirements/elevon-actuator.toml
//! [residual_oscillation], [turbulence_tracking]) as `vsdeha closed-loop` flies them: each
//! actuator on the four elevons of the aircraft, flown by its flight control, in calm trimmed
//! level flight (MIL-F-8785C's residual oscillation: ±0.05 g, ±3 mil) and in light and moderate
//! turbulence against ADMIRE's actuator through the same gusts. A miss is an ignored test
//! carrying our figure; the control each energy design replaced is flown too, so a line is seen
//! to fail where the flight hunts.

use aircraft::scenario::RollTurn;
use aircraft::turbulence::Intensity;
use aircraft::AircraftData;
use std::sync::OnceLock;
use vsdeha_harness::actuator_run::{resolve, ActuatorSpec};
use vsdeha_harness::closed_loop::{fly, ideal_flights, scenarios, ClosedLoopResult};
use vsdeha_harness::response::requirement::Requirement;
use vsdeha_tests::resources;

struct Flights {
    req: Requirement,
    data: AircraftData,
    calm: RollTurn,
    turbulent: Vec<(Intensity, RollTurn)>,
    ideal: Vec<Vec<aircraft::flight::Sample>>,
}

fn fmu_dir() -> std::path::PathBuf {
    vsdeha_harness::scratch::path("closed-loop").expect("a scratch folder")
}

fn flights() -> &'static Flights {
    static F: OnceLock<Flights> = OnceLock::new();
    F.get_or_init(|| {
        let req = Requirement::load(&resources().join("requirements/elevon-actuator.toml"))
            .expect("the requirement loads");
        let (calm, turbulent) = scenarios(&resources(), &req).expect("the scenarios load");
        let data = AircraftData::load(&resources().join(&calm.aircraft)).expect("aircraft");
        let ideal = ideal_flights(&resources(), &fmu_dir(), &data, &turbulent).expect("flies");
        Flights {
            req,
            data,
            calm,
            turbulent,
            ideal,
        }
    })
}

fn spec(id: &str, parameters: &[(&str, f64)]) -> ActuatorSpec {
    let mut s = resolve(id, &resources(), &fmu_dir()).expect("the FMU packages");
    s.parameters = parameters
        .iter()
        .map(|(k, v)| (k.to_string(), *v))
        .collect();
    s
}

fn flown(id: &str, parameters: &[(&str, f64)]) -> ClosedLoopResult {
    let f = flights();
    fly(
        &spec(id, parameters),
        &f.data,
        &f.req,
        &f.calm,
        &f.turbulent,
        &f.ideal,
    )
    .expect("the flights run")
}

/// The lines whose names start with one of `prefixes` are all met.
fn assert_lines_met(r: &ClosedLoopResult, prefixes: &[&str]) {
    let missed: Vec<String> = r
        .checks
        .iter()
        .filter(|c| prefixes.iter().any(|p| c.line.starts_with(p)) && !c.met)
        .map(|c| format!("{}: {} (required {})", c.line, c.measured, c.required))
        .collect();
    assert!(
        r.checks
            .iter()
            .any(|c| prefixes.iter().any(|p| c.line.starts_with(p))),
        "no line starts with {prefixes:?}"
    );
    assert!(missed.is_empty(), "{}: {missed:#?}", r.actuator);
}

const CALM: &str = "calm level flight";
const LIGHT: &str = "light turbulence";
const MODERATE: &str = "moderate turbulence";

/// ADMIRE's actuator against itself through the same gusts: every figure zero, the check of
/// the comparison itself; and in calm air at every trim, what is left of the trim's transient
/// once the requirement's settling time has passed is below 1e-4 g (its `settle_s` claim).
#[test]
fn the_ideal_actuator_flies_as_its_own_reference() {
    let r = flown("ideal", &[]);
    for (_, t) in &r.turbulence {
        assert_eq!(
            [
                t.normal_acceleration_rms_g,
                t.pitch_attitude_rms_rad,
                t.bank_rms_rad
            ],
            [0.0; 3],
            "{r:#?}"
        );
    }
    assert_eq!(r.calm_elsewhere.len(), 2, "the requirement's other trims");
    for calm in std::iter::once(&r.calm).chain(r.calm_elsewhere.iter().map(|c| &c.residual)) {
        assert!(calm.normal_acceleration_g < 1e-4, "{r:#?}");
    }
}

#[test]
fn the_eha_meets_every_closed_loop_line() {
    assert_lines_met(&flown("eha", &[]), &[CALM, LIGHT, MODERATE]);
}

#[test]
fn the_sha_meets_every_closed_loop_line() {
    assert_lines_met(&flown("sha", &[]), &[CALM, LIGHT, MODERATE]);
}

/// The VSDEHA's energy design holds level flight still (its previous hold band made a
/// 0.21 g limit cycle through the flight control, `previous_controls_hunt_in_level_flight`).
#[test]
fn the_vsdeha_holds_level_flight_still() {
    assert_lines_met(&flown("vsdeha", &[]), &[CALM]);
}

#[test]
fn the_deha_holds_level_flight_still() {
    assert_lines_met(&flown("deha", &[]), &[CALM]);
}

/// A miss: the DHA's force levels, a new one at most every 20 ms, still leave a limit cycle
/// in calm level flight at its energy design: 0.058 g at Mach 0.5 and 1000 m (0.24 g before
/// it), 0.136 g and 4.5 mil of pitch at the transit's Mach 0.7 and 4000 m.
#[test]
#[ignore = "miss: the DHA's calm level flight oscillates by 0.058 g (Mach 0.5, 1000 m) and 0.136 g (Mach 0.7, 4000 m) against 0.05 g"]
fn the_dha_holds_level_flight_still() {
    assert_lines_met(&flown("dha", &[]), &[CALM]);
}

/// A miss: the digital actuators' hold bands, whatever their width, add a dead band the
/// gusts' small commands fall into; the bank then wanders from ADMIRE's actuator's flight
/// (VSDEHA 3.9 mil RMS in light turbulence, 6.5 in moderate; DHA 4.6 and 7.2; DEHA 3.0 and
/// 4.7, against 3 mil), and moderate turbulence's normal acceleration by 0.06 g.
#[test]
#[ignore = "miss: digital actuators' bank in turbulence 3.9 to 7.2 mil RMS against 3 mil"]
fn the_digital_actuators_track_turbulence() {
    for id in ["vsdeha", "dha", "deha"] {
        assert_lines_met(&flown(id, &[]), &[LIGHT, MODERATE]);
    }
}

/// The controls the energy designs replaced (`control_design` 1), their hold bands 0.23°
/// wide, hunt through the flight control in calm level flight: the line fails where it should.
#[test]
fn previous_controls_hunt_in_level_flight() {
    for id in ["vsdeha", "dha", "deha"] {
        let r = flown(id, &[("control_design", 1.0)]);
        assert!(
            r.calm.normal_acceleration_g > 0.1,
            "{id}: {:.3} g",
            r.calm.normal_acceleration_g
        );
        assert!(
            r.checks.iter().any(|c| c.line.starts_with(CALM) && !c.met),
            "{id}"
        );
    }
}

/// Our figures beside the two misses above, each within ±10 %: the DHA's calm normal
/// acceleration 0.058 g at Mach 0.5 and 1000 m, 0.136 g at Mach 0.7 and 4000 m; the bank's RMS
/// difference in light / moderate turbulence, VSDEHA 3.90 / 6.53 mil, DHA 4.64 / 7.19 mil, DEHA
/// 3.03 / 4.69 mil; moderate n_z VSDEHA 0.059 g, DEHA 0.056 g.
#[test]
fn closed_loop_misses_pin() {
    let near = |x: f64, pinned: f64| (x / pinned - 1.0).abs() <= 0.1;
    let dha = flown("dha", &[]);
    assert!(
        near(dha.calm.normal_acceleration_g, 0.058),
        "{:.4} g",
        dha.calm.normal_acceleration_g
    );
    let transit = dha.calm_elsewhere[0];
    assert_eq!(
        (transit.condition.mach, transit.condition.altitude_m),
        (0.7, 4000.0)
    );
    assert!(
        near(transit.residual.normal_acceleration_g, 0.136),
        "{:.4} g",
        transit.residual.normal_acceleration_g
    );
    for (id, r) in [
        ("vsdeha", flown("vsdeha", &[])),
        ("dha", dha),
        ("deha", flown("deha", &[])),
    ] {
        let (bank, nz) = match id {
            "vsdeha" => ([3.90e-3, 6.53e-3], Some(0.059)),
            "dha" => ([4.64e-3, 7.19e-3], None),
            _ => ([3.03e-3, 4.69e-3], Some(0.056)),
        };
        for (k, (intensity, t)) in r.turbulence.iter().enumerate() {
            assert!(
                near(t.bank_rms_rad, bank[k]),
                "{id} {intensity:?}: bank {:.5} rad",
                t.bank_rms_rad
            );
        }
        if let Some(g) = nz {
            let moderate = &r.turbulence[1].1;
            assert!(
                near(moderate.normal_acceleration_rms_g, g),
                "{id}: {:.4} g",
                moderate.normal_acceleration_rms_g
            );
        }
    }
}
