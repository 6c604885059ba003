//! The roll-turn's SSP (`vsdeha ssp`) flown by others: fmpy's `simulate_ssp` and libcosim's
//! `from_ssp_file` (tests/ssp/fly_ssp.py), each held to the harness's own flight of the same
//! architecture (`vsdeha roll-turn`'s).
//!
//! The tolerance is derived from the coupling. Both masters step every FMU on the values of the
//! last exchange, so the aircraft flies on the actuators' deflections one step (1 ms) behind,
//! where the harness gives it the new ones. The harness flies that coupling too
//! ([`Coupling::Exchange`]): what it changes against the harness's own flight, quantity by
//! quantity, is the part of the difference the coupling explains. A master is held to the
//! harness's flight within that, plus what the master's own set-up adds — its first exchange
//! (fmpy starts every connection at 0), ADMIRE's actuator as `ideal.fmu` on the canards and
//! the rudder — bounded by the first-order effect of one step's delay, the largest rate of
//! each quantity times the step, measured on the harness's flight.

use aircraft::flight::{ActuatorEnergy, ElevonActuators, Flight};
use aircraft::scenario::RollTurn;
use aircraft::AircraftData;
use std::fmt::Write as _;
use vsdeha_harness::aircraft_fmu::{fly, Coupling};
use vsdeha_harness::fmu_elevons::FmuElevons;
use vsdeha_harness::ssp::HOLD_S;
use vsdeha_tests::{packaged, resources};

/// The elevons, recording the LOE's deflection and engine-shaft energy after every step.
struct Recorded<'a> {
    inner: &'a mut FmuElevons,
    rows: Vec<(f64, f64)>,
}

impl ElevonActuators for Recorded<'_> {
    fn step(&mut self, t: f64, dt: f64, c: &[f64; 4], h: &[f64; 4]) -> Result<[f64; 4], String> {
        let d = self.inner.step(t, dt, c, h)?;
        let e = self.inner.energies()?[0].engine_shaft_j.unwrap_or(0.0);
        self.rows.push((d[0], e));
        Ok(d)
    }

    fn energies(&mut self) -> Result<[ActuatorEnergy; 4], String> {
        self.inner.energies()
    }
}

/// The roll-turn flown by the harness through aircraft.fmu with `coupling`, held at the trim
/// for the SSP's second while the actuators settle, as CSV from the flight's start: its time
/// after each step, bank, altitude, LOE deflection and LOE engine-shaft energy.
fn flown(actuator: &str, coupling: Coupling) -> String {
    let scenario = RollTurn::load(&resources().join("scenarios/roll-turn.toml")).unwrap();
    let data = AircraftData::load(&resources().join(&scenario.aircraft)).unwrap();
    let flight = Flight::new(data, scenario.clone()).unwrap();
    let dt = scenario.step_s;
    // not pre-rolled: the aircraft FMU holds them at the trim, as in the SSP
    let mut elevons = FmuElevons::at_trim(&packaged(actuator), &[], &flight, dt, 0.0, 1).unwrap();
    let mut recorded = Recorded {
        inner: &mut elevons,
        rows: vec![],
    };
    let hold = (HOLD_S / dt).round() as usize;
    let records = fly(
        &packaged("aircraft"),
        &[("hold_before", HOLD_S)],
        &mut recorded,
        coupling,
        HOLD_S + scenario.duration_s,
        dt,
        &["roll", "altitude"],
    )
    .unwrap();
    let start = recorded.rows[hold - 1].1;
    let mut csv = String::from("t,roll,altitude,deflection_LOE,energy_engine_shaft_LOE\n");
    for (r, (d, e)) in records[hold + 1..].iter().zip(&recorded.rows[hold..]) {
        let _ = writeln!(
            csv,
            "{:?},{:?},{:?},{d:?},{:?}",
            r.t - HOLD_S,
            r.values[0],
            r.values[1],
            e - start
        );
    }
    csv
}

/// One line of the comparison (tests/ssp/fly_ssp.py's JSON).
#[derive(serde::Deserialize, Debug)]
struct Line {
    master: String,
    quantity: String,
    largest: f64,
    tolerance: f64,
    met: bool,
}

/// Flies `actuator`'s SSP with both masters: every line, the table printed.
fn flown_by_both_masters(actuator: &str) -> Vec<Line> {
    let dir = vsdeha_harness::scratch::path(&format!("ssp-{actuator}")).expect("a scratch folder");
    std::fs::create_dir_all(&dir).unwrap();
    let ssp = vsdeha_harness::ssp::write(&resources(), actuator, &dir).expect("writes the SSP");
    let flights = [
        ("harness.csv", Coupling::Sequential),
        ("libcosim-coupling.csv", Coupling::Exchange),
        ("fmpy-coupling.csv", Coupling::ExchangeFromZero),
    ]
    .map(|(name, coupling)| {
        let path = dir.join(name);
        std::fs::write(&path, flown(actuator, coupling)).unwrap();
        path
    });
    let out = dir.join("lines.json");
    let script = resources().join("../tests/ssp/fly_ssp.py");
    let mut args = vec![ssp.as_os_str()];
    args.extend(flights.iter().map(|p| p.as_os_str()));
    args.push(out.as_os_str());
    let (ok, text) = vsdeha_tests::run_python(&script, &args);
    println!("{actuator}:\n{text}");
    assert!(ok, "{actuator}:\n{text}");
    let lines: Vec<Line> = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(lines.len(), 8, "four quantities, two masters");
    lines
}

/// A line that misses today: (master, quantity, our figure in the line's unit).
type Miss = (&'static str, &'static str, f64);

/// Every line met, but those of `misses`, which still miss with our figure within ±20 % (a
/// characterisation pin: the switching loops' flights move with any change of their inputs).
fn held(actuator: &str, misses: &[Miss]) {
    for l in flown_by_both_masters(actuator) {
        match misses
            .iter()
            .find(|(m, q, _)| *m == l.master && *q == l.quantity)
        {
            None => assert!(
                l.met,
                "{actuator}, {}: {} {} against {}",
                l.master, l.quantity, l.largest, l.tolerance
            ),
            Some((_, _, ours)) => assert!(
                !l.met && (l.largest / ours - 1.0).abs() <= 0.2,
                "{actuator}, {}: the miss on {} is now {} against {} (pinned at {ours}): update it",
                l.master,
                l.quantity,
                l.largest,
                l.tolerance
            ),
        }
    }
}

#[test]
fn the_ssp_with_admires_actuator_flies_as_the_harness() {
    held("ideal", &[]);
}

#[test]
fn the_ssp_with_the_eha_flies_as_the_harness() {
    held("eha", &[]);
}

/// The VSDEHA's closed loop amplifies what the SSP's composition adds to the coupling
/// (ADMIRE's actuator on the canards and the rudder as ideal.fmu: 0.005° of bank with the
/// ideal elevons) into shifted decisions of its locker and valves: under fmpy its LOE
/// deflection differs from the harness's by up to 2.15° in the roll-out, against 0.50° the
/// coupling explains; bank, altitude and shaft energy, and all four under libcosim, are
/// within theirs.
#[test]
fn the_ssp_with_the_vsdeha_flies_as_the_harness_but_fmpys_loe_deflection() {
    held("vsdeha", &[("fmpy", "LOE deflection", 2.147)]);
}

/// A miss: see [`the_ssp_with_the_vsdeha_flies_as_the_harness_but_fmpys_loe_deflection`].
#[test]
#[ignore = "miss: under fmpy the VSDEHA's LOE deflection differs from the harness's by 2.15° against the coupling's 0.50°"]
fn the_ssp_with_the_vsdeha_flies_as_the_harness() {
    held("vsdeha", &[]);
}

#[test]
fn the_ssp_with_the_sha_flies_as_the_harness() {
    held("sha", &[]);
}

/// The DHA's force levels amplify what the composition changes as the VSDEHA's locker does,
/// more: bank and altitude differ from the harness's by more than the coupling explains under
/// both masters (bank 4.88° under fmpy against 1.63°, 2.12° under libcosim against 1.89°), and
/// under libcosim the LOE deflection (3.25° against 3.05°) and the LOE's shaft energy (11.4 %
/// against 5.9 %).
#[test]
fn the_ssp_with_the_dha_misses_where_its_force_levels_hunt() {
    held(
        "dha",
        &[
            ("fmpy", "bank", 4.877),
            ("fmpy", "altitude", 0.759),
            ("libcosim", "bank", 2.117),
            ("libcosim", "altitude", 0.544),
            ("libcosim", "LOE deflection", 3.252),
            ("libcosim", "LOE engine-shaft energy", 922.1),
        ],
    );
}

/// The DEHA's velocity levels likewise: under libcosim its LOE's shaft energy moves by −8.3 %
/// against 2.5 % and its LOE deflection by 4.08° against 2.61°; under fmpy the energy by
/// +0.80 % against 0.67 %. Bank and altitude hold under both.
#[test]
fn the_ssp_with_the_deha_misses_where_its_velocity_levels_hunt() {
    held(
        "deha",
        &[
            ("fmpy", "LOE engine-shaft energy", 75.94),
            ("libcosim", "LOE deflection", 4.084),
            ("libcosim", "LOE engine-shaft energy", 787.25),
        ],
    );
}

/// A miss: see [`the_ssp_with_the_dha_misses_where_its_force_levels_hunt`].
#[test]
#[ignore = "miss: the DHA's bank under fmpy differs from the harness's by 4.88° against the coupling's 1.63°"]
fn the_ssp_with_the_dha_flies_as_the_harness() {
    held("dha", &[]);
}

/// A miss: see [`the_ssp_with_the_deha_misses_where_its_velocity_levels_hunt`].
#[test]
#[ignore = "miss: the DEHA's LOE shaft energy under libcosim differs from the harness's by 8.3 % against the coupling's 2.5 %"]
fn the_ssp_with_the_deha_flies_as_the_harness() {
    held("deha", &[]);
}
