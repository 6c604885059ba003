//! `vsdeha timing`: the speed figures of the book, measured on this machine (wall clock,
//! best of a few runs). Benchmarks, not tests: nothing here asserts a speed.

use crate::bench::{run_case, Scenario};
use crate::fmu_parameters::ParameterSetting;
use aircraft::flight::{Flight, IdealElevons};
use aircraft::scenario::RollTurn;
use aircraft::AircraftData;
use clap::Args;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use std::path::Path;
use std::time::Instant;
use vsdeha::fmi::model::FmuModel;
use vsdeha::fmi::surface::vr;
use vsdeha::motor::MotorModelKind;
use vsdeha::vsdeha::fmu::VsdehaFmu;

#[derive(Args)]
pub struct TimingArgs {
    /// repetitions of each measurement (the best is reported)
    #[arg(long, default_value_t = 3)]
    pub repeat: usize,
}

fn best<T>(n: usize, mut f: impl FnMut() -> Result<T, String>) -> Result<f64, String> {
    let mut best = f64::INFINITY;
    for _ in 0..n {
        let t = Instant::now();
        f()?;
        best = best.min(t.elapsed().as_secs_f64());
    }
    Ok(best)
}

/// One instance of `import` made and stepped `n` times by `h` on the inputs `at(k)` gives for
/// step `k`, the deflection read after each step, as an importer does; `numerics` set first
/// where given (the project's parameter: 0 fast, 1 the reference).
fn step_through_fmi(
    import: &Fmi2Import,
    n: usize,
    h: f64,
    numerics: Option<f64>,
    at: impl Fn(usize) -> [f64; 2],
) -> Result<(), String> {
    let mut inst = import
        .instantiate_cs("timing", false, false)
        .map_err(|e| e.to_string())?;
    if let Some(value) = numerics {
        ParameterSetting::new(import, "timing", "numerics", value)?
            .apply(&mut inst)
            .map_err(|e| format!("numerics: {e}"))?;
    }
    Common::setup_experiment(&mut inst, None, 0.0, None).map_err(|e| format!("{e:?}"))?;
    Common::enter_initialization_mode(&mut inst).map_err(|e| format!("{e:?}"))?;
    Common::exit_initialization_mode(&mut inst).map_err(|e| format!("{e:?}"))?;
    let mut out = [0.0];
    for k in 0..n {
        let t = k as f64 * h;
        inst.set_real(&[vr::DEFLECTION_COMMAND, vr::HINGE_MOMENT], &at(k))
            .map_err(|e| format!("{e:?}"))?;
        inst.do_step(t, h, true).map_err(|e| format!("{e:?}"))?;
        inst.get_real(&[vr::DEFLECTION], &mut out)
            .map_err(|e| format!("{e:?}"))?;
        std::hint::black_box(out[0]);
    }
    Ok(())
}

/// The left outer elevon's command and hinge moment at every step of the roll-turn flown with
/// ideal actuators: what an actuator FMU is fed in the flight, replayed open loop.
struct Recorded<'a> {
    inner: IdealElevons,
    inputs: &'a mut Vec<[f64; 2]>,
}

impl aircraft::flight::ElevonActuators for Recorded<'_> {
    fn step(
        &mut self,
        t: f64,
        dt: f64,
        commands_rad: &[f64; 4],
        hinge_moments_nm: &[f64; 4],
    ) -> Result<[f64; 4], String> {
        self.inputs.push([commands_rad[0], hinge_moments_nm[0]]);
        self.inner.step(t, dt, commands_rad, hinge_moments_nm)
    }
}

/// The command profile of the FMU timing: steps and a hinge moment.
fn inputs(t: f64) -> [f64; 2] {
    let cmd = ((t * 0.5).floor() as i64 % 2) as f64 * (-4.6f64).to_radians();
    [cmd, 500.0 * (t * 1.3).sin()]
}

pub fn run(resources: &Path, a: TimingArgs) -> Result<(), String> {
    if a.repeat == 0 {
        return Err("--repeat 0: each figure needs at least one run".into());
    }
    // 1. the bench cycle with the coupled dq motor
    let mut scenario = Scenario::load(&resources.join("scenarios/bench-fig7-1.toml"))
        .map_err(|e| e.to_string())?;
    let mut case = scenario.cases[0].clone();
    case.motor_model = Some(MotorModelKind::Dq);
    scenario.cases = vec![case.clone()];
    let wall = best(a.repeat, || {
        run_case(resources, &scenario, &case, &mut |_| {})
            .map(|_| ())
            .map_err(|e| e.to_string())
    })?;
    println!(
        "VSDEHA bench cycle, dq motor coupled: {:.0} s simulated in {:.3} s → {:.0}× real time",
        scenario.duration_s,
        wall,
        scenario.duration_s / wall
    );

    // 2. the FMU through the fmi crate against the same model in process
    let scratch = crate::scratch::Scratch::new("timing").map_err(|e| e.to_string())?;
    let fmu = crate::package::package("vsdeha", resources, scratch.path(), None)?;
    let import: Fmi2Import = fmi::import::from_path(&fmu).map_err(|e| e.to_string())?;
    let (duration, h) = (20.0, 1e-3);
    let n = (duration / h) as usize;
    let in_process = best(a.repeat, || {
        let mut m = VsdehaFmu::load(resources)?;
        m.initialize(0.0)?;
        for k in 0..n {
            let u = inputs(k as f64 * h);
            m.set_real(vr::DEFLECTION_COMMAND, u[0])?;
            m.set_real(vr::HINGE_MOMENT, u[1])?;
            m.do_step(h)?;
            std::hint::black_box(m.get_real(vr::DEFLECTION));
        }
        Ok(())
    })?;
    let via_fmi = best(a.repeat, || {
        step_through_fmi(&import, n, h, None, |k| inputs(k as f64 * h))
    })?;
    println!(
        "elevon VSDEHA, {duration} s at 1 ms steps: in process {in_process:.3} s ({:.0}× real time), through FMI {via_fmi:.3} s ({:.0}×): FMI costs {:+.1} %",
        duration / in_process,
        duration / via_fmi,
        100.0 * (via_fmi / in_process - 1.0)
    );
    // every elevon FMU through FMI, the same 20 s: one instance stepped by its importer
    let mut each = Vec::new();
    let ids = crate::package::identifiers();
    let packaged = crate::package::package_named(&ids, resources, scratch.path(), None)?;
    for (id, path) in ids.iter().zip(&packaged) {
        let import: Fmi2Import = fmi::import::from_path(path).map_err(|e| e.to_string())?;
        let wall = best(a.repeat, || {
            step_through_fmi(&import, n, h, None, |k| inputs(k as f64 * h))
                .map_err(|e| format!("{id}: {e}"))
        })?;
        each.push(format!("{id} {:.0}×", duration / wall));
    }
    println!(
        "every elevon FMU through FMI, {duration} s at 1 ms steps, instantiation included: {}",
        each.join(", ")
    );
    // 3. every elevon FMU fed what the left outer elevon is fed in the roll-turn (flown with
    //    ideal actuators, replayed open loop), and held as long at its first sample, from the
    //    FMU's own initial state: fast numerics and reference
    let rt = RollTurn::load(&resources.join("scenarios/roll-turn.toml"))?;
    let data = AircraftData::load(&resources.join(&rt.aircraft))?;
    let mut recorded = Vec::new();
    {
        let mut f = Flight::new(data.clone(), rt.clone())?;
        let inner = IdealElevons::new(&data, rt.step_s, &f.trim);
        f.run(
            &mut Recorded {
                inner,
                inputs: &mut recorded,
            },
            |_| {},
        )?;
    }
    let (n_rt, h_rt) = (recorded.len(), rt.step_s);
    let flown = n_rt as f64 * h_rt;
    println!(
        "every elevon FMU through FMI at {} ms steps, fed the left outer elevon's command and hinge moment of the roll-turn ({flown:.0} s, open loop), and held {flown:.0} s at its first sample from the FMU's initial state: real-time factor, fast numerics / reference (— where the FMU has one numerics)",
        h_rt * 1e3
    );
    for (id, path) in ids.into_iter().zip(&packaged) {
        let import: Fmi2Import = fmi::import::from_path(path).map_err(|e| e.to_string())?;
        let declares = crate::fmu_parameters::reference(&import, "numerics").is_some();
        let mut cells = Vec::new();
        for (what, held) in [("hold", true), ("roll-turn", false)] {
            let mut pair = Vec::new();
            for numerics in if declares { vec![0.0, 1.0] } else { vec![0.0] } {
                let wall = best(a.repeat, || {
                    step_through_fmi(&import, n_rt, h_rt, declares.then_some(numerics), |k| {
                        recorded[if held { 0 } else { k }]
                    })
                    .map_err(|e| format!("{id}: {e}"))
                })?;
                pair.push(format!("{:.0}×", flown / wall));
            }
            if !declares {
                pair.push("—".into());
            }
            cells.push(format!("{what} {}", pair.join(" / ")));
        }
        println!("  {id}: {}", cells.join(", "));
    }

    // 4. the aircraft with ideal actuators through the roll-turn
    let wall = best(a.repeat, || {
        let mut f = Flight::new(data.clone(), rt.clone())?;
        let mut el = IdealElevons::new(&data, rt.step_s, &f.trim);
        f.run(&mut el, |s| {
            std::hint::black_box(s.t);
        })
    })?;
    println!(
        "aircraft with ideal actuators, roll-turn: {:.0} s simulated in {:.4} s → {:.0}× real time",
        rt.duration_s,
        wall,
        rt.duration_s / wall
    );

    // 5. one flight's four elevons, VSDEHA FMUs, stepped on this thread and on the machine's
    //    cores (the aircraft stays on the flight's thread)
    let cores = crate::cores().min(4);
    let mut elevon_walls = Vec::new();
    for threads in if cores > 1 { vec![1, cores] } else { vec![1] } {
        let wall = best(a.repeat, || {
            let mut f = Flight::new(data.clone(), rt.clone())?;
            let mut el =
                crate::fmu_elevons::FmuElevons::at_trim(&fmu, &[], &f, rt.step_s, 1.0, threads)?;
            f.run(&mut el, |s| {
                std::hint::black_box(s.t);
            })
        })?;
        elevon_walls.push(wall);
    }
    match elevon_walls[..] {
        [one, on_cores] => println!(
            "roll-turn with VSDEHA FMUs on the four elevons, pre-roll included: {one:.2} s on one thread, {on_cores:.2} s with the elevons on {cores} ({:.2}× faster)",
            one / on_cores
        ),
        _ => println!(
            "roll-turn with VSDEHA FMUs on the four elevons, pre-roll included: {:.2} s on this machine's one thread",
            elevon_walls[0]
        ),
    }

    // 6. the whole default comparison, as `vsdeha roll-turn` runs it: packaging, every
    //    architecture on the four elevons in parallel, files, charts
    let out = crate::scratch::Scratch::new("timing-rt").map_err(|e| e.to_string())?;
    let mut quiet_runs = 0;
    let wall = best(a.repeat, || {
        let args = crate::roll_turn::RollTurnArgs {
            scenario: resources.join("scenarios/roll-turn.toml"),
            actuators: vec![],
            out: out.path().to_path_buf(),
            step_ms: None,
            sweep: false,
            sweep_leakage_lpm: vec![],
            sweep_supply_mpa: vec![],
            reference_numerics: false,
            previous_control: false,
        };
        quiet_runs = crate::roll_turn::run(resources, args)?.len();
        Ok(())
    })?;
    println!(
        "roll-turn comparison, {quiet_runs} actuators × 4 elevons + aircraft, {:.0} s: {wall:.2} s wall (packaging, runs, files and charts)",
        rt.duration_s
    );
    Ok(())
}
