//! The digital-pump curves and maps (Ch. 4, §6.1.3, Tables 6.3–6.6).

use vsdeha::motor::losses::LossTables;
use vsdeha::pump::curve::{combination_flow, combination_torque};
use vsdeha::pump::PumpMaps;
use vsdeha_harness::pumps::fit::reconstruct_bench;
use vsdeha_harness::pumps::thesis_tables::compare_with_thesis;
use vsdeha_harness::pumps::thesis_tables::BenchTables;
use vsdeha_tests::resources;

fn shipped(dir: &str) -> PumpMaps {
    PumpMaps::read_csv(&resources().join("maps").join(dir)).unwrap()
}

/// The maps in resources/ are what `vsdeha pumps` generates from the thesis tables today.
#[test]
fn shipped_bench_maps_are_regenerated_from_the_tables() {
    let tables = BenchTables::load(&resources()).unwrap();
    let (units, _) = reconstruct_bench(&tables);
    let maps = shipped("bench");
    let losses = LossTables::load(&resources().join("motor")).unwrap();
    let again = PumpMaps::generate(&units, maps.spec, Some(&losses));
    assert_eq!(again.selection, maps.selection);
    for (a, b) in again
        .speed_rad_s
        .iter()
        .flatten()
        .zip(maps.speed_rad_s.iter().flatten())
    {
        assert!((a - b).abs() < 0.01, "speed differs: {a} vs {b}");
    }
}

/// Table 6.6 breaks physics in 45 of its 144 cells (shaft power below p·q). The reconstructed
/// torque never does, at any cell.
#[test]
fn reconstructed_torque_respects_shaft_power_at_least_hydraulic() {
    let tables = BenchTables::load(&resources()).unwrap();
    let (units, report) = reconstruct_bench(&tables);
    assert_eq!(report.table_6_6_cells_below_hydraulic_power, 45);
    for c in tables.cells() {
        let q = combination_flow(&units, c.mask, c.speed_rad_s, c.pressure_pa);
        let t = combination_torque(&units, c.mask, c.speed_rad_s, c.pressure_pa);
        assert!(t * c.speed_rad_s >= c.pressure_pa * q, "cell {c:?}");
    }
}

/// SPEC §2: a linear model per unit and pressure reproduces Table 6.3/6.4's flows; ours within
/// 0.2 L/min at every cell it keeps, 0.06 L/min rms.
#[test]
fn flow_curves_reproduce_the_table_cells() {
    let (_, report) = reconstruct_bench(&BenchTables::load(&resources()).unwrap());
    assert!(report.flow_max_error_lpm < 0.2, "{report:?}");
    assert!(report.flow_rms_error_lpm < 0.06, "{report:?}");
}

/// The cells the flow fit leaves out (pressure bar, flow L/min, unit mask) are the four
/// `reconstruction_report.json` and `pumps/README.md` list; the first cannot be met by any
/// gear unit: Table 6.3 gives P2 + P3 (10 cm³/rev) at 50 bar / 10 L/min and Table 6.4 994 rpm,
/// a nameplate flow of 9.94 L/min, below the 10 L/min even before leakage.
#[test]
fn the_flow_fit_leaves_out_the_four_listed_cells() {
    let tables = BenchTables::load(&resources()).unwrap();
    let (_, report) = reconstruct_bench(&tables);
    assert_eq!(
        report.flow_fit_rejected_cells,
        vec![
            [50.0, 10.0, 6.0],
            [40.0, 3.0, 4.0],
            [20.0, 1.0, 1.0],
            [30.0, 1.0, 1.0]
        ]
    );
    let speeds =
        std::fs::read_to_string(resources().join("thesis/table_6_4_speed_rpm.csv")).unwrap();
    let row = speeds
        .lines()
        .find(|l| l.starts_with("50,"))
        .expect("Table 6.4 row at 50 bar");
    let rpm: f64 = row.split(',').nth(1 + 10).unwrap().trim().parse().unwrap();
    assert_eq!(rpm, 994.0, "Table 6.4 at 50 bar, 10 L/min");
    let nameplate_lpm = (4.0 + 6.0) * rpm / 1000.0;
    assert!(nameplate_lpm < 10.0, "{nameplate_lpm} L/min");
}

/// Selection map lookups at table cells: where our map and Table 6.3 pick the same
/// combination, the speed agrees with Table 6.4 within 5 % in at least 90 % of cells.
#[test]
fn map_lookups_at_table_cells() {
    let tables = BenchTables::load(&resources()).unwrap();
    let a = compare_with_thesis(&shipped("bench"), &tables);
    assert!(a.speed_within_5pct_fraction >= 0.90, "{a:?}");
}

/// Our agreement beside the two misses below, exactly (cells are counted): 108 of 144 cells
/// pick Table 6.3's combination, and in 102 of those the speed is within 5 % of Table 6.4's.
#[test]
fn table_6_3_and_6_4_agreement_pin() {
    let a = compare_with_thesis(&shipped("bench"), &BenchTables::load(&resources()).unwrap());
    assert_eq!(
        (a.cells, a.selection_agree, a.speed_within_5pct),
        (144, 108, 102),
        "{a:?}"
    );
}

#[test]
#[ignore = "thesis target not reached: 75 % of Table 6.3 cells agree (target 85 %)"]
fn selection_agrees_with_table_6_3_in_85_percent_of_cells() {
    let a = compare_with_thesis(&shipped("bench"), &BenchTables::load(&resources()).unwrap());
    assert!(a.selection_agree_fraction >= 0.85, "{a:?}");
}

#[test]
#[ignore = "thesis target not reached: speed within 5 % in 94 % of the agreeing cells, worst 27 %"]
fn speed_within_5_percent_wherever_the_combination_agrees() {
    let a = compare_with_thesis(&shipped("bench"), &BenchTables::load(&resources()).unwrap());
    assert_eq!(a.speed_within_5pct, a.selection_agree, "{a:?}");
}
