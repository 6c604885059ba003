//! The FMU family through the `fmi` crate: one library serves every model; two different FMUs
//! in one process do not interfere; a state saved by one model is refused by another; the
//! ideal actuator FMU responds as ADMIRE's actuator; out-of-range inputs are refused or clamped
//! as the interface says.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::Fmi2Res;
use fmi::traits::FmiStatus;
use vsdeha::fmi::surface::vr;
use vsdeha_tests::packaged;

fn import(id: &str) -> Fmi2Import {
    fmi::import::from_path::<Fmi2Import>(packaged(id)).expect("FMU imports")
}

fn start(inst: &mut InstanceCS) {
    Common::setup_experiment(inst, None, 0.0, None).unwrap();
    Common::enter_initialization_mode(inst).unwrap();
    Common::exit_initialization_mode(inst).unwrap();
}

fn run(inst: &mut InstanceCS, t0: f64, n: usize, command: f64, hinge: f64) -> Vec<f64> {
    (0..n)
        .map(|k| {
            let t = t0 + k as f64 * 1e-3;
            inst.set_real(
                &[vr::DEFLECTION_COMMAND, vr::HINGE_MOMENT],
                &[command, hinge],
            )
            .unwrap();
            inst.do_step(t, 1e-3, true).unwrap();
            let mut d = [0.0];
            inst.get_real(&[vr::DEFLECTION], &mut d).unwrap();
            d[0]
        })
        .collect()
}

#[test]
fn two_different_fmus_in_one_process_do_not_interfere() {
    let (vi, ii) = (import("vsdeha"), import("ideal"));
    let alone = {
        let mut i = ii.instantiate_cs("ideal-alone", false, false).unwrap();
        start(&mut i);
        run(&mut i, 0.0, 400, -0.08, 200.0)
    };
    let mut v = vi.instantiate_cs("vsdeha", false, false).unwrap();
    let mut i = ii.instantiate_cs("ideal", false, false).unwrap();
    start(&mut v);
    start(&mut i);
    let mut together = Vec::new();
    for k in 0..400 {
        let t = k as f64 * 1e-3;
        run(&mut v, t, 1, 0.05, 300.0);
        together.extend(run(&mut i, t, 1, -0.08, 200.0));
    }
    assert_eq!(
        alone.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        together.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
}

#[test]
fn a_state_saved_by_one_model_is_refused_by_another() {
    let (vi, ii) = (import("vsdeha"), import("ideal"));
    let mut v = vi.instantiate_cs("vsdeha", false, false).unwrap();
    start(&mut v);
    run(&mut v, 0.0, 50, 0.05, 0.0);
    let state = v.get_fmu_state().unwrap();
    let bytes = v.serialize_fmu_state(&state).unwrap();
    let mut i = ii.instantiate_cs("ideal", false, false).unwrap();
    start(&mut i);
    let foreign = i.deserialize_fmu_state(&bytes).unwrap();
    assert!(
        i.set_fmu_state(&foreign).ok().is_err(),
        "a VSDEHA state was accepted by the ideal FMU"
    );
    // and a corrupt one (one byte flipped in the model's part) never crashes
    let mut corrupt = bytes.clone();
    let k = corrupt.len() / 2;
    corrupt[k] ^= 0x5a;
    Common::reset(&mut v).unwrap();
    start(&mut v);
    let bad = v.deserialize_fmu_state(&corrupt).unwrap();
    assert!(
        v.set_fmu_state(&bad).ok().is_err(),
        "a state with a byte flipped was accepted"
    );
    // refused whole: the instance, reset, runs on as a fresh one
    Common::reset(&mut v).unwrap();
    start(&mut v);
    assert!(run(&mut v, 0.0, 10, 0.05, 0.0)
        .iter()
        .all(|d| d.is_finite()));
}

/// ADMIRE's actuator on a −4.6° step (the thesis's LOE event): 5 % of the step is reached at
/// 0.020 + 0.05·ln 20 = 0.170 s (SPEC §6; thesis 0.168 s).
#[test]
fn the_ideal_fmu_responds_as_admires_actuator() {
    let ii = import("ideal");
    let mut i = ii.instantiate_cs("ideal", false, false).unwrap();
    start(&mut i);
    let step = (-4.6f64).to_radians();
    let d = run(&mut i, 0.0, 500, step, 0.0);
    let t = d
        .iter()
        .position(|x| (x - step).abs() <= 0.05 * step.abs())
        .unwrap() as f64
        * 1e-3
        + 1e-3;
    assert!((t - 0.170).abs() <= 0.002, "{t} s");
}

#[test]
fn out_of_range_inputs_are_refused_or_clamped() {
    for id in ["ideal", "vsdeha"] {
        let imp = import(id);
        let mut i = imp.instantiate_cs("range", false, false).unwrap();
        start(&mut i);
        // the documented abuse: a hinge moment of -1e300 N·m is refused, never NaN later
        assert!(i.set_real(&[vr::HINGE_MOMENT], &[-1e300]).is_err(), "{id}");
        Common::reset(&mut i).unwrap();
        start(&mut i);
        // beyond the surface travel: clamped, with a warning
        let r = i.set_real(&[vr::DEFLECTION_COMMAND], &[0.9]);
        assert!(matches!(r, Ok(Fmi2Res::Warning)), "{id}: {r:?}");
        let mut c = [0.0];
        i.get_real(&[vr::DEFLECTION_COMMAND], &mut c).unwrap();
        assert!((c[0] - 30f64.to_radians()).abs() < 1e-12, "{id}: {}", c[0]);
        i.do_step(0.0, 1e-3, true).unwrap();
        let mut e = [0.0];
        i.get_real(&[vr::ENERGY_BALANCE_RESIDUAL], &mut e).unwrap();
        assert!(e[0].is_finite(), "{id}");
    }
}

/// Several threads packaging the same FMU into one folder (as the tests of one process do)
/// while another opens it: every open finds a whole archive, and nothing is left beside it.
#[test]
fn packaging_in_parallel_never_shows_a_half_written_archive() {
    let out = vsdeha_harness::scratch::path("parallel-package").expect("a scratch folder");
    let _ = std::fs::remove_dir_all(&out);
    let resources = vsdeha_tests::resources();
    let lib = vsdeha_tests::fmu_library();
    let package = || vsdeha_harness::package::package("ideal", &resources, &out, Some(&lib));
    let path = package().expect("packages");
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                for _ in 0..8 {
                    package().expect("packages");
                }
            });
        }
        s.spawn(|| {
            for _ in 0..200 {
                let file = std::fs::File::open(&path).expect("the FMU is there");
                let zip = zip::ZipArchive::new(file).expect("a whole archive");
                assert!(zip.len() >= 3, "{} entries", zip.len());
            }
        });
    });
    let left: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, vec![std::ffi::OsString::from("ideal.fmu")]);
    let _ = std::fs::remove_dir_all(&out);
}

/// A parameter is set as the type the model description declares it: `numerics` is an
/// Integer, set whole and read back as such; `surface_inertia` a Real; a fraction for an
/// Integer and a name the FMU lacks are refused, naming the parameter.
#[test]
fn parameters_are_set_as_the_type_the_fmu_declares() {
    use vsdeha_harness::fmu_parameters::ParameterSetting;
    let imp = import("vsdeha");
    let numerics = ParameterSetting::new(&imp, "vsdeha.fmu", "numerics", 1.0).expect("declared");
    assert!(numerics.is_integer());
    let inertia = ParameterSetting::new(&imp, "vsdeha.fmu", "surface_inertia", 0.6).unwrap();
    assert!(!inertia.is_integer());
    let half = ParameterSetting::new(&imp, "vsdeha.fmu", "numerics", 0.5).unwrap_err();
    assert!(half.contains("'numerics' is an Integer, 0.5"), "{half}");
    let none = ParameterSetting::new(&imp, "vsdeha.fmu", "no_such", 1.0).unwrap_err();
    assert!(none.contains("has no parameter 'no_such'"), "{none}");
    let mut inst = imp.instantiate_cs("typed", false, true).unwrap();
    numerics.apply(&mut inst).expect("an Integer set whole");
    inertia.apply(&mut inst).expect("a Real");
    start(&mut inst);
    let mut i = [0];
    inst.get_integer(&[numerics.reference()], &mut i).unwrap();
    let mut r = [0.0];
    inst.get_real(&[inertia.reference()], &mut r).unwrap();
    assert_eq!((i[0], r[0]), (1, 0.6));
}
