//! `vsdeha mission` on a packaged FMU: the short mission (resources/missions/short.toml, a calm
//! hold, a roll and pitch doublets in moderate turbulence, an approach at Mach 0.3) flown with
//! the SHA. Every segment is flown to its end; the timeseries has one row per output interval; summary.json has the keys a user reads; and a second flight, its four
//! elevons stepped on two threads, gives the same timeseries and segment energies bit for bit.

use vsdeha_harness::mission::{run, MissionArgs};
use vsdeha_tests::{packaged, resources};

#[test]
fn a_mission_books_every_segment_and_repeats_itself() {
    let sha = packaged("sha");
    let fly = |out: &std::path::Path, elevon_threads: u32| {
        let _ = std::fs::remove_dir_all(out);
        run(
            &resources(),
            MissionArgs {
                mission: resources().join("missions/short.toml"),
                actuators: vec![sha.to_string_lossy().into_owned()],
                out: out.to_path_buf(),
                elevon_threads,
                reference_numerics: false,
                previous_control: false,
                requirement: resources().join("requirements/elevon-actuator.toml"),
            },
        )
        .expect("the mission")
    };
    let base = vsdeha_harness::scratch::path("mission").expect("a scratch folder");
    let (a, b) = (base.join("a"), base.join("b"));
    let runs = fly(&a, 1);
    assert_eq!(runs.len(), 1);
    let r = &runs[0];
    assert!(r.completed, "{:?}", r.error);
    assert_eq!(r.segments.len(), 4);
    assert!((r.flown_s - 62.0).abs() < 1e-9, "{} s", r.flown_s);
    assert!(r.segments.iter().all(|s| s.completed));
    let series = std::fs::read_to_string(a.join("sha/timeseries.csv")).unwrap();
    assert_eq!(series.lines().count(), 1 + 620);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(a.join("summary.json")).unwrap()).unwrap();
    let seg = &json["runs"][0]["segments"][1];
    assert_eq!(seg["name"], "roll");
    assert!(json["duration_s"].is_number() && seg["duration_s"].is_number());
    for key in [
        "energy_hydraulic_input_j",
        "energy_electrical_j",
        "energy_engine_shaft_j",
    ] {
        assert!(seg["surfaces"]["LOE"][key].is_number(), "{key}");
    }
    assert_eq!(json["runs"][0]["completed"], true);
    // the calm hold is judged by the closed-loop lines, a manoeuvre is not
    let hold = &json["runs"][0]["segments"][0]["hold"];
    assert!(
        hold["residual"]["normal_acceleration_g"].is_number(),
        "{hold}"
    );
    assert!(seg["hold"].is_null());
    // the second flight steps its four elevons on two threads (one on a one-core machine)
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get().min(2));
    let again = fly(&b, threads as u32);
    let again_series = std::fs::read_to_string(b.join("sha/timeseries.csv")).unwrap();
    assert!(series == again_series, "the second flight differs");
    let energies = |r: &vsdeha_harness::mission::Run| serde_json::to_string(&r.segments).unwrap();
    assert_eq!(energies(r), energies(&again[0]));
}
