use vsdeha::config::VsdehaConfig;
use vsdeha::motor::MotorModelKind;
use vsdeha::vsdeha::*;
fn main() {
    let res = std::path::Path::new("resources");
    for model in [MotorModelKind::Reduced, MotorModelKind::Dq] {
        for suction in [0.0, 1.0e6] {
            let mut cfg = VsdehaConfig::load(&res.join("vsdeha/bench.toml")).unwrap();
            cfg.pump.suction_pressure_pa = suction;
            cfg.motor.model = model;
            let data = VsdehaData::load(&cfg, res).unwrap();
            let mut a = Vsdeha::new(cfg, &data, 0.1);
            let input = RodInput {
                position_reference_m: 0.1,
                external_force_n: 0.0,
                load_stiffness_n_m: 0.0,
            };
            a.advance(2.0, &input);
            let e0 = a.state.energy.electrical_j();
            a.advance(3.0, &input);
            println!(
                "{model:?} suction {suction}: idle {:.1} W, torque {:.2}",
                (a.state.energy.electrical_j() - e0) / 3.0,
                a.state.pump_torque_nm
            );
        }
    }
}
