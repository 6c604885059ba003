use vsdeha::config::VsdehaConfig;
use vsdeha::vsdeha::*;
fn main() {
    let res = std::path::Path::new("resources");
    let cfg = VsdehaConfig::load(&res.join("vsdeha/bench.toml")).unwrap();
    let data = VsdehaData::load(&cfg, res).unwrap();
    let mut a = Vsdeha::new_loaded(cfg, &data, 0.10, 1500.0);
    let names = a.signal_names();
    let n: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(200);
    for k in 0..n {
        let t = k as f64 * 1e-3;
        let input = RodInput {
            position_reference_m: if t >= 0.05 { 0.12 } else { 0.10 },
            external_force_n: 1500.0,
            load_stiffness_n_m: 0.0,
        };
        a.advance(1e-3, &input);
        let mut v = Vec::new();
        a.signal_values(&mut v);
        if k % 20 == 0 || v.iter().any(|x| !x.is_finite()) {
            let s: Vec<String> = names
                .iter()
                .zip(&v)
                .filter(|(n, _)| {
                    [
                        "time_s",
                        "position_m",
                        "velocity_m_s",
                        "pressure_extend_pa",
                        "pressure_retract_pa",
                        "pressure_supply_pa",
                        "pressure_unit1_pa",
                        "pressure_unit3_pa",
                        "speed_rad_s",
                        "active_units",
                        "flow_demand_m3_s",
                        "pump_torque_nm",
                        "electrical_power_w",
                    ]
                    .contains(&n.as_str())
                })
                .map(|(n, x)| format!("{}={:.4e}", n.trim_end_matches("_pa"), x))
                .collect();
            println!("{}", s.join(" "));
            if v.iter().any(|x| !x.is_finite()) {
                break;
            }
        }
    }
    println!(
        "newton max {} mean {}",
        a.state.newton_iterations_max,
        a.state.newton_iterations_total as f64 / a.state.steps_total as f64
    );
}
