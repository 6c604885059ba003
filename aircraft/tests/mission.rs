//! The sortie's segments flown on ADMIRE's ideal elevons, the first 30 s of each: every
//! segment trims at its condition and the flight control flies its pilot program without
//! departing (α inside the tables' −10…30°, altitude within 300 m of the trim's); the 360°
//! roll goes round once (the roll angle passes ±180°); and a mission's mistakes are refused
//! with the field named.

use aircraft::flight::{Flight, IdealElevons};
use aircraft::mission::Mission;
use aircraft::AircraftData;
use std::path::PathBuf;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../resources")
}

#[test]
fn every_sortie_segment_flies_on_the_ideal_elevons() {
    let r = resources();
    let mission = Mission::load(&r.join("missions/sortie.toml"), &r).unwrap();
    let total = mission.duration_s();
    assert!((3000.0..=4200.0).contains(&total), "{total} s");
    let data = AircraftData::load(&r.join(&mission.file.aircraft)).unwrap();
    for (seg, scenario) in mission.file.segments.iter().zip(&mission.scenarios) {
        let mut s = scenario.clone();
        s.duration_s = s.duration_s.min(30.0);
        let mut f = Flight::new(data.clone(), s).unwrap();
        let h0 = f.trim.altitude_m;
        let mut el = IdealElevons::new(&data, scenario.step_s, &f.trim);
        let (mut alpha, mut climb, mut rolled_over) = ((0.0f64, 0.0f64), 0.0f64, false);
        f.run(&mut el, |x| {
            let a = x.obs.condition.alpha_rad.to_degrees();
            alpha = (alpha.0.min(a), alpha.1.max(a));
            climb = climb.max((x.obs.altitude_m - h0).abs());
            rolled_over |= x.obs.roll_rad.abs() > 170f64.to_radians();
        })
        .unwrap();
        assert!(
            alpha.0 > -10.0 && alpha.1 < 30.0 && climb < 300.0,
            "{}: α {alpha:?}°, altitude {climb} m off",
            seg.name
        );
        if seg.manoeuvre == "roll-360" {
            assert!(rolled_over, "{}: never inverted", seg.name);
        }
    }
}

#[test]
fn a_mission_names_what_is_wrong() {
    let r = resources();
    let dir = std::env::temp_dir().join(format!("mission-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let base = std::fs::read_to_string(r.join("missions/short.toml")).unwrap();
    for (from, to, says) in [
        (
            "manoeuvre = \"roll-360\"",
            "manoeuvre = \"loop\"",
            "'loop' is not in",
        ),
        (
            "duration_s = 10.0",
            "duration_s = 10.0\nspeed = 1",
            "unknown field `speed`",
        ),
        ("mach = 0.5", "mach = 1.5", "outside Mach"),
        (
            "intensity = \"moderate\", seed = 2",
            "intensity = \"stormy\", seed = 2",
            "stormy",
        ),
    ] {
        let path = dir.join("m.toml");
        std::fs::write(&path, base.replacen(from, to, 1)).unwrap();
        let e = Mission::load(&path, &r).unwrap_err();
        assert!(e.contains(says) && e.contains("m.toml"), "{e}");
    }
}
