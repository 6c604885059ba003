//! `vsdeha tradeoff --mission`: every design point flown through a mission too, on this
//! machine's cores or on a local Dask cluster of two workers, gives the same points byte for
//! byte; each point flies with its own parameters, and the mission's calm hold is measured.

mod common;

use common::scratch;

const PLAN: &str = r#"description = "ADMIRE's actuator at its bandwidth and at half of it"
requirement = "requirements/elevon-actuator.toml"
scenario = "scenarios/roll-turn.toml"
[[architecture]]
actuator = "ideal"
design = "ADMIRE's own"
[[architecture.point]]
name = "energy design"
[[architecture.point]]
name = "half the bandwidth"
parameters = { bandwidth = 10.0 }
"#;

#[test]
fn a_mission_flies_every_point_alike_on_either_engine() {
    let dir = scratch("tradeoff", "mission");
    let plan = dir.join("plan.toml");
    std::fs::write(&plan, PLAN).unwrap();
    let points = |engine: &[&str], name: &str| {
        let out = dir.join(name);
        let args = [
            "tradeoff",
            "--plan",
            plan.to_str().unwrap(),
            "--mission",
            "resources/missions/short.toml",
            "--out",
            out.to_str().unwrap(),
        ];
        common::succeeds_on(&args, engine);
        assert!(
            out.join("front_ideal_short.svg").is_file(),
            "the mission's front"
        );
        std::fs::read_to_string(out.join("points.csv")).unwrap()
    };
    let local = points(&["--engine", "local"], "local");
    let dask = points(&["--engine", "dask", "--workers", "2"], "dask");
    assert!(local == dask, "local:\n{local}\ndask:\n{dask}");

    let head: Vec<&str> = local.lines().next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = local
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 2, "{local}");
    let value = |r: &[&str], name: &str| -> f64 {
        let k = head.iter().position(|h| *h == name).unwrap();
        r[k].parse().unwrap_or_else(|_| panic!("{name}: {local}"))
    };
    let energy: Vec<f64> = rows
        .iter()
        .map(|r| value(r, "mission_energy_engine_shaft_j"))
        .collect();
    assert!(energy.iter().all(|e| *e > 0.0), "{local}");
    assert!(energy[0] != energy[1], "the two points fly alike: {local}");
    // the short mission's calm hold measured, and ADMIRE's actuator holding still in it
    for r in &rows {
        let calm = value(r, "mission_worst_calm_hold_ratio");
        assert!((0.0..0.05).contains(&calm), "{local}");
    }
}
