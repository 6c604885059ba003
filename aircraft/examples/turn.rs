use aircraft::flight::*;
use aircraft::scenario::RollTurn;
use aircraft::AircraftData;
fn main() {
    let res = std::path::Path::new("resources");
    let mut s = RollTurn::load(&res.join("scenarios/roll-turn.toml")).unwrap();
    s.duration_s = 14.0;
    s.pilot.bank_deg = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 45.0]];
    let data = AircraftData::load(&res.join(&s.aircraft)).unwrap();
    let mut f = Flight::new(data.clone(), s.clone()).unwrap();
    let mut el = IdealElevons::new(&data, s.step_s, &f.trim);
    let mut last: Option<(f64, f64)> = None;
    f.run(&mut el, |x| {
        if (x.t * 100.0).round() as i64 % 100 == 0 && x.t > 5.0 {
            let rate = last.map(|(t0, c0)| (x.obs.course_rad - c0)/(x.t - t0)).unwrap_or(0.0);
            last = Some((x.t, x.obs.course_rad));
            println!("t {:5.2} mu {:6.2} phi {:6.2} V {:6.2} nz {:5.3} climb {:6.2} beta {:5.2} chi_dot {:7.4} g tan mu/V {:7.4}", x.t, x.obs.lift_bank_rad.to_degrees(), x.obs.roll_rad.to_degrees(), x.obs.condition.airspeed_m_s, x.obs.load_factor, x.obs.climb_rate_m_s, x.obs.condition.beta_rad.to_degrees(), rate, 9.80665*x.obs.lift_bank_rad.tan()/x.obs.condition.airspeed_m_s);
        }
    }).unwrap();
}
