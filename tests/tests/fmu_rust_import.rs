//! The packaged vsdeha.fmu loaded with the `fmi` crate, as any FMI 2.0 importer would: what the
//! conformance battery (`conformance.rs`, every FMU) does not cover — instances on threads, and
//! single resource files missing or corrupt.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use vsdeha::fmi::surface::vr;
use vsdeha_tests::{edited_fmu, packaged_fmu};

fn import() -> Fmi2Import {
    fmi::import::from_path::<Fmi2Import>(packaged_fmu()).expect("FMU imports")
}

fn start(inst: &mut InstanceCS, stop: f64) {
    Common::setup_experiment(inst, None, 0.0, Some(stop)).unwrap();
    Common::enter_initialization_mode(inst).unwrap();
    Common::exit_initialization_mode(inst).unwrap();
}

/// The deflection command of the tests: −4.6° at 0.5 s (the thesis's LOE event), +6° at 1.2 s.
fn command(t: f64) -> f64 {
    (if t >= 0.5 { -4.6_f64 } else { 0.0 } + if t >= 1.2 { 10.6 } else { 0.0 }).to_radians()
}

/// A hinge moment that opposes and then assists the motion, N·m.
fn hinge(t: f64) -> f64 {
    600.0 * (std::f64::consts::PI * t).sin()
}

/// Deflection, extend-side pressure, pump speed, electrical energy, work on the load (the
/// VSDEHA's own value references 14, 17 and 26 from its table).
const OUT: [u32; 5] = [vr::DEFLECTION, 14, 17, vr::ENERGY_ELECTRICAL, 26];

fn run_fmu(inst: &mut InstanceCS, t0: f64, steps: usize, h: f64) -> Vec<[f64; 5]> {
    let mut rows = Vec::new();
    for k in 0..steps {
        let t = t0 + k as f64 * h;
        inst.set_real(
            &[vr::DEFLECTION_COMMAND, vr::HINGE_MOMENT],
            &[command(t), hinge(t)],
        )
        .unwrap();
        inst.do_step(t, h, true).unwrap();
        let mut out = [0.0; 5];
        inst.get_real(&OUT, &mut out).unwrap();
        rows.push(out);
    }
    rows
}

#[test]
fn instances_on_different_threads_do_not_interfere() {
    let results: Vec<Vec<[f64; 5]>> = (0..2)
        .map(|_| {
            std::thread::spawn(|| {
                let imp = import();
                let mut inst = imp.instantiate_cs("threaded", false, false).unwrap();
                start(&mut inst, 1.0);
                run_fmu(&mut inst, 0.0, 800, 1e-3)
            })
        })
        .collect::<Vec<_>>()
        .into_iter()
        .map(|h| h.join().unwrap())
        .collect();
    assert_eq!(results[0].len(), 800);
    for (a, b) in results[0].iter().zip(&results[1]) {
        assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
    }
}

/// One resource file missing or corrupt fails instantiation (the battery in `conformance.rs`
/// removes them all and changes the GUID, for every FMU).
#[test]
fn a_missing_or_corrupt_resource_fails_instantiation() {
    let missing = edited_fmu("missing-resource", |name, bytes| {
        (name != "resources/motor/induction_motor.toml").then_some(bytes)
    });
    let imp = fmi::import::from_path::<Fmi2Import>(&missing).unwrap();
    assert!(imp.instantiate_cs("m", false, true).is_err());

    let corrupt = edited_fmu("corrupt-resource", |name, bytes| {
        Some(if name == "resources/maps/pair_3_6/selection.csv" {
            b"pressure_bar,q_0.0_lpm\nx,y\n".to_vec()
        } else {
            bytes
        })
    });
    let imp = fmi::import::from_path::<Fmi2Import>(&corrupt).unwrap();
    assert!(imp.instantiate_cs("c", false, true).is_err());
}
