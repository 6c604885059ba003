//! The aircraft model and its flight control: trim, open-loop instability, level flight and
//! coordinated turns under the FCS, the ideal actuator's response time.

use aircraft::flight::{Flight, IdealElevons};
use aircraft::ideal_actuator::IdealActuator;
use aircraft::scenario::RollTurn;
use aircraft::simulation::Aircraft;
use aircraft::trim::trim;
use aircraft::AircraftData;
use std::path::PathBuf;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../resources")
}

fn data() -> AircraftData {
    AircraftData::load(&resources().join("aircraft/admire.toml")).unwrap()
}

fn scenario(bank_deg: f64, duration: f64, hold_altitude: bool) -> RollTurn {
    let mut s = RollTurn::load(&resources().join("scenarios/roll-turn.toml")).unwrap();
    s.duration_s = duration;
    s.pilot.bank_deg = vec![[0.0, 0.0], [1.0, 0.0], [1.0, bank_deg]];
    s.pilot.hold_altitude = hold_altitude;
    s.pilot.roll_rate_deg_s.clear();
    s.pilot.bank_gain_per_s = Some(3.0);
    s
}

/// The trim at M 0.5 / 1000 m closes its equations, at an α the lift balance brackets by hand:
/// W = 9100 kg × 9.80665 = 89.24 kN on q̄·S = 15.73 kPa × 45 m² needs C_L ≈ 0.126, which the
/// clean table reaches between α 2° (0.105) and 4° (0.217). (ADMIRE's own trim, 2.53°, is held
/// in `admire.rs`.)
#[test]
fn trim_residuals_vanish() {
    let t = trim(&data(), 0.5, 1000.0).unwrap();
    for r in t.residual {
        assert!(r < 1e-6, "{:?}", t.residual);
    }
    assert!(
        (2.0..4.0).contains(&t.alpha_rad.to_degrees()),
        "α {}",
        t.alpha_rad.to_degrees()
    );
}

/// Cmα > 0: left alone at its trim, the airframe departs in pitch within seconds.
#[test]
fn without_flight_control_the_trimmed_aircraft_diverges_in_pitch() {
    let d = data();
    let t = trim(&d, 0.5, 1000.0).unwrap();
    let mut s = t.state;
    // a 0.1° nudge in angle of attack
    let v = t.airspeed_m_s;
    let a = t.alpha_rad + 0.1f64.to_radians();
    s.velocity_body_m_s = nalgebra::Vector3::new(v * a.cos(), 0.0, v * a.sin());
    let mut ac = Aircraft::new(d.clone(), s, t.throttle * d.engine.max_thrust_n);
    for _ in 0..3000 {
        ac.step(1e-3, &t.surfaces, t.throttle);
    }
    let alpha = ac.observe(&t.surfaces).condition.alpha_rad;
    assert!(
        (alpha - t.alpha_rad).abs().to_degrees() > 5.0,
        "α moved only to {}°",
        alpha.to_degrees()
    );
}

/// With the FCS (pitch-rate command, zero stick) the same aircraft holds level flight for
/// 60 s within 5 m.
#[test]
fn with_flight_control_it_holds_level_flight_for_a_minute() {
    let d = data();
    let mut f = Flight::new(d.clone(), scenario(0.0, 60.0, false)).unwrap();
    let h0 = f.trim.altitude_m;
    // the same 0.1° nudge
    let v = f.trim.airspeed_m_s;
    let a = f.trim.alpha_rad + 0.1f64.to_radians();
    f.aircraft.state.velocity_body_m_s = nalgebra::Vector3::new(v * a.cos(), 0.0, v * a.sin());
    let mut el = IdealElevons::new(&d, 1e-3, &f.trim);
    let mut worst: f64 = 0.0;
    f.run(&mut el, |s| {
        worst = worst.max((s.obs.altitude_m - h0).abs())
    })
    .unwrap();
    assert!(worst < 5.0, "altitude strayed {worst} m");
}

/// In a steady coordinated level turn at bank φ the heading turns at g·tanφ/V, within 2 %. The
/// course of the velocity is the heading here, and φ the bank of the lift vector about the
/// velocity (the body's Euler roll differs from it by ~α·sinφ).
#[test]
fn coordinated_turn_rate_is_g_tan_phi_over_v() {
    let d = data();
    let mut f = Flight::new(d.clone(), scenario(45.0, 30.0, true)).unwrap();
    let mut el = IdealElevons::new(&d, 1e-3, &f.trim);
    let mut samples = Vec::new();
    f.run(&mut el, |s| {
        samples.push((
            s.t,
            s.obs.course_rad,
            s.obs.lift_bank_rad,
            s.obs.condition.airspeed_m_s,
            s.obs.climb_rate_m_s,
        ))
    })
    .unwrap();
    // average over the last 6 s, once the altitude-holding pull has settled
    let tail: Vec<_> = samples.iter().filter(|s| s.0 >= 24.0).collect();
    let (a, b) = (tail.first().unwrap(), tail.last().unwrap());
    let mut dpsi = b.1 - a.1;
    if dpsi < -std::f64::consts::PI {
        dpsi += 2.0 * std::f64::consts::PI;
    }
    let rate = dpsi / (b.0 - a.0);
    let phi = tail.iter().map(|s| s.2).sum::<f64>() / tail.len() as f64;
    let v = tail.iter().map(|s| s.3).sum::<f64>() / tail.len() as f64;
    let climb = tail.iter().map(|s| s.4.abs()).fold(0.0, f64::max);
    assert!(climb < 2.0, "not level: climb rate up to {climb} m/s");
    let expect = aircraft::G * phi.tan() / v;
    assert!(
        ((rate - expect) / expect).abs() < 0.02,
        "turn rate {rate} vs g·tanφ/V {expect} (φ {}°)",
        phi.to_degrees()
    );
}

/// ADMIRE's actuator (20 ms delay, then 20 rad/s first order) answers a −4.6° step in about
/// 0.020 + 3/20 = 0.17 s to the 5 % band — the thesis's 0.168 s (§7.4.1), within 10 %.
/// Response time here is always the first entry into the band of ±5 % of the step around the
/// command, the definition used for every actuator.
#[test]
fn ideal_actuator_response_time_matches_the_thesis() {
    let dt = 1e-3;
    let mut a = IdealActuator::new(
        20.0,
        0.02,
        dt,
        -std::f64::consts::FRAC_PI_6,
        std::f64::consts::FRAC_PI_6,
        150f64.to_radians(),
        0.0,
    );
    let target = (-4.6f64).to_radians();
    let mut t = 0.0;
    let mut response = None;
    while t < 1.0 {
        let d = a.step(dt, target);
        t += dt;
        if response.is_none() && (d - target).abs() <= 0.05 * target.abs() {
            response = Some(t);
        }
    }
    let r = response.unwrap();
    assert!(((r - 0.168) / 0.168).abs() < 0.10, "{r} s");
}

/// Above Mach 0.62 the pitch channel commands load factor (ADMIRE): at Mach 0.8 a 45° level turn
/// holds its altitude with the load factor at 1/cos 45° = 1.41 g.
#[test]
fn load_factor_command_at_high_mach_holds_a_level_turn() {
    let d = data();
    let mut s = scenario(45.0, 20.0, true);
    s.mach = 0.8;
    let mut f = Flight::new(d.clone(), s).unwrap();
    let h0 = f.trim.altitude_m;
    let mut el = IdealElevons::new(&d, 1e-3, &f.trim);
    let mut worst: f64 = 0.0;
    let mut tail = Vec::new();
    f.run(&mut el, |x| {
        assert!(
            x.obs.condition.mach > 0.62,
            "stays in the load-factor regime"
        );
        worst = worst.max((x.obs.altitude_m - h0).abs());
        if x.t > 15.0 {
            tail.push(x.obs.load_factor);
        }
    })
    .unwrap();
    let n = tail.iter().sum::<f64>() / tail.len() as f64;
    assert!(worst < 50.0, "altitude strayed {worst} m");
    assert!(
        (n - 2f64.sqrt()).abs() < 0.05 * 2f64.sqrt(),
        "load factor {n}"
    );
}

/// A pilot key the flight would not read is refused with its line: the roll-turn flies the
/// stick table, so a bank gain beside it does nothing.
#[test]
fn a_bank_gain_beside_the_stick_table_is_refused_with_its_line() {
    let text = std::fs::read_to_string(resources().join("scenarios/roll-turn.toml")).unwrap();
    let bad = text.replace("[pilot]\n", "[pilot]\nbank_gain_per_s = 3.0\n");
    let line = bad
        .lines()
        .position(|l| l.starts_with("bank_gain_per_s"))
        .unwrap()
        + 1;
    let path = std::env::temp_dir().join("roll-turn-bank-gain.toml");
    std::fs::write(&path, bad).unwrap();
    let err = RollTurn::load(&path).unwrap_err();
    assert!(
        err.contains(&format!("line {line}")) && err.contains("bank_gain_per_s"),
        "{err}"
    );
}

/// The α̇ terms are solved with the rigid body: the force `loads` returns is the one the
/// aerodynamics give at the α̇ that force itself produces, α̇ = (u·ẇ − w·u̇)/(u² + w²).
#[test]
fn the_alpha_rate_in_the_loads_is_the_one_they_produce() {
    let d = data();
    let t = trim(&d, 0.5, 1000.0).unwrap();
    let mut s = t.state;
    let v = t.airspeed_m_s;
    let a = t.alpha_rad + 2f64.to_radians();
    s.velocity_body_m_s = nalgebra::Vector3::new(v * a.cos(), 3.0, v * a.sin());
    s.rate_body_rad_s = nalgebra::Vector3::new(0.3, 0.1, -0.05);
    let thrust = t.throttle * d.engine.max_thrust_n;
    let (f, m, fc) = Aircraft::loads(&d, &s, &t.surfaces, thrust);
    let acc = aircraft::rigid_body::body_acceleration(&s, d.mass.mass_kg, &f, aircraft::G);
    let u = &s.velocity_body_m_s;
    let alpha_rate = (u.x * acc.z - u.z * acc.x) / (u.x * u.x + u.z * u.z);
    assert!(
        alpha_rate.abs() > 0.01,
        "a state away from trim: α̇ {alpha_rate}"
    );
    let (fa, ma) = aircraft::aero::forces(&d, &fc, &s.rate_body_rad_s, alpha_rate, &t.surfaces);
    let fa = fa + nalgebra::Vector3::new(thrust, 0.0, 0.0);
    assert!((fa - f).norm() <= 1e-9 * f.norm(), "{fa} vs {f}");
    assert!((ma - m).norm() <= 1e-9 * m.norm().max(1.0), "{ma} vs {m}");
}

/// Through moderate Dryden turbulence (MIL-F-8785C, about 3.2 m/s rms at 1000 m) the FCS
/// still holds level flight with zero stick, within 50 m over a minute, while the gusts shake
/// the elevons: the LOE's hinge moment, steady in calm air, now spreads by more than 5 % of its
/// mean (a gust's 3 m/s on the 170 m/s airspeed moves α by about 1°). Calm air stays calm.
#[test]
fn through_turbulence_it_holds_level_flight_and_shakes_the_elevons() {
    let d = data();
    let fly = |turbulence| {
        let mut s = scenario(0.0, 60.0, true);
        s.turbulence = turbulence;
        let mut f = Flight::new(d.clone(), s).unwrap();
        let h0 = f.trim.altitude_m;
        let mut el = IdealElevons::new(&d, 1e-3, &f.trim);
        let (mut worst, mut hinge) = (0.0f64, Vec::new());
        f.run(&mut el, |s| {
            worst = worst.max((s.obs.altitude_m - h0).abs());
            hinge.push(s.hinge_moments.get(aircraft::Surface::LeftOuterElevon));
        })
        .unwrap();
        let mean = hinge.iter().sum::<f64>() / hinge.len() as f64;
        let spread =
            (hinge.iter().map(|h| (h - mean).powi(2)).sum::<f64>() / hinge.len() as f64).sqrt();
        (worst, spread / mean.abs())
    };
    let (calm_worst, calm_spread) = fly(None);
    let (worst, spread) = fly(Some(aircraft::turbulence::TurbulenceConfig {
        intensity: aircraft::turbulence::Intensity::Moderate,
        seed: 1,
    }));
    assert!(
        calm_spread < 1e-3 && calm_worst < 1.0,
        "{calm_spread} {calm_worst} m"
    );
    assert!(worst < 50.0, "altitude strayed {worst} m");
    assert!(
        spread > 0.05,
        "the LOE's hinge moment spreads {spread} of its mean"
    );
}
