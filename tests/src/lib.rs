//! Shared helpers of the integration tests: the repository's resources and cached runs.

pub mod envelope;

use std::path::PathBuf;
use vsdeha::motor::MotorModelKind;
use vsdeha::vsdeha::VsdehaConfig;
use vsdeha::vsdeha::{RodInput, Vsdeha, VsdehaData};
use vsdeha_harness::bench::{run_case, CaseResult, Scenario};

/// The Python with fmpy, Dask, SALib and matplotlib: `VSDEHA_PYTHON`, else the repository's
/// `.venv` (which `bash .ci/run`, the README's test command, creates).
pub fn python() -> PathBuf {
    if let Some(p) = std::env::var_os("VSDEHA_PYTHON") {
        return PathBuf::from(p);
    }
    let venv = resources().join("../.venv/bin/python");
    assert!(
        venv.is_file(),
        "no Python with fmpy: run `bash .ci/run` (the README's test command) to create .venv"
    );
    venv
}

/// Runs the Python `script` with `args`: whether it succeeded, and what it printed (standard
/// output, then standard error).
pub fn run_python(script: &std::path::Path, args: &[&std::ffi::OsStr]) -> (bool, String) {
    let out = std::process::Command::new(python())
        .arg(script)
        .args(args)
        .output()
        .expect("python runs");
    let text = format!(
        "{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.success(), text)
}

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

/// The cases of a run with the reduced drive (named `…-reduced`), or those without it.
pub fn with_reduced_drive(runs: &[CaseResult], reduced: bool) -> Vec<&CaseResult> {
    runs.iter()
        .filter(|c| c.name.ends_with("-reduced") == reduced)
        .collect()
}

/// The five stage energies of Table 7.3 (eq. 7.1–7.5): electrical, shaft, pump hydraulic,
/// cylinder hydraulic, cylinder mechanical, J.
pub fn stages(c: &CaseResult) -> [f64; 5] {
    c.energy.stages_j()
}

/// Every stage of the chain carries less than the one before, and the whole balance closes
/// to 0.5 % of the electrical input.
pub fn assert_energy_chain_decreases_and_closes(runs: &[CaseResult]) {
    for c in runs {
        let s = stages(c);
        for w in s.windows(2) {
            assert!(w[0] > w[1], "{}: {s:?}", c.name);
        }
        assert!(
            c.energy_balance_residual < 5e-3,
            "{}: {:.2e}",
            c.name,
            c.energy_balance_residual
        );
    }
}

/// An actuator built on its configuration's own `[surface]`, as an FMU builds it: the rod then
/// carries the surface's inertia besides the piston.
pub fn on_its_surface<A: vsdeha::architecture::SurfaceArchitecture>(
    c: A::Config,
    data: &A::Data,
    x0_m: f64,
    f0_n: f64,
) -> A {
    let k = A::surface(&c).expect("the configuration has a [surface] table");
    A::build(c, data, &k, x0_m, f0_n).expect("the actuator builds")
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
    a.advance(2.0, &hold).unwrap();
    let e0 = a.state.energy.electrical_j();
    a.advance(3.0, &hold).unwrap();
    assert_eq!(
        a.active_units(),
        0,
        "idling means no unit switched to the supply"
    );
    (a.state.energy.electrical_j() - e0) / 3.0
}

/// A characterisation pin: `got` within `band` (relative) of our figure `pinned`, the figure the
/// book quotes beside a thesis target that is missed. A change that moves it fails here.
pub fn assert_pinned(what: &str, got: f64, pinned: f64, band: f64) {
    assert!(
        (got - pinned).abs() <= band * pinned.abs(),
        "{what}: {got:.4} moved from our {pinned} (± {:.1} %): update the book with it",
        band * 100.0
    );
}

/// Relative difference.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The release cdylib that `cargo build --release --workspace` (`.ci/run`) builds beside the
/// test executables (cargo does not build a dependency's cdylib for tests), checked to be built
/// from the sources these tests were.
pub fn fmu_library() -> PathBuf {
    vsdeha_harness::package::default_library()
        .unwrap_or_else(|e| panic!("{e} (`bash .ci/run` builds it first)"))
}

/// Every FMU of the library, the aircraft's included, packaged once per test process:
/// (identifier, path).
fn every_packaged() -> &'static [(String, PathBuf)] {
    static FMUS: std::sync::OnceLock<Vec<(String, PathBuf)>> = std::sync::OnceLock::new();
    FMUS.get_or_init(|| {
        let lib = fmu_library();
        // the folder these were once packaged into, one per process beside the library and
        // never removed
        let _ = std::fs::remove_dir_all(lib.parent().expect("profile dir").join("test-fmu"));
        let out = vsdeha_harness::scratch::folder("test-fmu").expect("a scratch folder");
        let paths = vsdeha_harness::package::package_all(&resources(), &out, Some(&lib))
            .expect("packaging");
        vsdeha::fmi::every_fmu()
            .map(|m| m.identifier.to_string())
            .zip(paths)
            .collect()
    })
}

/// Every FMU of the library, the aircraft's included: (identifier, path).
pub fn all_packaged_fmus() -> Vec<(String, PathBuf)> {
    every_packaged().to_vec()
}

/// Every actuator FMU of the family, packaged once per test process: (identifier, path).
pub fn packaged_fmus() -> Vec<(String, PathBuf)> {
    every_packaged()
        .iter()
        .filter(|(id, _)| vsdeha::fmi::model_by_identifier(id).is_some())
        .cloned()
        .collect()
}

/// The packaged FMU of this identifier (an actuator's or the aircraft's).
pub fn packaged(identifier: &str) -> PathBuf {
    every_packaged()
        .iter()
        .find(|(id, _)| id == identifier)
        .map(|(_, p)| p.clone())
        .unwrap_or_else(|| panic!("no FMU '{identifier}'"))
}

/// `vsdeha roll-turn`'s arguments for `scenario` with the packaged FMUs `ids` (by path: a name
/// would rebuild the FMU library inside the test run), written to `out`, nothing else asked for.
pub fn roll_turn_args(
    ids: &[&str],
    scenario: PathBuf,
    out: PathBuf,
) -> vsdeha_harness::roll_turn::RollTurnArgs {
    vsdeha_harness::roll_turn::RollTurnArgs {
        scenario,
        actuators: ids
            .iter()
            .map(|id| packaged(id).display().to_string())
            .collect(),
        out,
        step_ms: None,
        sweep: false,
        sweep_leakage_lpm: vec![],
        sweep_supply_mpa: vec![],
        reference_numerics: false,
        previous_control: false,
    }
}

/// The packaged `vsdeha.fmu`.
pub fn packaged_fmu() -> PathBuf {
    packaged("vsdeha")
}

/// A copy of the packaged `vsdeha.fmu` with `edit` applied to each (name, bytes) entry; `None`
/// drops it.
pub fn edited_fmu(name: &str, edit: impl Fn(&str, Vec<u8>) -> Option<Vec<u8>>) -> PathBuf {
    edited("vsdeha", name, edit)
}

/// A copy of the packaged FMU `identifier` with `edit` applied to each (name, bytes) entry;
/// `None` drops it. The copy is `<identifier>-<name>.fmu` beside the packaged one.
pub fn edited(
    identifier: &str,
    name: &str,
    edit: impl Fn(&str, Vec<u8>) -> Option<Vec<u8>>,
) -> PathBuf {
    use std::io::{Read, Write};
    let src = packaged(identifier);
    let dst = src.with_file_name(format!("{identifier}-{name}.fmu"));
    let mut zin = zip::ZipArchive::new(std::fs::File::open(&src).unwrap()).unwrap();
    let mut zout = zip::ZipWriter::new(std::fs::File::create(&dst).unwrap());
    for i in 0..zin.len() {
        let mut f = zin.by_index(i).unwrap();
        let entry = f.name().to_string();
        let mut bytes = Vec::new();
        f.read_to_end(&mut bytes).unwrap();
        if let Some(b) = edit(&entry, bytes) {
            zout.start_file(entry, zip::write::SimpleFileOptions::default())
                .unwrap();
            zout.write_all(&b).unwrap();
        }
    }
    zout.finish().unwrap();
    dst
}

/// Inputs that hold the rod at `x` m against `force` N (no spring).
pub fn hold(x: f64, force: f64) -> vsdeha::actuator::RodInput {
    vsdeha::actuator::RodInput {
        position_reference_m: x,
        external_force_n: force,
        load_stiffness_n_m: 0.0,
    }
}
