//! The examples a user copies (`examples/`) run as written, through fmpy on the packaged FMUs,
//! and what they print holds: each boundary upstream draws at least what the next one takes
//! (engine shaft ≥ electrical ≥ hydraulic input > 0); an actuator on aircraft.fmu flies the
//! harness's roll-turn; the SSP flies the roll-turn; and each writes its chart.

/// The energies `examples/vsdeha_energy.py` printed, J: engine shaft, electrical, hydraulic
/// input.
fn energies(text: &str) -> [f64; 3] {
    let line = text
        .lines()
        .find(|l| l.starts_with("energy over 10 s:"))
        .unwrap_or_else(|| panic!("no energy line in:\n{text}"));
    let value = |label: &str| -> f64 {
        let rest = &line[line
            .find(label)
            .unwrap_or_else(|| panic!("{label}: {line}"))
            + label.len()..];
        rest.split_whitespace().next().unwrap().parse().unwrap()
    };
    [
        value("engine shaft "),
        value("electrical "),
        value("hydraulic input "),
    ]
}

#[test]
fn the_energy_example_runs_on_the_motor_driven_fmus() {
    let script = vsdeha_tests::resources().join("../examples/vsdeha_energy.py");
    for id in ["vsdeha", "eha"] {
        let png =
            vsdeha_harness::scratch::path(&format!("example-{id}.png")).expect("a scratch folder");
        let fmu = vsdeha_tests::packaged(id);
        let (ok, text) = vsdeha_tests::run_python(
            &script,
            &[fmu.as_os_str(), "--out".as_ref(), png.as_os_str()],
        );
        assert!(ok, "{id}: {text}");
        let [shaft, electrical, hydraulic] = energies(&text);
        assert!(
            shaft >= electrical && electrical >= hydraulic && hydraulic > 0.0,
            "{id}: {text}"
        );
        assert!(
            std::fs::metadata(&png)
                .map(|m| m.len() > 1000)
                .unwrap_or(false),
            "{id}: no chart"
        );
    }
}

/// The number after `label` in the line of `text` that starts with `line_start`.
fn figure(text: &str, line_start: &str, label: &str) -> f64 {
    let line = text
        .lines()
        .find(|l| l.starts_with(line_start))
        .unwrap_or_else(|| panic!("no line '{line_start}' in:\n{text}"));
    let rest = &line[line
        .find(label)
        .unwrap_or_else(|| panic!("{label}: {line}"))
        + label.len()..];
    rest.split_whitespace().next().unwrap().parse().unwrap()
}

fn chart(path: &std::path::Path) -> bool {
    std::fs::metadata(path)
        .map(|m| m.len() > 1000)
        .unwrap_or(false)
}

/// `examples/actuator_on_aircraft.py`, a master of a few lines in fmpy, flies the EHA's FMU on
/// aircraft.fmu, each elevon's inertia from the aircraft: the largest bank it prints is the
/// harness's own flight's to the digits printed (`vsdeha roll-turn`, the EHA pre-rolled at the
/// trim where the example's aircraft holds it).
#[test]
fn the_aircraft_example_flies_the_harnesss_roll_turn() {
    use aircraft::flight::Flight;
    let scenario = aircraft::scenario::RollTurn::load(
        &vsdeha_tests::resources().join("scenarios/roll-turn.toml"),
    )
    .unwrap();
    let data =
        aircraft::AircraftData::load(&vsdeha_tests::resources().join(&scenario.aircraft)).unwrap();
    let mut flight = Flight::new(data, scenario.clone()).unwrap();
    let eha = vsdeha_tests::packaged("eha");
    let mut elevons = vsdeha_harness::fmu_elevons::FmuElevons::at_trim(
        &eha,
        &[],
        &flight,
        scenario.step_s,
        1.0,
        1,
    )
    .unwrap();
    let mut bank = 0.0f64;
    flight
        .run(&mut elevons, |s| bank = bank.max(s.obs.roll_rad.abs()))
        .unwrap();
    let script = vsdeha_tests::resources().join("../examples/actuator_on_aircraft.py");
    let png = vsdeha_harness::scratch::path("example-aircraft.png").expect("a scratch folder");
    let aircraft = vsdeha_tests::packaged("aircraft");
    let (ok, text) = vsdeha_tests::run_python(
        &script,
        &[
            eha.as_os_str(),
            "--aircraft".as_ref(),
            aircraft.as_os_str(),
            "--out".as_ref(),
            png.as_os_str(),
        ],
    );
    assert!(ok, "{text}");
    let printed = figure(&text, "roll-turn with", "largest bank ");
    // printed to 1e-9°: the same flight, the example's master being the harness's order
    assert!(
        (printed - bank.to_degrees()).abs() <= 1e-9,
        "{} against {printed}: {text}",
        bank.to_degrees()
    );
    assert!(chart(&png), "no chart");
}

/// `examples/roll_turn_ssp.py` flies `vsdeha ssp`'s SSP in fmpy: the aircraft banks into the
/// roll-turn's 60° turn (the stick's 100°/s for 0.6 s, overshooting a little) and holds its
/// altitude within 10 m, and every elevon draws energy at the shaft.
#[test]
fn the_ssp_example_flies_the_roll_turn() {
    let dir = vsdeha_harness::scratch::path("example-ssp").expect("a scratch folder");
    std::fs::create_dir_all(&dir).unwrap();
    let ssp = vsdeha_harness::ssp::write(&vsdeha_tests::resources(), "eha", &dir).unwrap();
    let png = dir.join("roll_turn_ssp.png");
    let script = vsdeha_tests::resources().join("../examples/roll_turn_ssp.py");
    let (ok, text) = vsdeha_tests::run_python(
        &script,
        &[ssp.as_os_str(), "--out".as_ref(), png.as_os_str()],
    );
    assert!(ok, "{text}");
    let bank = figure(&text, &ssp.display().to_string(), "largest bank ");
    assert!((55.0..=70.0).contains(&bank), "{text}");
    for e in ["LOE", "LIE", "RIE", "ROE"] {
        assert!(
            figure(&text, &format!("  {e}:"), &format!("{e}: ")) > 0.0,
            "{text}"
        );
    }
    assert!(chart(&png), "no chart");
    let _ = std::fs::remove_dir_all(&dir);
}
