use aircraft::flight::*;
use aircraft::scenario::RollTurn;
use aircraft::AircraftData;
fn main() {
    let res = std::path::Path::new("resources");
    let s = RollTurn::load(&res.join("scenarios/roll-turn.toml")).unwrap();
    let data = AircraftData::load(&res.join(&s.aircraft)).unwrap();
    let mut f = Flight::new(data.clone(), s.clone()).unwrap();
    println!(
        "trim: alpha {:.3} deg, elevon {:.3} deg, throttle {:.3}, residual {:?}",
        f.trim.alpha_rad.to_degrees(),
        f.trim.pitch_surface_rad.to_degrees(),
        f.trim.throttle,
        f.trim.residual
    );
    let d = aircraft::fcs::linearise(&data, &f.trim, s.canard_ratio);
    println!("{d:?}");
    let mut el = IdealElevons::new(&data, s.step_s, &f.trim);
    let t0 = std::time::Instant::now();
    f.run(&mut el, |x| {
        if (x.t * 100.0).round() as i64 % 50 == 0 {
            println!("t {:5.2} bank {:6.1} alt {:7.1} alpha {:5.2} nz {:4.2} p {:6.1} LOE cmd {:6.2} defl {:6.2} hinge {:7.1} beta {:5.2}", x.t, x.obs.roll_rad.to_degrees(), x.obs.altitude_m, x.obs.condition.alpha_rad.to_degrees(), x.obs.load_factor, x.obs.wind_roll_rate_rad_s.to_degrees(), x.commands.0[2].to_degrees(), x.deflections.0[2].to_degrees(), x.hinge_moments.0[2], x.obs.condition.beta_rad.to_degrees());
        }
    }).unwrap();
    println!("wall {:?}", t0.elapsed());
}
