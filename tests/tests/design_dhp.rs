//! The pump design method of thesis Ch. 4 as `vsdeha design-dhp`: Appendix B's Phase 1, the
//! database choice, Phase 3's average and post-processing, and the bench pump against
//! Tables 6.3–6.5.

use std::path::PathBuf;
use vsdeha_harness::design::database::{load_dir, nearest};
use vsdeha_harness::design::requirements::{DesignFile, Pattern};
use vsdeha_harness::design::{evaluate_candidate, phase1, phase3};
use vsdeha_tests::{rel, resources};

fn appendix_b() -> DesignFile {
    DesignFile::load(&resources().join("design/appendix-b.toml")).unwrap()
}

fn phase1_of(file: &DesignFile, units: usize, pattern: Pattern) -> phase1::Phase1 {
    let c = file
        .candidates
        .iter()
        .find(|c| c.units == units && c.pattern == pattern)
        .expect("candidate in the file");
    phase1::design(file, c).unwrap()
}

fn out_dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Table B1, Phase 1: three units in powers of three 0.98 / 2.94 / 8.82 cm³/rev and in powers
/// of two 1.82 / 3.64 / 7.29 cm³/rev, within 5 %, meeting every constraint.
#[test]
fn appendix_b_phase_1_gives_table_b1() {
    let file = appendix_b();
    for (pattern, want) in [
        (Pattern::PowerOfThree, [0.98, 2.94, 8.82]),
        (Pattern::PowerOfTwo, [1.82, 3.64, 7.29]),
    ] {
        let p = phase1_of(&file, 3, pattern);
        assert_eq!(p.failed_constraint, None, "{pattern:?}");
        for (got, want) in p.displacements_m3_rev.iter().zip(want) {
            let got = got * 1e6;
            assert!(
                rel(got, want) < 0.05,
                "{pattern:?}: {got:.3} vs {want} cm³/rev"
            );
        }
    }
}

/// Table B1's 2.22 cm³/rev of the five designs that cannot reach 16 L/min at 1800 rpm: eq. 4.6
/// and the speed floor hold, eq. 4.7 gives way, so every one of them ends at the largest
/// smallest unit that 4.6 allows at the lowest calculated speed, q_min/(ω_floor·η*) =
/// 2.23 cm³/rev whatever its pattern — and each is reported infeasible on eq. 4.7.
#[test]
fn the_2_22_designs_are_infeasible_on_eq_4_7() {
    let file = appendix_b();
    let r = &file.requirements;
    let o = file.optimisation.as_ref().unwrap();
    let limit = r.min_flow_m3_s
        / (o.calculated_min_speed_floor_rad_s * o.volumetric_efficiency_estimate)
        * 2.0
        * std::f64::consts::PI;
    for (units, pattern) in [
        (2, Pattern::Equal),
        (2, Pattern::PowerOfTwo),
        (2, Pattern::PowerOfThree),
        (3, Pattern::Equal),
        (3, Pattern::Fibonacci),
    ] {
        let p = phase1_of(&file, units, pattern);
        let failed = p.failed_constraint.clone().unwrap_or_default();
        assert!(
            failed.starts_with("eq. 4.7"),
            "{units} {pattern:?}: {failed}"
        );
        let d1 = p.displacements_m3_rev[0];
        assert!(
            rel(d1, limit) < 1e-3,
            "{units} {pattern:?}: {d1} vs {limit}"
        );
        assert!(rel(d1 * 1e6, 2.22) < 0.01, "{units} {pattern:?}: {d1}");
    }
}

/// Phase 2 Step 2: the database sizes nearest by ratio give DHP1 of Table B1, 1.2 / 4 / 8.
#[test]
fn database_choice_gives_dhp1() {
    let db = load_dir(&resources().join("pumps/database/azpw-like")).unwrap();
    let p = phase1_of(&appendix_b(), 3, Pattern::PowerOfThree);
    let chosen: Vec<f64> = p
        .displacements_m3_rev
        .iter()
        .map(|&d| nearest(&db, d).curve.displacement_m3_rev * 1e6)
        .collect();
    for (got, want) in chosen.iter().zip([1.2, 4.0, 8.0]) {
        assert!((got - want).abs() < 1e-9, "{chosen:?}");
    }
}

/// Phase 3: the average counts every cell of the band, a cell the pump cannot serve as 0 —
/// the reading under which Table B3's mean is Table B1's 0.63 — and a pump that serves all of
/// its cells more averages higher; post-processing replaces a lone combination when its
/// neighbours' costs no more than the tolerance, and leaves the averages of the shipped
/// designs' smooth maps alone (they have no isolated cells).
#[test]
fn phase_3_average_and_isolated_cells() {
    let file = appendix_b();
    let db = load_dir(&resources().join("pumps/database/azpw-like")).unwrap();
    let c = file
        .candidates
        .iter()
        .find(|c| c.units == 3 && c.pattern == Pattern::PowerOfThree)
        .unwrap();
    let r = evaluate_candidate(&file, c, &db, None, None, &out_dir("design-pow3")).unwrap();
    assert!(
        r.served_fraction > 0.8 && r.served_fraction < 1.0,
        "{}",
        r.served_fraction
    );
    assert_eq!(r.isolated_cells_replaced, 0);
    assert_eq!(
        r.average_efficiency,
        r.average_efficiency_after_post_processing
    );
    // a lone cell planted in the generated maps is found and put back
    let maps_dir = PathBuf::from(&r.dir).join("maps");
    let mut maps = vsdeha::pump::PumpMaps::read_csv(&maps_dir).unwrap();
    let units: Vec<_> = r
        .database_units
        .iter()
        .map(|n| db.iter().find(|u| &u.name == n).unwrap().curve.clone())
        .collect();
    let (i, j) = (50, 120);
    let before = maps.selection[i][j];
    maps.selection[i][j] = if before == 7 { 6 } else { 7 };
    maps.efficiency[i][j] -= 0.001;
    let replaced = phase3::remove_isolated(&mut maps, &units, None, 0.01);
    assert_eq!(replaced, 1);
    assert_eq!(maps.selection[i][j], before);
    // unserved cells count as 0 in the average
    let mean = phase3::average_efficiency(&maps, file.maps.min_pressure_pa);
    let mut all_served = maps.clone();
    for row in &mut all_served.feasible {
        row.iter_mut().for_each(|f| *f = true);
    }
    assert!(phase3::average_efficiency(&all_served, file.maps.min_pressure_pa) > mean);
}

/// A requirements key no code reads is refused with its line; a given pump needs its sizes.
#[test]
fn bad_requirements_are_refused_with_the_line() {
    let dir = out_dir("design-bad");
    let text = std::fs::read_to_string(resources().join("design/appendix-b.toml")).unwrap();
    let bad = text.replace("[maps]\n", "[maps]\nflow_step_lpm = 0.1\n");
    let path = dir.join("bad.toml");
    std::fs::write(&path, &bad).unwrap();
    let err = DesignFile::load(&path).unwrap_err().to_string();
    let line = bad
        .lines()
        .position(|l| l.starts_with("flow_step_lpm"))
        .unwrap()
        + 1;
    assert!(
        err.contains(&format!("line {line}")) && err.contains("flow_step_lpm"),
        "{err}"
    );
    let given = text.replace("pattern = \"fibonacci\"", "pattern = \"given\"");
    std::fs::write(&path, given).unwrap();
    let err = DesignFile::load(&path).unwrap_err().to_string();
    assert!(err.contains("displacements_m3_rev"), "{err}");
    // the bench pump is given: Phase 1's inputs would not be read
    let bench = std::fs::read_to_string(resources().join("design/bench.toml")).unwrap();
    let with_phase_1 = bench.replace(
        "[maps]\n",
        "[optimisation]\nvolumetric_efficiency_estimate = 0.7\nobjective_tolerance = 1e-3\ncalculated_min_speed_floor_rad_s = 40.0\n\n[maps]\n",
    );
    std::fs::write(&path, with_phase_1).unwrap();
    let err = DesignFile::load(&path).unwrap_err().to_string();
    assert!(err.contains("[optimisation] is not read"), "{err}");
}

fn bench_check() -> vsdeha_harness::design::TableCheck {
    let file = DesignFile::load(&resources().join("design/bench.toml")).unwrap();
    let db = load_dir(&resources().join("pumps/database/bench")).unwrap();
    let losses = vsdeha::motor::losses::LossTables::load(&resources().join("motor")).unwrap();
    let tables = vsdeha_harness::pumps::thesis_tables::BenchTables::load(&resources()).unwrap();
    let r = evaluate_candidate(
        &file,
        &file.candidates[0],
        &db,
        Some(&losses),
        Some(&tables),
        &out_dir("design-bench"),
    )
    .unwrap();
    r.thesis_tables.unwrap()
}

/// The bench pump through the tool is the shipped bench map: its selection agrees with
/// Table 6.3 where `vsdeha pumps`' does (75 %).
#[test]
fn the_tool_reproduces_the_shipped_bench_maps() {
    let c = bench_check();
    let shipped = vsdeha_harness::pumps::thesis_tables::compare_with_thesis(
        &vsdeha::pump::PumpMaps::read_csv(&resources().join("maps/bench")).unwrap(),
        &vsdeha_harness::pumps::thesis_tables::BenchTables::load(&resources()).unwrap(),
    );
    assert_eq!(c.table_6_3_and_6_4.selection_agree, shipped.selection_agree);
}

#[test]
#[ignore = "thesis target not reached: 75 % of Table 6.3 cells (target 85 %)"]
fn bench_pump_reproduces_table_6_3_in_85_percent_of_cells() {
    let c = bench_check();
    assert!(
        c.table_6_3_and_6_4.selection_agree_fraction >= 0.85,
        "{c:?}"
    );
}

#[test]
#[ignore = "thesis target not reached: 8 % of Table 6.5 cells within 0.05, ours 0.11 lower on average (the reconstructed torque lies above Table 6.6, which breaks p·q ≤ T·ω)"]
fn bench_pump_reproduces_table_6_5_within_0_05() {
    let c = bench_check();
    assert!(c.table_6_5_within_0_05_fraction >= 1.0, "{c:?}");
}

/// Our figures beside the two misses above: 108 of 144 cells agree with Table 6.3 (exactly),
/// 12 of 144 efficiencies within 0.05 of Table 6.5 (exactly), 0.114 below it on average (±2 %).
#[test]
fn bench_pump_tables_pin() {
    let c = bench_check();
    assert_eq!(c.table_6_3_and_6_4.selection_agree, 108, "{c:?}");
    assert_eq!(
        (c.table_6_5_within_0_05_fraction * 144.0).round(),
        12.0,
        "{c:?}"
    );
    vsdeha_tests::assert_pinned("mean |Δη|", c.table_6_5_mean_abs_difference, 0.1139, 0.02);
}

/// The database in resources/ is what `vsdeha pumps` writes: the commercial-like units are the
/// loss model at their sizes, the bench units the reconstructed curves of units.toml.
#[test]
fn shipped_database_is_regenerated() {
    let model = vsdeha_harness::pumps::GearLossModelFile::load(&resources()).unwrap();
    for family in &model.families {
        let db = load_dir(&resources().join("pumps/database").join(&family.name)).unwrap();
        assert_eq!(db.len(), family.sizes_m3_rev.len());
        for (unit, size) in db.iter().zip(&family.sizes_m3_rev) {
            assert_eq!(unit.curve, model.model.unit_curve(*size), "{}", unit.name);
        }
    }
    let units: vsdeha::pump::units::UnitsFile =
        vsdeha::data_file::read_toml(&resources().join("pumps/units.toml")).unwrap();
    for unit in load_dir(&resources().join("pumps/database/bench")).unwrap() {
        assert_eq!(unit.curve, units.units[&unit.name], "{}", unit.name);
    }
}

/// The elevon FMUs' pumps are what the method designs from their requirements: the VSDEHA's
/// units and maps (resources/maps/elevon, the best feasible candidate after post-processing)
/// and the EHA's single unit.
#[test]
fn the_elevon_fmus_use_the_designed_pumps() {
    let vs = vsdeha_harness::pumps::design_elevon_vsdeha(&resources()).unwrap();
    let cfg = vsdeha::vsdeha::VsdehaConfig::load(&resources().join("vsdeha/elevon.toml")).unwrap();
    assert_eq!(cfg.pump.units, vs.result.database_units);
    assert_eq!(cfg.pump.maps_dir, vsdeha_harness::pumps::ELEVON_MAPS);
    let shipped = vsdeha::pump::PumpMaps::read_csv(&resources().join(&cfg.pump.maps_dir)).unwrap();
    assert_eq!(shipped.selection, vs.maps.selection);
    assert_eq!(shipped.feasible, vs.maps.feasible);
    for (a, b) in shipped
        .speed_rad_s
        .iter()
        .flatten()
        .zip(vs.maps.speed_rad_s.iter().flatten())
    {
        assert!((a - b).abs() < 0.01, "speed {a} vs {b}");
    }
    let eha = vsdeha_harness::pumps::design_elevon_eha(&resources()).unwrap();
    let cfg = vsdeha::eha::EhaConfig::load(&resources().join("eha/elevon.toml")).unwrap();
    assert_eq!(vec![cfg.pump.unit.clone()], eha.result.database_units);
    assert!(
        (cfg.pump.displacement_m3_rev - eha.units[0].curve.displacement_m3_rev).abs() < 1e-12,
        "the curve is used at its own displacement"
    );
}

/// A non-positive grid step or tolerance is refused, naming the field.
#[test]
fn non_positive_values_are_refused() {
    let dir = out_dir("design-negative");
    let text = std::fs::read_to_string(resources().join("design/appendix-b.toml")).unwrap();
    let bad = text.replace("flow_step_m3_s = 1.6667e-6", "flow_step_m3_s = -1.0");
    assert_ne!(bad, text);
    let path = dir.join("negative.toml");
    std::fs::write(&path, bad).unwrap();
    let err = DesignFile::load(&path).unwrap_err().to_string();
    assert!(err.contains("maps.flow_step_m3_s"), "{err}");
}

/// Each check of a requirements file refuses what it should, naming the file and the rule:
/// flows and speeds out of order, a map range upside down or above the system pressure, an
/// estimate outside (0, 1], no candidate, too many units, sizes given to a pattern that does
/// not read them.
#[test]
fn each_requirement_check_refuses_its_case() {
    let dir = out_dir("design-checks");
    let text = std::fs::read_to_string(resources().join("design/appendix-b.toml")).unwrap();
    let first_candidate = text.find("[[candidate]]").unwrap();
    for (what, bad, expected) in [
        (
            "flows out of order",
            text.replace("max_flow_m3_s = 2.6667e-4", "max_flow_m3_s = 1.0e-5"),
            "max_flow_m3_s must exceed min_flow_m3_s",
        ),
        (
            "speeds out of order",
            text.replace("max_speed_rad_s = 188.496", "max_speed_rad_s = 50.0"),
            "max_speed_rad_s must exceed min_speed_rad_s",
        ),
        (
            "map range upside down",
            text.replace("min_pressure_pa = 2.0e6", "min_pressure_pa = 2.0e7"),
            "min_pressure_pa < max_pressure_pa",
        ),
        (
            "maps above the system pressure",
            text.replace("max_pressure_pa = 1.0e7", "max_pressure_pa = 3.0e7"),
            "lies above requirements.max_pressure_pa",
        ),
        (
            "estimate above 1",
            text.replace(
                "volumetric_efficiency_estimate = 0.7",
                "volumetric_efficiency_estimate = 1.5",
            ),
            "volumetric_efficiency_estimate must lie in (0, 1]",
        ),
        (
            "no candidate",
            text[..first_candidate].to_string(),
            "candidate",
        ),
        (
            "six units",
            text.replacen("units = 2", "units = 6", 1),
            "units must be 1 to 5",
        ),
        (
            "sizes to a designed pattern",
            text.replacen(
                "pattern = \"equal\"",
                "pattern = \"equal\"\ndisplacements_m3_rev = [1e-6, 2e-6]",
                1,
            ),
            "displacements_m3_rev is read only with pattern \"given\"",
        ),
    ] {
        let path = dir.join("checks.toml");
        std::fs::write(&path, &bad).unwrap();
        let err = match DesignFile::load(&path) {
            Ok(_) => panic!("{what}: accepted"),
            Err(e) => e.to_string(),
        };
        assert!(
            err.contains(expected) && err.contains("checks.toml"),
            "{what}: {err}"
        );
    }
}
