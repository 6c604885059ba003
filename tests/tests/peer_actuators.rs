//! The peer architectures' own behaviour, through their physics (no FMI): the SHA pays its
//! null leakage while it holds, a DHA connection gives exactly Σ ±A_i·p_line, the DHA's middle
//! line spreads the force levels evenly, a DEHA selection gives the discrete velocity q/A_net,
//! every circuit's hydraulic balance closes, and every configuration meets the elevon sizing.

use vsdeha::actuator::SurfaceActuator;
use vsdeha::deha::{Deha, DehaConfig, DehaData};
use vsdeha::dha::{Dha, DhaConfig, ForceLevels, LEVELS};
use vsdeha::sha::{Sha, ShaConfig};
use vsdeha_tests::{hold, on_its_surface, resources};

fn sha() -> Sha {
    let c = ShaConfig::load(&resources().join("sha/sha.toml")).unwrap();
    Sha::new(c, 0.05, 5000.0)
}

/// Holding a 5 kN load, the SHA's spool sits near null and the supply still feeds the null
/// leakage: the supply line delivers p_s·q_leak within 10 % (the loaded ports move the leakage
/// a little; what the return line takes back at p_r is not subtracted from what was drawn),
/// all of it lost, none of it work.
#[test]
fn sha_holding_position_still_draws_its_null_leakage() {
    let mut a = sha();
    a.advance(0.5, &hold(0.05, 5000.0)).unwrap();
    let e0 = a.energies();
    a.advance(0.5, &hold(0.05, 5000.0)).unwrap();
    let e1 = a.energies();
    let c = &a.config;
    let expected = c.supply_pressure_pa * c.servo_valve.null_leakage_m3_s * 0.5;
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

/// The 81 connections' forces, against values worked by hand from `dha.toml` (areas A–D
/// 1.22538, 0.87282, 0.55146, 1.05066 e-3 m², A and C extending; lines 1 / 13 / 21 MPa;
/// connection k = 27·l_A + 9·l_B + 3·l_C + l_D): F = A_A·p_A − A_B·p_B + A_C·p_C − A_D·p_D.
/// All 81 differ, and the largest is the high line on A + C against the low one on B + D.
#[test]
fn dha_force_levels_are_the_line_area_combinations() {
    let c = dha_config();
    let levels = ForceLevels::new(&c.cylinder, &c.line_pressures_pa);
    assert_eq!(levels.forces_n.len(), LEVELS);
    for (k, lines, by_hand) in [
        (0, [0, 0, 0, 0], -146.64),
        (5, [0, 0, 1, 2], -14_542.32),
        (20, [0, 2, 0, 2], -38_616.24),
        (40, [1, 1, 1, 1], -1_906.32),
        (60, [2, 0, 2, 0], 35_390.16),
        (67, [2, 1, 1, 1], 7_896.72),
        (80, [2, 2, 2, 2], -3_079.44),
    ] {
        assert_eq!(levels.lines[k], lines, "connection {k}");
        assert!(
            (levels.forces_n[k] - by_hand).abs() <= 0.01,
            "connection {k}: {} N, by hand {by_hand} N",
            levels.forces_n[k]
        );
    }
    let mut sorted = levels.forces_n.clone();
    sorted.sort_by(f64::total_cmp);
    assert!(
        sorted.windows(2).all(|w| w[1] - w[0] > 1.0),
        "81 distinct levels"
    );
    assert!((sorted[LEVELS - 1] - 35_390.16).abs() <= 0.01);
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

/// A DEHA moves at one of a finite set of velocities. With a selection held (controller out)
/// against 4000 N the rod settles within 5 % of q/A_net worked by hand from `deha.toml` (areas
/// A–D 1.571, 1.119, 0.707, 1.347 e-3 m², A and C extending, 122 rad/s, 1 MPa return) and the
/// units' curves (`pumps/units.toml`, q = a(Δp)·ω + b(Δp)), the pump line's pressure
/// p = (F + p_T·A_return)/A_net:
/// - the 4 cm³/rev unit on A + C (A_net 2.278e-3 m², 2.838 MPa): 0.0339 m/s;
/// - 1.2 cm³/rev on A alone, C to the return (1.571e-3 m², 3.666 MPa): 0.0147 m/s;
/// - 11 cm³/rev on A + B + C, regenerating (1.159e-3 m², 4.613 MPa): 0.1821 m/s;
///
/// each below its nameplate q/A (0.0341, 0.0148, 0.1843 m/s: leakage only takes flow away).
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
    for (k, by_hand, nameplate) in [
        (find(0b010, 0b0101), 0.0339, 0.0341),
        (find(0b001, 0b0001), 0.0147, 0.0148),
        (find(0b100, 0b0111), 0.1821, 0.1843),
    ] {
        let mut a = deha();
        a.state.selection = Some(a.levels.selections[k]);
        a.state.next_control_s = 1.0e9;
        a.advance(0.15, &hold(0.05, 4000.0)).unwrap();
        let v = a.rod_velocity_m_s();
        assert!(
            (v / by_hand - 1.0).abs() < 0.05 && v < nameplate,
            "selection {:?}: {v:.4} m/s against {by_hand} by hand (nameplate {nameplate})",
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
    // as the FMUs build them, each rod carrying its surface's inertia
    let mut dha: Dha = on_its_surface(dha_config(), &(), 0.05, 5000.0);
    let c = DehaConfig::load(&resources().join("deha/deha.toml")).unwrap();
    let data = DehaData::load(&c, &resources()).unwrap();
    let mut deha: Deha = on_its_surface(c, &data, 0.02, 4000.0);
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
    let input = deha.state.energy.pump_hydraulic_j;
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

/// The VSDEHA and the EHA carry the thesis's §7.3 aircraft-class cylinder (2.372e-3 m²) and
/// the pumps the Ch. 4 method designs for the elevon (`design-dhp`: 1.2 / 4 / 11 and
/// 16 cm³/rev). Worked by hand at the useful force (34.2 kN, 14.42 MPa on the piston): the
/// VSDEHA's units at the maps' 168.6 rad/s give 4.201e-4 m³/s, 1.353 times the 0.1309 m/s
/// elevon rate; the EHA's unit at 167.55 rad/s 4.122e-4 m³/s, 1.328 times; both reliefs
/// (15 MPa across the piston) carry 35.58 kN, 1.014 times the 35.08 kN design force. (§7.3's
/// 3 + 6 and 9 cm³/rev reached 0.65 and 0.67 of an older, smaller duty.)
#[test]
fn vsdeha_and_eha_reach_the_elevon_rate_at_the_peak_load() {
    let s = vsdeha_harness::sizing::evaluate(&resources()).unwrap();
    let ratio = |architecture: &str, quantity_starts: &str| {
        s.checks
            .iter()
            .find(|c| c.architecture == architecture && c.quantity.starts_with(quantity_starts))
            .unwrap_or_else(|| panic!("{architecture}: no check '{quantity_starts}…'"))
            .ratio
    };
    for (architecture, quantity, lo, hi) in [
        ("vsdeha", "velocity", 1.34, 1.36),
        ("eha", "velocity", 1.32, 1.34),
        ("vsdeha", "force", 1.01, 1.02),
        ("eha", "force", 1.01, 1.02),
    ] {
        let r = ratio(architecture, quantity);
        assert!(
            (lo..=hi).contains(&r),
            "{architecture} {quantity}: {r:.4} of the requirement"
        );
    }
}

/// Through the lever arm every architecture resists at least the margin (1.5) times the peak
/// hinge moment of the roll-turn (`vsdeha sizing`, last table), worked by hand: SHA ⅔ × 20 MPa
/// × 2.65e-3 m² = 35.3 kN, 1.55; DHA 35.39 kN, 1.55; DEHA 18 MPa on A + C less 1 MPa on B + D,
/// 38.5 kN, 1.69; VSDEHA and EHA 35.58 kN, 1.56. (`roll_turn.rs` holds the sizing file's peak
/// to the run.)
#[test]
fn every_actuator_carries_the_peak_hinge_moment_with_the_margin() {
    let s = vsdeha_harness::sizing::evaluate(&resources()).unwrap();
    assert_eq!(s.hinge_capacity.len(), 5);
    for (architecture, by_hand) in [
        ("sha", 1.550),
        ("dha", 1.552),
        ("deha", 1.690),
        ("vsdeha", 1.561),
        ("eha", 1.561),
    ] {
        let h = s
            .hinge_capacity
            .iter()
            .find(|h| h.architecture == architecture)
            .unwrap();
        assert!(
            h.over_peak >= s.duty.margin && (h.over_peak - by_hand).abs() <= 0.005,
            "{architecture}: {:.0} N·m is {:.3} × the peak (by hand {by_hand})",
            h.hinge_moment_nm,
            h.over_peak
        );
    }
}

/// Holding, the DEHA's units keep turning at the fixed speed and vent through their open
/// valves: the whole pump output is lost in the vent valves, none reaches the cylinder.
#[test]
fn deha_holding_circulates_its_units_flow_through_the_vent_valves() {
    let mut a = deha();
    a.advance(0.3, &hold(0.02, 4000.0)).unwrap();
    let e0 = a.state.energy;
    a.advance(0.5, &hold(0.02, 4000.0)).unwrap();
    let e1 = a.state.energy;
    let pumped = e1.pump_hydraulic_j - e0.pump_hydraulic_j;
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
    let dir = vsdeha_harness::scratch::path("bad-keys").expect("a scratch folder");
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
            _ => vsdeha::vsdeha::VsdehaConfig::load(&path)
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

/// §5.2's design point worked by hand for a round duty (1000 N·m, margin 1.5, 0.1 m/rad,
/// 90°/s, ±30°, 20 kg, 1000 N·s/m, t_s 0.2 s, 1 MPa return): F_u = 1.5 × 1000 / 0.1 = 15 kN;
/// v_max = π/2 × 0.1 = 0.15708 m/s; x_max = π/6 × 0.1 = 0.05236 m; ω_n = 6 / 0.2 = 30 rad/s;
/// a_max = x_max·ω_n² = 47.124 m/s²; F_u + B·v_max = 15 157.08 N; F_u + M·a_max = 15 942.48 N,
/// the design force; the SHA at 21 MPa then needs A = F_d / (⅔ × 20 MPa) = 1.19569e-3 m² and
/// A·v_max = 1.87818e-4 m³/s through its valve.
#[test]
fn design_point_as_worked_by_hand() {
    let duty = vsdeha_harness::sizing::ElevonDuty {
        peak_hinge_moment_nm: 1000.0,
        margin: 1.5,
        lever_arm_m: 0.1,
        rate_deg_s: 90.0,
        deflection_deg: 30.0,
        moved_mass_kg: 20.0,
        viscous_friction_ns_m: 1000.0,
        settling_time_s: 0.2,
        return_pressure_pa: 1.0e6,
    };
    let d = duty.design_point();
    for (what, got, by_hand) in [
        ("F_u", d.useful_force_n, 15_000.0),
        ("v_max", d.max_velocity_m_s, 0.157_079_63),
        ("x_max", d.max_displacement_m, 0.052_359_88),
        ("ω_n", d.natural_frequency_rad_s, 30.0),
        ("a_max", d.max_acceleration_m_s2, 47.123_890),
        ("F at v_max", d.force_at_max_velocity_n, 15_157.080),
        ("F at a_max", d.force_at_max_acceleration_n, 15_942.478),
        ("F_d", d.design_force_n, 15_942.478),
        ("SHA area", duty.sha_piston_area_m2(21.0e6), 1.195_686e-3),
        (
            "SHA valve flow",
            duty.sha_required_valve_flow_m3_s(21.0e6),
            1.878_18e-4,
        ),
    ] {
        assert!(
            (got / by_hand - 1.0).abs() < 1e-6,
            "{what}: {got} against {by_hand} by hand"
        );
    }
}

/// The SHA FMU's hinge-moment limit follows the parameters in force, not the file: the supply
/// on the piston through the lever arm, 21 MPa × 2.65e-3 m² × 0.05 m/rad = 2782.5 N·m as
/// shipped, taken up to twice that (blowing back beyond it); with the supply set to 10 MPa it
/// falls to 1325 N·m, and 4000 N·m, accepted before, is refused.
#[test]
fn the_sha_hinge_moment_limit_follows_the_supply_pressure_in_force() {
    use vsdeha::fmi::model::FmuModel;
    use vsdeha::fmi::surface::vr;
    let mut fmu = vsdeha::sha::fmu::ShaFmu::load(&resources()).unwrap();
    assert!((fmu.hinge_moment_limit_nm() - 2782.5).abs() < 1e-6);
    assert!(fmu.set_real(vr::HINGE_MOMENT, 4000.0).is_ok());
    fmu.set_real(vr::HINGE_MOMENT, 0.0).unwrap();
    fmu.set_real(305, 10.0e6).unwrap();
    assert!((fmu.hinge_moment_limit_nm() - 1325.0).abs() < 1e-6);
    assert!(fmu.set_real(vr::HINGE_MOMENT, 4000.0).is_err());
    assert!(fmu.set_real(vr::HINGE_MOMENT, 2600.0).is_ok());
}

/// Every elevon position loop follows one design rule (resources/requirements/elevon-actuator.toml):
/// its velocity gain is the bandwidth of ADMIRE's own actuator, 20 1/s — the SHA's and the
/// DEHA's as stated, the VSDEHA's and the EHA's as kp·K_q/A of their flow-gain controllers —
/// and an energy design only raises it (the SHA's to 25 1/s, where its resolution step settles).
#[test]
fn every_elevon_position_loop_has_admire_s_bandwidth() {
    let requirement = vsdeha_harness::response::requirement::Requirement::load(
        &resources().join("requirements/elevon-actuator.toml"),
    )
    .unwrap();
    let admire = requirement.reference.bandwidth_rad_s;
    assert_eq!(
        admire, 20.0,
        "Forssell & Nilsson 2005, eq. 2.73: 1/(0.05 s + 1)"
    );
    let sha = ShaConfig::load(&resources().join("sha/sha.toml")).unwrap();
    let deha = DehaConfig::load(&resources().join("deha/deha.toml")).unwrap();
    let v = vsdeha::vsdeha::VsdehaConfig::load(&resources().join("vsdeha/elevon.toml")).unwrap();
    let e = vsdeha::eha::EhaConfig::load(&resources().join("eha/elevon.toml")).unwrap();
    assert!(
        sha.control.loop_gain_per_s >= admire,
        "the SHA's design: {} 1/s",
        sha.control.loop_gain_per_s
    );
    let gains = [
        (
            "sha",
            sha.control_previous
                .expect("the control the design replaced")
                .loop_gain_per_s,
        ),
        ("deha", deha.control.velocity_gain_per_s),
        (
            "vsdeha",
            v.control.position.kp * v.control.position.flow_gain_m2_s / v.cylinder.area_extend_m2,
        ),
        (
            "eha",
            e.control.position.kp * e.control.position.flow_gain_m2_s / e.cylinder.area_extend_m2,
        ),
    ];
    for (id, k) in gains {
        assert!((k / admire - 1.0).abs() < 0.005, "{id}: {k} 1/s");
    }
}
