//! One flight's four elevon instances stepped on one, two and four threads give the same
//! deflections, energies and fault reports bit for bit, every FMU the project packages: an
//! instance computes the same whichever thread steps it (FMI 2.0 lets each instance be called
//! from one thread at a time; each worker thread makes its own instances and keeps them). A
//! fault is put on an instance a worker holds half-way through, so the calls routed to one
//! instance are checked too, and a step one instance refuses leaves the others as one thread
//! would. (Four threads on a two-core machine spin against each other: slower, the same.)

use aircraft::flight::{ActuatorEnergy, ElevonActuators};
use vsdeha_harness::fmu_elevons::{FaultReport, FmuElevons};
use vsdeha_tests::packaged;

/// 1.5 s at 1 ms: each elevon follows its own sine against its own hinge moment; at 0.75 s the
/// first fault of the FMU's enumeration, at the middle of its severities, on elevon 3 (a
/// worker's, for two or four threads). Every deflection, the energies at the end and elevon 3's
/// fault report.
fn fly(id: &str, threads: usize) -> (Vec<[f64; 4]>, [ActuatorEnergy; 4], FaultReport) {
    let fmu = packaged(id);
    let kinds = (vsdeha::fmi::model_by_identifier(id)
        .expect("a packaged FMU")
        .faults)();
    let (lo, hi) = kinds[0].severity_range;
    let dt = 1e-3;
    let mut e = FmuElevons::new(
        &fmu,
        &[],
        [1.2, 0.9, 0.9, 1.2],
        [0.01, 0.0, -0.01, 0.02],
        [200.0, 0.0, -300.0, 500.0],
        dt,
        0.1,
        threads,
    )
    .expect("four instances");
    let mut deflections = Vec::new();
    for n in 0..1500 {
        let t = n as f64 * dt;
        if n == 750 {
            e.set_fault(3, 1, 0.5 * (lo + hi))
                .expect("a fault on elevon 3");
        }
        let command = [0, 1, 2, 3].map(|k| 0.05 * (2.0 * (1.0 + k as f64) * t).sin());
        let hinge = [0, 1, 2, 3].map(|k| 800.0 * (3.0 * t + k as f64).cos());
        deflections.push(e.step(t, dt, &command, &hinge).expect("a step"));
    }
    // a hinge moment no actuator takes on elevon 1 (a worker's): the step fails, naming it,
    // and the other elevons have stepped as on one thread
    let refused = e
        .step(1.5, dt, &[0.0; 4], &[0.0, 1e12, 0.0, 0.0])
        .expect_err("a hinge moment of 1e12 N·m");
    assert!(refused.starts_with("elevon 1"), "{refused}");
    let energies = e.energies().expect("the energies");
    let report = e.fault_report(3).expect("elevon 3's faults");
    (deflections, energies, report)
}

#[test]
fn four_elevons_on_one_two_and_four_threads_agree_bit_for_bit() {
    for id in ["ideal", "vsdeha", "eha", "sha", "dha", "deha"] {
        let (d1, e1, f1) = fly(id, 1);
        assert!(d1.iter().flatten().all(|d| d.is_finite()), "{id}");
        for threads in [2, 4] {
            let (d, e, f) = fly(id, threads);
            let bits =
                |v: &[[f64; 4]]| -> Vec<u64> { v.iter().flatten().map(|x| x.to_bits()).collect() };
            assert!(
                bits(&d) == bits(&d1),
                "{id}: deflections differ on {threads} threads"
            );
            assert_eq!(
                format!("{e:?}"),
                format!("{e1:?}"),
                "{id}: energies on {threads} threads"
            );
            assert_eq!(f, f1, "{id}: elevon 3's faults on {threads} threads");
        }
    }
}
