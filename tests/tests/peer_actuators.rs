//! The peer architectures' own behaviour, through their physics (no FMI): the SHA pays its
//! null leakage while it holds, a DHA connection gives exactly Σ ±A_i·p_line, the DHA's middle
//! line spreads the force levels evenly, a DEHA selection gives the discrete velocity q/A_net,
//! every circuit's hydraulic balance closes, and every configuration meets the elevon sizing.

use vsdeha::actuator::{RodInput, SurfaceActuator};
use vsdeha::deha::{Deha, DehaConfig, DehaData};
use vsdeha::dha::{Dha, DhaConfig, ForceLevels, LEVELS};
use vsdeha::sha::{Sha, ShaConfig};
use vsdeha_tests::resources;

fn sha() -> Sha {
    let c = ShaConfig::load(&resources().join("sha/sha.toml")).unwrap();
    Sha::new(c, 0.05, 5000.0)
}

fn hold(x: f64, force: f64) -> RodInput {
    RodInput {
        position_reference_m: x,
        external_force_n: force,
        load_stiffness_n_m: 0.0,
    }
}

/// Holding a 5 kN load, the SHA's spool sits near null and the supply still feeds the null
/// leakage: the lines deliver (p_s − p_r)·q_leak within 10 % (the loaded ports move the
/// leakage a little), all of it lost, none of it work.
#[test]
fn sha_holding_position_still_draws_its_null_leakage() {
    let mut a = sha();
    a.advance(0.5, &hold(0.05, 5000.0)).unwrap();
    let e0 = a.energies();
    a.advance(0.5, &hold(0.05, 5000.0)).unwrap();
    let e1 = a.energies();
    let c = &a.config;
    let expected =
        (c.supply_pressure_pa - c.return_pressure_pa) * c.servo_valve.null_leakage_m3_s * 0.5;
    let drawn = e1.hydraulic_input_j - e0.hydraulic_input_j;
    assert!(
        (drawn / expected - 1.0).abs() < 0.10,
        "drew {drawn:.1} J in 0.5 s of holding, null leakage {expected:.1} J"
    );
    assert!(
        (a.state.supply_flow_m3_s / c.servo_valve.null_leakage_m3_s - 1.0).abs() < 0.10,
        "supply flow {} m³/s",
        a.state.supply_flow_m3_s
    );
    assert!(
        (a.rod_position_m() - 0.05).abs() < 2e-4,
        "held at {}",
        a.rod_position_m()
    );
    assert!((e1.mechanical_output_j - e0.mechanical_output_j).abs() < 0.05 * drawn);
}

/// A move of the SHA: hydraulic input = cylinder input + valve and leakage losses + stored
/// compression energy, to 1 % of the input.
#[test]
fn sha_hydraulic_balance_closes() {
    let mut a = sha();
    for (t, x) in [(0.3, 0.06), (0.3, 0.035), (0.3, 0.05)] {
        a.advance(t, &hold(x, 5000.0)).unwrap();
    }
    let e = a.energies();
    assert!(
        e.balance_residual_j.abs() < 0.01 * e.hydraulic_input_j,
        "residual {} J of {} J",
        e.balance_residual_j,
        e.hydraulic_input_j
    );
}

fn dha_config() -> DhaConfig {
    DhaConfig::load(&resources().join("dha/dha.toml")).unwrap()
}

/// The 81 connections give exactly Σ ±A_i·p_line(i), computed here independently, all
/// different; the extremes are the high line on one side against the low line on the other.
#[test]
fn dha_force_levels_are_the_line_area_combinations() {
    let c = dha_config();
    let levels = ForceLevels::new(&c.cylinder, &c.line_pressures_pa);
    assert_eq!(levels.forces_n.len(), LEVELS);
    let a = c.cylinder.areas_m2;
    let p = c.line_pressures_pa;
    for (k, lines) in levels.lines.iter().enumerate() {
        let f = a[0] * p[lines[0]] - a[1] * p[lines[1]] + a[2] * p[lines[2]] - a[3] * p[lines[3]];
        assert!(
            (levels.forces_n[k] - f).abs() <= 1e-9 * f.abs().max(1.0),
            "{lines:?}"
        );
    }
    let mut sorted = levels.forces_n.clone();
    sorted.sort_by(f64::total_cmp);
    assert!(
        sorted.windows(2).all(|w| w[1] - w[0] > 1.0),
        "81 distinct levels"
    );
    let top = (a[0] + a[2]) * p[2] - (a[1] + a[3]) * p[0];
    assert!((sorted[LEVELS - 1] - top).abs() < 1e-6);
}

/// A connection held against its own force: after the valves open the chambers sit at their
/// lines' pressures and the rod stays where it is.
#[test]
fn a_dha_connection_carries_exactly_its_force() {
    let c = dha_config();
    let levels = ForceLevels::new(&c.cylinder, &c.line_pressures_pa);
    for k in [5, 40, 67] {
        let force = levels.forces_n[k];
        let mut a = Dha::new(c.clone(), 0.05, force);
        a.state.level = Some(k);
        a.state.next_control_s = 1.0e9; // the controller stays out
        a.advance(0.2, &hold(0.05, force)).unwrap();
        let p = &a.state.circuit.pressures_pa;
        for (i, &l) in levels.lines[k].iter().enumerate() {
            assert!(
                (p[i] - c.line_pressures_pa[l]).abs() < 2.0e4,
                "level {k}, chamber {i}: {} Pa against its line's {} Pa",
                p[i],
                c.line_pressures_pa[l]
            );
        }
        assert!((a.chamber_force_n() - force).abs() < 0.01 * force.abs().max(1000.0));
        assert!(
            a.rod_velocity_m_s().abs() < 1e-3,
            "level {k}: v {}",
            a.rod_velocity_m_s()
        );
    }
}

/// The middle line of dha.toml is the one (on a 0.25 MPa grid) whose 81 levels leave the
/// smallest largest gap over |F| ≤ F_max/2, as the file says.
#[test]
fn dha_middle_line_spreads_the_working_levels_evenly() {
    let c = dha_config();
    let gap = |p_mid: f64| {
        let p = [c.line_pressures_pa[0], p_mid, c.line_pressures_pa[2]];
        let mut f = ForceLevels::new(&c.cylinder, &p).forces_n;
        f.sort_by(f64::total_cmp);
        let f_max = f[LEVELS - 1].min(-f[0]);
        let inner: Vec<f64> = f.into_iter().filter(|x| x.abs() <= 0.5 * f_max).collect();
        inner.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max)
    };
    let best = (5..=80)
        .map(|k| k as f64 * 0.25e6)
        .min_by(|a, b| gap(*a).total_cmp(&gap(*b)))
        .unwrap();
    assert_eq!(best, c.line_pressures_pa[1], "gap {:.0} N", gap(best));
}

fn deha() -> Deha {
    let c = DehaConfig::load(&resources().join("deha/deha.toml")).unwrap();
    let data = DehaData::load(&c, &resources()).unwrap();
    Deha::new(c, &data, 0.02, 4000.0)
}

/// A DEHA moves at one of its table's velocities: with a selection held (controller out), the
/// rod settles at the q/A_net the controller predicts for it, within 5 % — with and without
/// regeneration — and the table is a finite set of separate values.
#[test]
fn deha_velocities_are_discrete() {
    let probe = deha();
    let find = |units: u8, chambers: u8| {
        probe
            .levels
            .selections
            .iter()
            .position(|s| s.units == units && s.chambers_on_pump == chambers)
            .unwrap()
    };
    // A + C on the pump line with the 4 cm³/rev unit; A alone (C to the return); A + B + C
    // (regeneration: B's outflow joins the pump's)
    for k in [
        find(0b010, 0b0101),
        find(0b001, 0b0001),
        find(0b100, 0b0111),
    ] {
        let mut a = deha();
        a.state.selection = Some(a.levels.selections[k]);
        a.state.next_control_s = 1.0e9;
        a.advance(0.15, &hold(0.05, 4000.0)).unwrap();
        let (predicted, _) = a.level_velocity(k, 4000.0);
        let v = a.rod_velocity_m_s();
        assert!(
            (v / predicted - 1.0).abs() < 0.05,
            "selection {:?}: {v:.4} m/s against the table's {predicted:.4}",
            a.levels.selections[k]
        );
    }
    let mut table: Vec<f64> = (0..probe.levels.selections.len())
        .map(|k| probe.level_velocity(k, 4000.0).0)
        .filter(|v| v.is_finite())
        .collect();
    table.sort_by(f64::total_cmp);
    table.dedup_by(|a, b| (*a - *b).abs() < 1e-6);
    assert!(table.len() > 20 && table.len() <= probe.levels.selections.len());
    let slowest = table
        .iter()
        .copied()
        .filter(|v| *v > 0.0)
        .fold(f64::INFINITY, f64::min);
    assert!(
        slowest > 0.01,
        "no velocity between 0 and {slowest} m/s: a discrete set"
    );
}

/// The DHA's and the DEHA's hydraulic balance (input = losses + stored + cylinder input) on a
/// few moves, to 1 % of the input.
#[test]
fn digital_actuators_hydraulic_balances_close() {
    let mut dha = Dha::new(dha_config(), 0.05, 5000.0);
    let mut deha = deha();
    for (t, x) in [(0.3, 0.06), (0.3, 0.035), (0.3, 0.05)] {
        dha.advance(t, &hold(x, 5000.0)).unwrap();
        deha.advance(t, &hold(x, 5000.0)).unwrap();
    }
    let e = dha.energies();
    assert!(
        e.balance_residual_j.abs() < 0.01 * e.hydraulic_input_j,
        "DHA residual {} J of {} J",
        e.balance_residual_j,
        e.hydraulic_input_j
    );
    let r = deha.state.energy.hydraulic_residual_j();
    let input = deha.state.energy.dhp_hydraulic_j;
    assert!(r.abs() < 0.01 * input, "DEHA residual {r} J of {input} J");
}

/// The SHA, DHA and DEHA shipped meet the elevon duty (`vsdeha sizing`): force and rate.
#[test]
fn sized_architectures_meet_the_elevon_duty() {
    let s = vsdeha_harness::sizing::evaluate(&resources()).unwrap();
    for c in s
        .checks
        .iter()
        .filter(|c| ["sha", "dha", "deha"].contains(&c.architecture))
    {
        assert!(
            c.meets,
            "{} {}: {} < {}",
            c.architecture, c.quantity, c.shipped, c.required
        );
    }
    let sha = ShaConfig::load(&resources().join("sha/sha.toml")).unwrap();
    let a = sha.cylinder.area_extend_m2;
    assert!(a >= s.sha_required_piston_area_m2 && a < 1.05 * s.sha_required_piston_area_m2);
    let deha = DehaConfig::load(&resources().join("deha/deha.toml")).unwrap();
    assert!(
        (deha.pump.speed_rad_s / s.deha_required_speed_rad_s - 1.0).abs() < 0.01,
        "DEHA speed {} against the sizing's {}",
        deha.pump.speed_rad_s,
        s.deha_required_speed_rad_s
    );
}

/// The VSDEHA and the EHA carry the thesis's §7.3 aircraft-class cylinder and the pumps the
/// Ch. 4 method designs for the elevon (`design-dhp`: 1.2 / 4 / 11 and 16 cm³/rev). At the
/// useful force they reach 1.35 and 1.33 times the elevon rate at their top speed (§7.3's 3 + 6
/// and 9 cm³/rev reached 0.65 and 0.67 of the older, smaller duty); their reliefs carry 1.03
/// times the design force.
#[test]
fn vsdeha_and_eha_reach_the_elevon_rate_at_the_peak_load() {
    let s = vsdeha_harness::sizing::evaluate(&resources()).unwrap();
    for c in s
        .checks
        .iter()
        .filter(|c| ["vsdeha", "eha"].contains(&c.architecture))
    {
        assert!(
            c.meets,
            "{} {}: {} < {}",
            c.architecture, c.quantity, c.shipped, c.required
        );
    }
}

/// Holding, the DEHA's units keep turning at the fixed speed and vent through their open
/// valves: the whole pump output is lost in the vent valves, none reaches the cylinder (at 2607 rpm
/// this circulation is most of the DEHA's ~110 W average through the roll-turn).
#[test]
fn deha_holding_circulates_its_units_flow_through_the_vent_valves() {
    let mut a = deha();
    a.advance(0.3, &hold(0.02, 4000.0)).unwrap();
    let e0 = a.state.energy;
    a.advance(0.5, &hold(0.02, 4000.0)).unwrap();
    let e1 = a.state.energy;
    let pumped = e1.dhp_hydraulic_j - e0.dhp_hydraulic_j;
    let vented = e1.pump_valve_loss_j - e0.pump_valve_loss_j;
    assert!(a.state.selection.is_none(), "holding");
    assert!(
        pumped > 0.0 && (vented / pumped - 1.0).abs() < 0.02,
        "pumped {pumped} J, vented {vented} J"
    );
    assert!((e1.cylinder_hydraulic_j - e0.cylinder_hydraulic_j).abs() < 0.01 * pumped);
}

/// A key no code reads is refused, in a nested table too, naming the line and the key: for
/// every architecture's configuration.
#[test]
fn unknown_keys_in_any_configuration_are_refused_with_their_line() {
    let dir = std::env::temp_dir().join(format!("vsdeha-bad-keys-{}", std::process::id()));
    for (file, table) in [
        ("sha/sha.toml", "[anti_cavitation]"),
        ("dha/dha.toml", "[valve]"),
        ("deha/deha.toml", "[chamber_relief]"),
        ("deha/deha.toml", "[friction.positive]"),
        ("vsdeha/elevon.toml", "[cylinder]"),
        ("eha/eha.toml", "[fluid]"),
    ] {
        let text = std::fs::read_to_string(resources().join(file)).unwrap();
        let at = text
            .find(table)
            .unwrap_or_else(|| panic!("{file}: no {table}"));
        let line = text[..at].lines().count() + 2;
        let bad = text.replacen(table, &format!("{table}\ntypo_key = 1.0"), 1);
        let path = dir.join(file);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, bad).unwrap();
        let err = match file {
            "sha/sha.toml" => ShaConfig::load(&path).err().map(|e| e.to_string()),
            "dha/dha.toml" => DhaConfig::load(&path).err().map(|e| e.to_string()),
            "deha/deha.toml" => DehaConfig::load(&path).err().map(|e| e.to_string()),
            "eha/eha.toml" => vsdeha::eha::EhaConfig::load(&path)
                .err()
                .map(|e| e.to_string()),
            _ => vsdeha::config::VsdehaConfig::load(&path)
                .err()
                .map(|e| e.to_string()),
        }
        .unwrap_or_else(|| panic!("{file}: a typo in {table} was accepted"));
        assert!(
            err.contains("typo_key") && err.contains(&format!("line {line}")),
            "{file} {table}: {err}"
        );
    }
    let _ = std::fs::remove_dir_all(dir);
}
