//! The packaged vsdeha.fmu loaded with the `fmi` crate, as any FMI 2.0 importer would.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiStatus;
use vsdeha::fmi::model::FmuModel;
use vsdeha::fmi::vsdeha_model::{vr, VsdehaFmu};
use vsdeha_tests::{edited_fmu, packaged_fmu, resources};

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

const OUT: [u32; 5] = [
    vr::DEFLECTION,
    vr::PRESSURE_EXTEND,
    vr::PUMP_SPEED,
    vr::ENERGY_ELECTRICAL,
    vr::ENERGY_CYLINDER_MECHANICAL,
];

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
fn importer_run_equals_the_in_process_model_bit_for_bit() {
    let imp = import();
    let mut inst = imp.instantiate_cs("elevon", false, true).unwrap();
    start(&mut inst, 2.0);
    let via_fmi = run_fmu(&mut inst, 0.0, 2000, 1e-3);

    let mut m = VsdehaFmu::load(&resources()).unwrap();
    m.initialize(0.0).unwrap();
    let mut in_process = Vec::new();
    for k in 0..2000 {
        let t = k as f64 * 1e-3;
        m.set_real(vr::DEFLECTION_COMMAND, command(t)).unwrap();
        m.set_real(vr::HINGE_MOMENT, hinge(t)).unwrap();
        m.do_step(1e-3).unwrap();
        in_process.push(OUT.map(|r| m.get_real(r)));
    }
    for (k, (a, b)) in via_fmi.iter().zip(&in_process).enumerate() {
        assert_eq!(
            a.map(f64::to_bits),
            b.map(f64::to_bits),
            "step {k}: {a:?} vs {b:?}"
        );
    }
    // and the surface follows the command: within the locker's 1 mm (1.15° on 0.05 m/rad) plus
    // the locked chamber's yield under the hinge moment (~0.25 mm), as tests/fmpy/check_fmu.py
    let final_deflection = via_fmi.last().unwrap()[0];
    assert!(
        (final_deflection - command(2.0)).abs() < 1.5f64.to_radians(),
        "{}°",
        final_deflection.to_degrees()
    );
}

#[test]
fn one_step_of_10_ms_equals_ten_of_1_ms() {
    let imp = import();
    let mut a = imp.instantiate_cs("a", false, false).unwrap();
    let mut b = imp.instantiate_cs("b", false, false).unwrap();
    start(&mut a, 1.0);
    start(&mut b, 1.0);
    for inst in [&mut a, &mut b] {
        inst.set_real(
            &[vr::DEFLECTION_COMMAND, vr::HINGE_MOMENT],
            &[(-4.6f64).to_radians(), 300.0],
        )
        .unwrap();
    }
    for k in 0..60 {
        let t = k as f64 * 0.01;
        a.do_step(t, 0.01, true).unwrap();
        for j in 0..10 {
            b.do_step(t + j as f64 * 0.001, 0.001, true).unwrap();
        }
    }
    let (mut xa, mut xb) = ([0.0; 5], [0.0; 5]);
    a.get_real(&OUT, &mut xa).unwrap();
    b.get_real(&OUT, &mut xb).unwrap();
    for (u, v) in xa.iter().zip(&xb) {
        assert!(
            (u - v).abs() <= 1e-12 * u.abs().max(1e-300),
            "{xa:?} vs {xb:?}"
        );
    }
}

#[test]
fn two_instances_in_one_process_are_independent() {
    let imp = import();
    let mut busy = imp.instantiate_cs("busy", false, false).unwrap();
    let mut quiet = imp.instantiate_cs("quiet", false, false).unwrap();
    let mut alone = imp.instantiate_cs("alone", false, false).unwrap();
    for i in [&mut busy, &mut quiet, &mut alone] {
        start(i, 1.0);
    }
    let _ = run_fmu(&mut busy, 0.0, 500, 1e-3);
    let mut q = [0.0; 5];
    let mut r = [0.0; 5];
    for k in 0..500 {
        let t = k as f64 * 1e-3;
        quiet.do_step(t, 1e-3, true).unwrap();
        alone.do_step(t, 1e-3, true).unwrap();
    }
    quiet.get_real(&OUT, &mut q).unwrap();
    alone.get_real(&OUT, &mut r).unwrap();
    assert_eq!(q.map(f64::to_bits), r.map(f64::to_bits));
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

fn assert_same(a: &[[f64; 5]], b: &[[f64; 5]], what: &str) {
    assert_eq!(a.len(), b.len());
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert_eq!(
            x.map(f64::to_bits),
            y.map(f64::to_bits),
            "{what}: step {k} differs: {x:?} vs {y:?}"
        );
    }
}

#[test]
fn restored_state_continues_bit_identically_also_in_another_instance() {
    let imp = import();
    let mut inst = imp.instantiate_cs("s", false, false).unwrap();
    start(&mut inst, 2.0);
    let _ = run_fmu(&mut inst, 0.0, 600, 1e-3);
    let state = inst.get_fmu_state().unwrap();
    let first = run_fmu(&mut inst, 0.6, 600, 1e-3);
    inst.set_fmu_state(&state).ok().unwrap();
    let again = run_fmu(&mut inst, 0.6, 600, 1e-3);
    assert_same(&first, &again, "restored in the same instance");

    let bytes = inst.serialize_fmu_state(&state).unwrap();
    let mut other = imp.instantiate_cs("other", false, false).unwrap();
    let restored = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&restored).ok().unwrap();
    let elsewhere = run_fmu(&mut other, 0.6, 600, 1e-3);
    assert_same(&first, &elsewhere, "deserialised into another instance");
}

/// Each bad call returns an error, never crashes, and fmi2Reset makes the instance usable.
#[test]
fn bad_calls_are_refused_and_reset_recovers() {
    let imp = import();
    let mut inst = imp.instantiate_cs("bad", false, true).unwrap();
    // fmi2DoStep before initialisation
    assert!(inst.do_step(0.0, 1e-3, true).is_err());
    Common::reset(&mut inst).unwrap();
    start(&mut inst, 1.0);
    type Refused = Box<dyn Fn(&mut InstanceCS) -> bool>;
    let cases: Vec<(&str, Refused)> = vec![
        (
            "NaN input",
            Box::new(|i: &mut InstanceCS| {
                i.set_real(&[vr::DEFLECTION_COMMAND], &[f64::NAN]).is_err()
            }),
        ),
        (
            "infinite input",
            Box::new(|i: &mut InstanceCS| {
                i.set_real(&[vr::HINGE_MOMENT], &[f64::INFINITY]).is_err()
            }),
        ),
        (
            "zero step",
            Box::new(|i: &mut InstanceCS| i.do_step(0.0, 0.0, true).is_err()),
        ),
        (
            "negative step",
            Box::new(|i: &mut InstanceCS| i.do_step(0.0, -1e-3, true).is_err()),
        ),
        (
            "gap in communication points",
            Box::new(|i: &mut InstanceCS| i.do_step(0.5, 1e-3, true).is_err()),
        ),
        (
            "fixed parameter after initialisation",
            Box::new(|i: &mut InstanceCS| i.set_real(&[vr::LEVER_ARM], &[0.06]).is_err()),
        ),
        (
            "unknown value reference",
            Box::new(|i: &mut InstanceCS| i.set_real(&[9999], &[1.0]).is_err()),
        ),
        (
            "unknown value reference on get",
            Box::new(|i: &mut InstanceCS| i.get_real(&[9999], &mut [0.0]).is_err()),
        ),
        (
            "setting an output",
            Box::new(|i: &mut InstanceCS| i.set_real(&[vr::DEFLECTION], &[0.1]).is_err()),
        ),
    ];
    for (what, call) in &cases {
        assert!(call(&mut inst), "{what} was accepted");
        Common::reset(&mut inst).unwrap();
        start(&mut inst, 1.0);
        // usable again
        inst.set_real(&[vr::DEFLECTION_COMMAND], &[0.02]).unwrap();
        inst.do_step(0.0, 1e-3, true)
            .unwrap_or_else(|e| panic!("after {what} and reset: {e:?}"));
        Common::reset(&mut inst).unwrap();
        start(&mut inst, 1.0);
    }
    // a parameter out of its declared range is refused before initialisation too
    Common::reset(&mut inst).unwrap();
    assert!(inst.set_real(&[vr::LEVER_ARM], &[-1.0]).is_err());
}

#[test]
fn wrong_guid_or_missing_resource_fails_instantiation() {
    let wrong_guid = edited_fmu("wrong-guid", |name, bytes| {
        if name == "modelDescription.xml" {
            Some(
                String::from_utf8(bytes)
                    .unwrap()
                    .replace(
                        vsdeha::fmi::vsdeha_model::INFO.guid,
                        "{00000000-0000-0000-0000-000000000000}",
                    )
                    .into_bytes(),
            )
        } else {
            Some(bytes)
        }
    });
    let imp = fmi::import::from_path::<Fmi2Import>(&wrong_guid).unwrap();
    assert!(imp.instantiate_cs("g", false, true).is_err());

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
