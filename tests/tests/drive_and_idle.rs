//! The electric drive against Annex B, and the idle power of the DHP (§7.2.2).

use vsdeha::motor::{dq_steady_state_input_w, MotorModelKind, MotorParams};
use vsdeha::table::read_csv;
use vsdeha_tests::{idle_power_w, rel, resources};

/// Annex B test 1 (motor + inverter, vector control): the dq machine under IFOC, with the
/// Annex B inverter losses, draws the measured grid power at all 28 speed × torque points
/// within 10 %.
#[test]
fn dq_drive_matches_annex_b_input_power() {
    let p = MotorParams::load(&resources().join("motor")).unwrap();
    let (_, rows) = read_csv(&resources().join("motor/annex_b_vector_control_total.csv")).unwrap();
    assert_eq!(rows.len(), 28);
    for r in rows {
        let (rpm, torque, measured) = (r[0], r[1], r[2]);
        let model = dq_steady_state_input_w(&p, rpm * vsdeha::RPM, torque);
        assert!(
            rel(model, measured) < 0.10,
            "{rpm} rpm {torque} N·m: model {model:.0} W, measured {measured:.0} W"
        );
    }
}

/// §7.2.2: idle DHP electrical power 340 W at 1 MPa pump differential (suction at 0, return at
/// 1 MPa) and 245 W at 0 MPa (pressurised reservoir), within 20 %, for both drive models.
#[test]
fn idle_power_matches_section_7_2_2() {
    for model in [MotorModelKind::Reduced, MotorModelKind::Dq] {
        let at_1mpa = idle_power_w(model, 0.0);
        let at_0 = idle_power_w(model, 1.0e6);
        assert!(
            rel(at_1mpa, 340.0) < 0.20,
            "{model:?}: {at_1mpa:.0} W at 1 MPa"
        );
        assert!(rel(at_0, 245.0) < 0.20, "{model:?}: {at_0:.0} W at 0 MPa");
        assert!(at_1mpa > at_0);
    }
}

/// §7.3: "even without torque, it is necessary an electric power between the range of 260 to
/// 525 W, depending on the rotational frequency" — Annex B's lightest-load points, 264.1 W at
/// 450 rpm and 0.385 N·m to 525.8 W at 1800 rpm and 0.419 N·m (both among the 28 points
/// above). At the VSDEHA's 100 rpm idle, below Annex B's lowest measured speed, the dq drive
/// at zero torque draws less than at the 450 rpm point, and more than nothing (printed).
#[test]
fn no_load_power_at_100_rpm_lies_below_annex_b_lowest_point() {
    let p = MotorParams::load(&resources().join("motor")).unwrap();
    let at_100 = dq_steady_state_input_w(&p, 100.0 * vsdeha::RPM, 0.0);
    let at_450 = dq_steady_state_input_w(&p, 450.0 * vsdeha::RPM, 0.385);
    let at_1800 = dq_steady_state_input_w(&p, 1800.0 * vsdeha::RPM, 0.419);
    println!(
        "dq drive: {at_100:.0} W at 100 rpm and 0 N·m, {at_450:.0} W at 450 rpm (Annex B 264.1), {at_1800:.0} W at 1800 rpm (Annex B 525.8)"
    );
    assert!(at_100 > 0.0 && at_100 < at_450 && at_450 < at_1800);
}
