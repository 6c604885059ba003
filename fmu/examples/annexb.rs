use vsdeha::motor::{dq_steady_state_input_w, MotorParams};
use vsdeha::table::read_csv;
fn main() {
    let p = MotorParams::load(std::path::Path::new("resources/motor")).unwrap();
    let (_, rows) = read_csv(std::path::Path::new(
        "resources/motor/annex_b_vector_control_total.csv",
    ))
    .unwrap();
    let mut worst: f64 = 0.0;
    for r in rows {
        let (n, t, pin) = (r[0], r[1], r[2]);
        let sim = dq_steady_state_input_w(&p, n * vsdeha::RPM, t);
        let e = (sim - pin) / pin;
        worst = worst.max(e.abs());
        println!(
            "{n:7.1} rpm {t:6.2} Nm  measured {pin:7.1} W  model {sim:7.1} W  {:+5.1} %",
            100.0 * e
        );
    }
    println!("worst {:.1} %", 100.0 * worst);
}
