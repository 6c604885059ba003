//! `vsdeha uncertainty`: its indices give the answers a reader can work out, the same plan
//! and seed give the same result, a bad plan is refused by line,
//! and the re-pricing it relies on is what flying again gives.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use vsdeha::fmi::model::FmuModel;
use vsdeha::fmi::surface::vr;
use vsdeha_harness::mission_sweep::{Engine, Where};
use vsdeha_harness::uncertainty::{run, UncertaintyArgs};
use vsdeha_tests::{resources, roll_turn_args};

fn temp(name: &str) -> PathBuf {
    vsdeha_harness::scratch::path(&format!("uncertainty-{name}")).expect("a scratch folder")
}

/// A roll-turn summary of the five architectures, flown once.
fn summary() -> &'static Path {
    static OUT: OnceLock<PathBuf> = OnceLock::new();
    OUT.get_or_init(|| {
        let out = temp("roll-turn");
        let args = roll_turn_args(
            &["vsdeha", "eha", "sha", "dha", "deha"],
            resources().join("scenarios/roll-turn.toml"),
            out.clone(),
        );
        vsdeha_harness::roll_turn::run(&resources(), args).expect("flies");
        out.join("summary.json")
    })
}

fn plan(name: &str, body: &str) -> PathBuf {
    let p = temp(name).with_extension("toml");
    std::fs::write(
        &p,
        format!("description = \"a test\"\nbase_samples = 64\nseed = 3\nfuel = \"installation/fuel.toml\"\n{body}"),
    )
    .expect("writes");
    p
}

fn run_plan(plan: PathBuf, out: &str) -> Result<serde_json::Value, String> {
    let out = temp(out);
    run(
        &resources(),
        UncertaintyArgs {
            plan,
            roll_turn: summary().to_path_buf(),
            mission: None,
            out: out.clone(),
            python: Some(vsdeha_tests::python()),
            on: Where {
                engine: Engine::Local,
                scheduler: None,
                workers: None,
            },
        },
    )?;
    let text = std::fs::read_to_string(out.join("uncertainty.json")).expect("written");
    Ok(serde_json::from_str(&text).expect("JSON"))
}

const TWO: &str = "[[parameter]]\nfile = \"eha/elevon.toml\"\nkey = \"engine_shaft.generator.efficiency\"\n[[parameter]]\nfile = \"installation/parts.toml\"\nkey = \"motor.envelope_density_kg_m3\"\n";

/// The generator alone prices an EHA's energy (total index 1) and the motor's envelope
/// density, which weighs nothing, enters neither energy nor fuel (0), within the bootstrap's
/// confidence.
#[test]
fn the_indices_give_the_known_answers() {
    let u = run_plan(plan("known", TWO), "known").expect("runs");
    let ix = &u["indices"];
    let st = |out: &str, k: usize| ix[out]["ST"][k].as_f64().expect("ST");
    let conf = |out: &str, k: usize| ix[out]["ST_conf"][k].as_f64().expect("conf");
    for a in ["eha", "vsdeha", "deha"] {
        let key = format!("energy:{a}");
        assert!(
            (st(&key, 0) - 1.0).abs() <= 0.05 + conf(&key, 0),
            "{key}: {}",
            st(&key, 0)
        );
        assert!(st(&key, 1).abs() < 1e-12, "{key}: {}", st(&key, 1));
    }
    for a in ["eha", "vsdeha", "sha", "dha", "deha"] {
        assert!(st(&format!("fuel:{a}"), 1).abs() < 1e-12, "fuel:{a}");
    }
}

/// The same plan and seed give the same rows, outputs and indices, byte for byte.
#[test]
fn the_same_plan_gives_the_same_answer() {
    let (a, b) = (
        run_plan(plan("same", TWO), "same-a").expect("runs"),
        run_plan(plan("same", TWO), "same-b").expect("runs"),
    );
    for key in ["spread", "p_less", "indices"] {
        assert_eq!(a[key], b[key], "{key}");
    }
    let csv = |d: &str| std::fs::read(temp(d).join("cases.csv")).expect("cases.csv");
    assert_eq!(csv("same-a"), csv("same-b"));
}

/// A key written without a range, or a key no code reads, is refused with the plan's line.
#[test]
fn a_bad_plan_is_refused_by_line() {
    let e = run_plan(
        plan(
            "plain",
            "[[parameter]]\nfile = \"installation/parts.toml\"\nkey = \"cylinder.proof_factor\"\n",
        ),
        "plain",
    )
    .expect_err("no range");
    assert!(e.contains("line 7") && e.contains("without a range"), "{e}");
    let e = run_plan(plan("unknown", "spare = 1\n"), "unknown").expect_err("unknown key");
    assert!(e.contains("line 5") && e.contains("spare"), "{e}");
    let e = run_plan(
        plan(
            "flown",
            "[[parameter]]\nfile = \"sha/sha.toml\"\nkey = \"supply_pressure_pa\"\n",
        ),
        "flown",
    )
    .expect_err("flown, not priced");
    assert!(e.contains("line 7"), "{e}");
}

/// Flies `id` through a fixed duty with `set` applied: (shaft, bus drawn, pump delivered,
/// pump pressure, time).
fn fly(id: &str, set: &dyn Fn(&mut Box<dyn FmuModel>)) -> [f64; 5] {
    let kind = vsdeha::fmi::model_by_identifier(id).expect("listed");
    let mut m = (kind.instantiate)(&resources()).expect("instantiates");
    set(&mut m);
    m.initialize(0.0).expect("initialises");
    let mut t = 0.0;
    for k in 0..1500 {
        let command = if (k / 300) % 2 == 0 { 0.08 } else { -0.05 };
        m.set_real(vr::DEFLECTION_COMMAND, command)
            .expect("command");
        let deflection = m.get_real(vr::DEFLECTION);
        m.set_real(vr::HINGE_MOMENT, 400.0 * deflection)
            .expect("load");
        m.do_step(1e-3).expect("steps");
        t += 1e-3;
    }
    [
        m.get_real(vr::ENERGY_ENGINE_SHAFT),
        m.get_real(vr::ENERGY_BUS_DRAWN),
        m.get_real(vr::ENERGY_PUMP_DELIVERED),
        m.get_real(vr::PUMP_OUTLET_PRESSURE),
        t,
    ]
}

/// Every price the study samples without flying, changed on the FMU and flown again, gives the
/// energy the nominal flight's booked parts re-priced give: to 1e-9 of it. The bus and the
/// pump's delivery are the same flights' (the prices do not reach the dynamics).
#[test]
fn re_pricing_equals_flying_again() {
    let nominal = |id| fly(id, &|_| {});
    for id in ["eha", "sha", "dha"] {
        let n = nominal(id);
        let cases: Vec<(&str, u32, f64)> = if id == "eha" {
            vec![("generator", 390, 0.82)]
        } else {
            vec![
                ("generator", 390, 0.82),
                ("standby", 391, 2600.0),
                ("efficiency", 392, 0.86),
                ("sharing", 490, 14.0),
            ]
        };
        for (what, r, v) in cases {
            let c = fly(id, &|m| {
                if r == 490 {
                    m.set_integer(r, v as i32).expect("sets");
                } else {
                    m.set_real(r, v).expect("sets");
                }
            });
            assert_eq!(
                (c[1], c[2]),
                (n[1], n[2]),
                "{id} {what}: the flight changed"
            );
            let mut g = 0.90;
            let mut pump = vsdeha::engine_shaft::CentralPump {
                rated_flow_m3_s: 1.6667e-3,
                rated_overall_efficiency: 0.88,
                standby_power_w: 1750.0,
                actuators_sharing_standby: 9,
            };
            match r {
                390 => g = v,
                391 => pump.standby_power_w = v,
                392 => pump.rated_overall_efficiency = v,
                _ => pump.actuators_sharing_standby = v as u32,
            }
            let repriced = n[1] / g
                + if id == "eha" {
                    0.0
                } else {
                    pump.standby_share_w() * n[4] + n[2] / pump.incremental_efficiency(n[3])
                };
            assert!(
                ((c[0] - repriced) / c[0]).abs() < 1e-9,
                "{id} {what}: flown {} re-priced {repriced}",
                c[0]
            );
        }
    }
}

/// A mission's booked parts re-priced at the prices it flew with give the shaft energy it
/// booked, segment by segment summed: to 1e-12 where every hold is booked when it happens, to
/// 1e-4 where a deferred hold books its standby share up to 10 ms after a segment's end (the
/// DHA's).
#[test]
fn a_mission_re_priced_at_its_own_prices_is_what_it_booked() {
    let out = temp("short-mission");
    let args = vsdeha_harness::mission::MissionArgs {
        mission: resources().join("missions/short.toml"),
        actuators: ["vsdeha", "eha", "sha", "dha", "deha"]
            .iter()
            .map(|id| vsdeha_tests::packaged(id).display().to_string())
            .collect(),
        out: out.clone(),
        elevon_threads: 1,
        reference_numerics: false,
        previous_control: false,
        requirement: resources().join("requirements/elevon-actuator.toml"),
    };
    vsdeha_harness::mission::run(&resources(), args).expect("flies");
    let path = out.join("summary.json");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).expect("summary")).expect("JSON");
    for m in vsdeha_harness::uncertainty::mission_booked(&summary, &path).expect("booked") {
        let (mut priced, mut booked) = (0.0, 0.0);
        for x in &m.segments {
            priced += vsdeha_harness::uncertainty::segment_energy(x, &m.boundary).expect("priced");
            booked += x[3];
        }
        let rel = ((priced - booked) / booked).abs();
        // the FMU prices each step and sums, the re-pricing prices the sums: rounding over
        // about 1e6 steps, n·ε ≈ 1e-10 at worst (measured 1e-12); the DHA's deferred holds book
        // their standby up to 10 ms late
        let tolerance = if m.actuator == "dha" { 1e-4 } else { 1e-9 };
        assert!(rel < tolerance, "{}: {rel:e}", m.actuator);
    }
}

/// A flown parameter (the motors' free-run loss, flown in the short mission) beside a priced
/// one, two base samples: 14 flights.
const FLOWN: &str = "mission = \"missions/short.toml\"\n[[parameter]]\nfile = \"vsdeha/elevon.toml\"\nkey = \"motor.free_run_loss_scale\"\nfmu_parameter = \"motor_free_run_loss_scale\"\n[[parameter]]\nfile = \"sha/sha.toml\"\nkey = \"engine_shaft.generator.efficiency\"\n";

fn small(name: &str) -> PathBuf {
    let p = plan(name, FLOWN);
    let text = std::fs::read_to_string(&p).expect("written");
    std::fs::write(&p, text.replace("base_samples = 64", "base_samples = 2")).expect("writes");
    p
}

/// A small flown plan: every flight re-priced at its own prices is what it booked; each
/// motor drive's flights draw more the more free-run loss they were flown with, inside the
/// range; the flown parameter moves nothing it does not enter (the same plan on Dask:
/// harness/tests/uncertainty.rs).
#[test]
fn a_flown_parameter_moves_the_flights_it_enters() {
    let u = run_plan(small("flown"), "flown").expect("runs");
    let results: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(temp("flown").join("flights/results.json")).expect("flights"),
    )
    .expect("JSON");
    let flights = results["rows"].as_array().expect("rows");
    assert_eq!(
        flights.len(),
        14,
        "4 distinct draws × 3 motor drives + the SHA and the DHA"
    );
    for f in flights {
        // a row's totals are flattened into it
        let b: vsdeha_harness::standby::BoundaryParameters =
            serde_json::from_value(f["boundary_parameters"].clone()).expect("priced");
        let num = |k: &str| f[k].as_f64().unwrap_or(0.0);
        let priced = b
            .price(
                num("energy_bus_drawn_j"),
                num("energy_pump_delivered_j"),
                4.0 * num("flown_s"),
            )
            .expect("a price");
        let booked = num("energy_engine_shaft_j");
        // as in the test above: rounding, and the DHA's deferred holds booked late
        let tolerance = if f["actuator"] == "dha" { 1e-4 } else { 1e-9 };
        assert!(
            (priced - booked).abs() <= tolerance * booked,
            "{}: re-priced {priced} J, booked {booked} J",
            f["actuator"]
        );
    }
    for act in ["vsdeha", "eha", "deha"] {
        let mut drawn: Vec<(f64, f64)> = flights
            .iter()
            .filter(|f| f["actuator"] == act)
            .map(|f| {
                let scale = f["parameters"]["motor_free_run_loss_scale"].as_f64();
                (
                    scale.expect("flown with it"),
                    f["energy_engine_shaft_j"].as_f64().unwrap(),
                )
            })
            .collect();
        drawn.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(drawn.len(), 4, "{act}: {drawn:?}");
        assert!(
            drawn.iter().all(|(s, _)| (0.5..=2.0).contains(s)),
            "{act}: {drawn:?}"
        );
        assert!(
            drawn.windows(2).all(|w| w[1].1 > w[0].1),
            "{act}: {drawn:?}"
        );
    }
    let st = |output: &str| u["indices"][output]["ST"][0].as_f64().expect("an index");
    for act in ["vsdeha", "eha", "deha"] {
        assert!(
            st(&format!("flown-energy:{act}")) > 0.05,
            "{act}: the free-run loss is flown"
        );
        assert_eq!(
            st(&format!("energy:{act}")),
            0.0,
            "{act}: the roll-turn hour is not flown"
        );
    }
    for act in ["sha", "dha"] {
        assert_eq!(
            st(&format!("flown-energy:{act}")),
            0.0,
            "{act} has no motor"
        );
    }
}

/// A flown parameter the FMU lacks, one without a mission to fly it in, or one another
/// architecture carries with a range no entry flies, is refused with the plan's line.
#[test]
fn a_bad_flown_parameter_is_refused_by_line() {
    let e = run_plan(
        plan(
            "lacks",
            &FLOWN.replace("\"motor_free_run_loss_scale\"", "\"free_run\""),
        ),
        "lacks",
    )
    .expect_err("no such parameter");
    assert!(
        e.contains("line 9") && e.contains("no Real parameter 'free_run'"),
        "{e}"
    );
    let e = run_plan(
        plan(
            "no-mission",
            FLOWN.trim_start_matches("mission = \"missions/short.toml\"\n"),
        ),
        "no-mission",
    )
    .expect_err("no mission");
    assert!(
        e.contains("line 7") && e.contains("names no mission"),
        "{e}"
    );
    // the motor drives' housekeeping alone: the line-fed control units carry another range
    let e = run_plan(
        plan(
            "uncovered",
            "mission = \"missions/short.toml\"\n[[parameter]]\nfile = \"vsdeha/elevon.toml\"\nkey = \"engine_shaft.housekeeping_power_w\"\nfmu_parameter = \"housekeeping_power\"\n",
        ),
        "uncovered",
    )
    .expect_err("the SHA's housekeeping is flown by no entry");
    assert!(
        e.contains("line 8") && e.contains("which no entry flies"),
        "{e}"
    );
}
