//! `aircraft.fmu`, the aircraft and its flight control as an FMU: flown through FMI by the
//! harness it is the built-in aircraft's flight bit for bit (with ADMIRE's actuator and with
//! the VSDEHA's FMU on the elevons, pre-rolled by the harness or held by the FMU), and it
//! passes the checks of the conformance battery that apply to a model without the
//! surface-actuator interface (a wrong GUID and missing resources refused and start values in
//! their ranges run in the battery itself, tests/tests/conformance.rs), and these: the state
//! machine, one 10 ms step equal to ten of 1 ms, refused values losing nothing, independent
//! instances, reset, a saved state restored bit for bit.

use aircraft::flight::{ElevonActuators, Flight, IdealElevons};
use aircraft::scenario::RollTurn;
use aircraft::AircraftData;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiImport, FmiStatus};
use vsdeha::flight::fmu::vr;
use vsdeha_harness::aircraft_fmu::{fly, Coupling, Record};
use vsdeha_harness::fmu_elevons::FmuElevons;
use vsdeha_tests::{packaged, resources};

const OUTPUTS: [&str; 9] = [
    "roll",
    "altitude",
    "load_factor",
    "command_LOE",
    "command_LIE",
    "command_RIE",
    "command_ROE",
    "hinge_moment_LOE",
    "command_LC",
];

fn roll_turn() -> (AircraftData, RollTurn) {
    let scenario = RollTurn::load(&resources().join("scenarios/roll-turn.toml")).unwrap();
    let data = AircraftData::load(&resources().join(&scenario.aircraft)).unwrap();
    (data, scenario)
}

/// The built-in flight's samples as the FMU's records.
fn built_in(elevons: &mut dyn ElevonActuators, data: &AircraftData, s: &RollTurn) -> Vec<Record> {
    let mut flight = Flight::new(data.clone(), s.clone()).unwrap();
    let mut rows = Vec::new();
    flight
        .run(elevons, |x| {
            use aircraft::Surface::*;
            rows.push(Record {
                t: x.t,
                values: vec![
                    x.obs.roll_rad,
                    x.obs.altitude_m,
                    x.obs.load_factor,
                    x.commands.get(LeftOuterElevon),
                    x.commands.get(LeftInnerElevon),
                    x.commands.get(RightInnerElevon),
                    x.commands.get(RightOuterElevon),
                    x.hinge_moments.get(LeftOuterElevon),
                    x.commands.get(LeftCanard),
                ],
            })
        })
        .unwrap();
    rows
}

/// The records of the FMU from `from` on (the hold's left out) match the built-in flight's,
/// bit for bit, at every step.
fn assert_same_flight(fmu: &[Record], built_in: &[Record], from: usize) {
    assert!(fmu.len() >= built_in.len() + from, "{} records", fmu.len());
    for (a, b) in fmu[from..].iter().zip(built_in) {
        for (k, (x, y)) in a.values.iter().zip(&b.values).enumerate() {
            assert!(
                x.to_bits() == y.to_bits(),
                "{} at t = {} s of the flight: FMU {x}, built in {y}",
                OUTPUTS[k],
                b.t
            );
        }
    }
    let bank = built_in
        .iter()
        .map(|r| r.values[0].abs())
        .fold(0.0, f64::max);
    assert!(bank > 1.0, "the flight banks (largest {bank} rad)");
}

#[test]
fn with_admires_actuator_the_fmu_flies_the_built_in_flight_bit_for_bit() {
    let (data, s) = roll_turn();
    let trim = Flight::new(data.clone(), s.clone()).unwrap().trim;
    let reference = built_in(&mut IdealElevons::new(&data, s.step_s, &trim), &data, &s);
    let mut elevons = IdealElevons::new(&data, s.step_s, &trim);
    let fmu = fly(
        &packaged("aircraft"),
        &[("hold_before", 0.0)],
        &mut elevons,
        Coupling::Sequential,
        s.duration_s,
        s.step_s,
        &OUTPUTS,
    )
    .unwrap();
    assert_same_flight(&fmu, &reference, 0);
}

/// The VSDEHA's FMU on the elevons: pre-rolled by the harness at the trim (the FMU not held),
/// or held at the trim by the FMU for the same second (no pre-roll) — the same flight as the
/// built-in aircraft's either way.
#[test]
fn with_the_vsdehas_fmu_the_flight_is_the_built_in_one_held_or_pre_rolled() {
    let (data, mut s) = roll_turn();
    s.duration_s = 7.0;
    let vsdeha = packaged("vsdeha");
    let flight = Flight::new(data.clone(), s.clone()).unwrap();
    let pre_rolled = || FmuElevons::at_trim(&vsdeha, &[], &flight, s.step_s, 1.0, 1).unwrap();
    let reference = built_in(&mut pre_rolled(), &data, &s);
    let aircraft = packaged("aircraft");
    let fmu = fly(
        &aircraft,
        &[("hold_before", 0.0)],
        &mut pre_rolled(),
        Coupling::Sequential,
        s.duration_s,
        s.step_s,
        &OUTPUTS,
    )
    .unwrap();
    assert_same_flight(&fmu, &reference, 0);
    // the same FMUs not pre-rolled: the aircraft FMU holds them at the trim
    let mut unrolled = FmuElevons::at_trim(&vsdeha, &[], &flight, s.step_s, 0.0, 1).unwrap();
    let fmu = fly(
        &aircraft,
        &[("hold_before", 1.0)],
        &mut unrolled,
        Coupling::Sequential,
        s.duration_s + 1.0,
        s.step_s,
        &OUTPUTS,
    )
    .unwrap();
    assert_same_flight(&fmu, &reference, 1000);
}

// ---------------------------------------------------------------------------------------------
// The conformance checks that apply.

fn import() -> Fmi2Import {
    fmi::import::from_path::<Fmi2Import>(packaged("aircraft")).expect("imports")
}

fn started(
    imp: &Fmi2Import,
    name: &str,
    reals: &[(u32, f64)],
    integers: &[(u32, i32)],
) -> InstanceCS {
    let mut i = imp.instantiate_cs(name, false, true).expect("instantiates");
    Common::setup_experiment(&mut i, None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut i).unwrap();
    for &(r, v) in integers {
        i.set_integer(&[r], &[v]).unwrap();
    }
    for &(r, v) in reals {
        i.set_real(&[r], &[v]).unwrap();
    }
    Common::exit_initialization_mode(&mut i).unwrap();
    i
}

/// fmi2Reset, then the experiment set up again, into initialisation mode and (`initialise`)
/// out of it.
fn restart(i: &mut InstanceCS, initialise: bool) {
    Common::reset(i).unwrap();
    Common::setup_experiment(i, None, 0.0, None).unwrap();
    Common::enter_initialization_mode(i).unwrap();
    if initialise {
        Common::exit_initialization_mode(i).unwrap();
    }
}

/// Every Real output, as bits.
fn outputs(imp: &Fmi2Import, i: &mut InstanceCS) -> Vec<u64> {
    let refs: Vec<u32> = imp
        .model_description()
        .model_variables
        .variables
        .iter()
        .filter(|v| v.causality == fmi::schema::fmi2::Causality::Output)
        .map(|v| v.value_reference)
        .collect();
    let mut out = vec![0.0; refs.len()];
    i.get_real(&refs, &mut out).unwrap();
    out.iter().map(|x| x.to_bits()).collect()
}

/// The elevons driven by the flight's own commands, with no lag: the aircraft rolls.
fn step_with_commands_as_deflections(i: &mut InstanceCS, t: f64, h: f64) {
    let mut c = [0.0; 4];
    i.get_real(&[42, 43, 44, 45], &mut c).unwrap();
    i.set_real(&[2, 3, 4, 5], &c).unwrap();
    i.do_step(t, h, true).unwrap();
}

fn run(i: &mut InstanceCS, imp: &Fmi2Import, t0: f64, n: usize, h: f64) -> Vec<Vec<u64>> {
    (0..n)
        .map(|k| {
            step_with_commands_as_deflections(i, t0 + k as f64 * h, h);
            outputs(imp, i)
        })
        .collect()
}

#[test]
fn calls_in_a_wrong_state_are_refused_and_reset_makes_it_usable() {
    let imp = import();
    let mut i = imp.instantiate_cs("states", false, true).unwrap();
    assert!(
        i.do_step(0.0, 1e-3, true).is_err(),
        "a step before initialisation"
    );
    assert!(Common::exit_initialization_mode(&mut i).is_err());
    restart(&mut i, true);
    assert!(
        i.do_step(0.5, 1e-3, true).is_err(),
        "a step that does not continue the last"
    );
    restart(&mut i, true);
    i.do_step(0.0, 1e-3, true).unwrap();
}

/// The flight control is discrete at the internal step, so ten 1 ms steps are one 10 ms step
/// exactly when the inputs are held; a step that is not a whole number of internal steps is
/// discarded, and the instance reports it.
#[test]
fn one_10_ms_step_equals_ten_1_ms_steps_and_a_fraction_is_refused() {
    let imp = import();
    let (mut a, mut b) = (
        started(&imp, "ten", &[], &[]),
        started(&imp, "one", &[], &[]),
    );
    let mut c = [0.0; 4];
    for k in 0..700 {
        let t = k as f64 * 1e-2;
        // the elevons at the command of the start of each 10 ms, held
        a.get_real(&[42, 43, 44, 45], &mut c).unwrap();
        a.set_real(&[2, 3, 4, 5], &c).unwrap();
        b.set_real(&[2, 3, 4, 5], &c).unwrap();
        for j in 0..10 {
            a.do_step(t + j as f64 * 1e-3, 1e-3, true).unwrap();
        }
        b.do_step(t, 1e-2, true).unwrap();
        assert_eq!(outputs(&imp, &mut a), outputs(&imp, &mut b), "t = {t} s");
    }
    let mut roll = [0.0];
    a.get_real(&[15], &mut roll).unwrap();
    assert!(roll[0].abs() > 0.5, "the aircraft rolled: {} rad", roll[0]);
    let f = &mut started(&imp, "fraction", &[], &[]);
    assert!(f.do_step(0.0, 1.5e-3, true).is_err(), "1.5 steps of 1 ms");
}

/// A value outside its range, not a number, or a fixed parameter after initialisation is
/// refused (the instance then in its error state, as FMI 2.0 §2.1.3 has it) and the value in
/// force kept; fmi2Reset makes the instance usable again.
#[test]
fn refused_values_lose_nothing() {
    let imp = import();
    let mut i = imp.instantiate_cs("refused", false, true).unwrap();
    // (what, value reference, value, whether it is set after initialisation)
    let bad: [(&str, u32, f64, bool); 5] = [
        ("Mach 5", vr::MACH, 5.0, false),
        ("Mach NaN", vr::MACH, f64::NAN, false),
        ("an LOE deflection of 3 rad", vr::DEFLECTION + 2, 3.0, true),
        (
            "an infinite LOE deflection",
            vr::DEFLECTION + 2,
            f64::INFINITY,
            true,
        ),
        ("Mach 0.6 after initialisation", vr::MACH, 0.6, true),
    ];
    for (what, r, value, initialised) in bad {
        restart(&mut i, initialised);
        if initialised {
            i.do_step(0.0, 1e-3, true).unwrap();
        }
        let (mut before, mut after) = ([0.0], [0.0]);
        i.get_real(&[r], &mut before).unwrap();
        assert!(i.set_real(&[r], &[value]).is_err(), "{what} was accepted");
        i.get_real(&[r], &mut after).unwrap();
        assert_eq!(before, after, "{what}: the value in force changed");
    }
    restart(&mut i, false);
    assert!(
        i.set_integer(&[vr::TURBULENCE], &[7]).is_err(),
        "turbulence 7"
    );
    restart(&mut i, true);
    i.do_step(0.0, 1e-3, true).unwrap();
}

/// fmi2GetFMUstate in the roll-in (turbulent, so the gusts' generator is saved too), then
/// fmi2SetFMUstate: the run continues bit for bit as it did the first time, in the same
/// instance and, serialised and deserialised, in another; a corrupt state is refused.
#[test]
fn a_restored_state_continues_bit_identically() {
    let imp = import();
    let gusty = |name: &str| {
        started(
            &imp,
            name,
            &[],
            &[(vr::TURBULENCE, 2), (vr::TURBULENCE_SEED, 11)],
        )
    };
    let mut i = gusty("saved");
    run(&mut i, &imp, 0.0, 620, 1e-2);
    let state = i.get_fmu_state().unwrap();
    let first = run(&mut i, &imp, 6.2, 300, 1e-2);
    i.set_fmu_state(&state).ok().unwrap();
    assert!(
        run(&mut i, &imp, 6.2, 300, 1e-2) == first,
        "set again, the run differs"
    );
    let bytes = i.serialize_fmu_state(&state).unwrap();
    let mut other = gusty("restored");
    let restored = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&restored).ok().unwrap();
    assert!(
        run(&mut other, &imp, 6.2, 300, 1e-2) == first,
        "deserialised elsewhere, the run differs"
    );
    let mut corrupt = bytes.clone();
    let k = corrupt.len() / 2;
    corrupt[k..].fill(b'x');
    assert!(
        other
            .deserialize_fmu_state(&corrupt)
            .and_then(|s| other.set_fmu_state(&s).ok())
            .is_err(),
        "a corrupt state was set"
    );
}

/// Two instances with different parameters (one in turbulence) do not disturb each other, and
/// a reset instance flies as a fresh one.
#[test]
fn instances_are_independent_and_reset_is_fresh() {
    let imp = import();
    let alone = {
        let mut i = started(&imp, "alone", &[], &[]);
        run(&mut i, &imp, 0.0, 800, 1e-2)
    };
    let mut a = started(&imp, "together", &[], &[]);
    let mut other = started(&imp, "gusty", &[(vr::MACH, 0.7)], &[(vr::TURBULENCE, 2)]);
    let mut together = Vec::new();
    for k in 0..800 {
        let t = k as f64 * 1e-2;
        together.extend(run(&mut a, &imp, t, 1, 1e-2));
        run(&mut other, &imp, t, 1, 1e-2);
    }
    assert!(
        alone == together,
        "an instance in turbulence disturbed another"
    );
    restart(&mut a, true);
    assert!(
        run(&mut a, &imp, 0.0, 800, 1e-2) == alone,
        "reset is not fresh"
    );
}
