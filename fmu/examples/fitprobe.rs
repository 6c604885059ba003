use vsdeha::motor::losses::LossTables;
use vsdeha::pump::curve::*;
use vsdeha::pump::fit::reconstruct_bench;
use vsdeha::pump::maps::*;
use vsdeha::pump::thesis_tables::BenchTables;
fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let t = BenchTables::load(std::path::Path::new("resources")).unwrap();
    let l = LossTables::load(std::path::Path::new("resources/motor")).unwrap();
    let (u, _) = reconstruct_bench(&t);
    let spec = MapSpec {
        max_pressure_pa: 1.5e7,
        pressure_step_pa: 1e5,
        max_flow_m3_s: 16.0 * vsdeha::LPM,
        flow_step_m3_s: 0.1 * vsdeha::LPM,
        min_speed_rad_s: args[0] * vsdeha::RPM,
        max_speed_rad_s: args[1] * vsdeha::RPM,
        criterion: if args[2] > 0.0 {
            Criterion::Electrical
        } else {
            Criterion::Pump
        },
    };
    let m = PumpMaps::generate(&u, spec, Some(&l));
    for (i, p) in t.selection.pressures_bar.iter().enumerate() {
        let mut line = format!("{p:4}: ");
        for (j, q) in t.selection.flows_lpm.iter().enumerate() {
            let (a, b) = m.cell(p * 1e5, q * vsdeha::LPM);
            let ours = mask_to_thesis_label(m.selection[a][b] as usize);
            let th = t.selection.values[i][j] as u32;
            line += &if ours == th {
                format!(" {th} ")
            } else {
                format!("{th}/{ours}")
            };
            line += " ";
        }
        println!("{line}");
    }
    println!("{:?}", compare_with_thesis(&m, &t));
}
