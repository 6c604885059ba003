//! The method against Digital DATCOM's sample case and our worked example.

use super::charts::interpolate;
use super::planform::segment_mac_m;
use super::*;
use std::path::Path;

const DEG: f64 = 180.0 / std::f64::consts::PI;

fn charts() -> DatcomCharts {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../resources/aircraft/datcom-hinge-charts.toml"
    );
    DatcomCharts::load(Path::new(path)).expect("chart file loads")
}

/// ADMIRE wing of §4: S 45 m², b 10 m, MAC 5.2 m, straight unswept trailing edge.
fn admire_wing() -> WingPlanform {
    WingPlanform::from_area_span_mac(45.0, 10.0, 5.2, 0.0).expect("trapezoid exists")
}

/// Elevons of `admire.toml` along the trailing edge, the outer one ending at the tip:
/// spans from area/chord (1.35/0.68 and 1.20/0.95 m).
fn admire_elevons() -> (PlainFlapGeometry, PlainFlapGeometry) {
    let y_split = 5.0 - 1.35 / 0.68;
    let flap = |chord_m, inboard_station_m, outboard_station_m| PlainFlapGeometry {
        chord_m,
        inboard_station_m,
        outboard_station_m,
        thickness_ratio: 0.05,
        te_half_angle_tan_90_99: None,
        te_half_angle_tan_95_99: None,
        hinge_thickness_m: None,
        balance_chord_m: 0.0,
        nose_shape: NoseShape::Round,
        hinge_sweep_deg: Some(0.0),
    };
    (
        flap(0.95, y_split - 1.20 / 0.95, y_split),
        flap(0.68, y_split, 5.0),
    )
}

/// M 0.5 at 1000 m ISA as in §4.1 / admire.py: ρ 1.112, V = 0.5·336, T 281.65 K.
fn admire_reynolds() -> f64 {
    reynolds_number_mac(1.112, 168.0, 288.15 - 6.5, 5.2)
}

#[test]
fn chart_file_loads_and_bad_tables_are_refused() {
    let c = charts();
    assert_eq!(c.wing_b2.values.len(), 6);
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../resources/aircraft/datcom-hinge-charts.toml"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let short = text.replace("breakpoints = [2.0, 3.0, 4.0,", "breakpoints = [3.0, 4.0,");
    let e = DatcomCharts::from_toml_str(&short, "t").unwrap_err();
    assert!(
        e.contains("wing_ch_alpha_increment") && e.contains("values"),
        "{e}"
    );
    let decreasing = text.replace(
        "[0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.74,",
        "[0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 0.74,",
    );
    let e = DatcomCharts::from_toml_str(&decreasing, "t").unwrap_err();
    assert!(e.contains("wing_k_alpha") && e.contains("increase"), "{e}");
    let unknown = text.replace("intercept = 6.28", "intercept = 6.28\nfoo = 1");
    let e = DatcomCharts::from_toml_str(&unknown, "t").unwrap_err();
    assert!(e.contains("line"), "{e}");
}

#[test]
fn interpolation_is_linear_and_clamped() {
    let xs = [0.0, 1.0, 3.0];
    let ys = [1.0, 3.0, 7.0];
    assert_eq!(interpolate(&xs, &ys, -1.0), Some(1.0));
    assert_eq!(interpolate(&xs, &ys, 0.5), Some(2.0));
    assert_eq!(interpolate(&xs, &ys, 2.0), Some(5.0));
    assert_eq!(interpolate(&xs, &ys, 9.0), Some(7.0));
    assert_eq!(interpolate(&xs, &ys, f64::NAN), None);
    assert_eq!(interpolate(&xs, &ys[..2], 0.5), None);
}

#[test]
fn naca_0005_trailing_edge_angles() {
    let (t90, t95) = naca00_te_half_angle_tans(0.05);
    assert!((t90 - 0.0547).abs() < 5e-5, "{t90}");
    assert!((t95 - 0.0564).abs() < 5e-5, "{t95}");
}

/// Digital DATCOM sample problem 5 case 2 (data/sprob.in): the inputs run.py derives,
/// with a tapered flap chord and a swept hinge, through the section → wing entry points.
#[test]
fn datcom_sample_problem_5_case_2() {
    let c = charts();
    let (cr, ct, s) = (1.16, 0.346, 1.5);
    let lam: f64 = ct / cr;
    let a0 = (2.0 * s) * (2.0 * s) / ((cr + ct) * s);
    let t_le = 45f64.to_radians().tan() + 4.0 / a0 * 0.25 * (1.0 - lam) / (1.0 + lam);
    let wing = WingPlanform {
        span_m: 2.0 * s,
        root_chord_m: cr,
        tip_chord_m: ct,
        leading_edge_sweep_deg: t_le.atan().to_degrees(),
    };
    let (a, lc4, lle) = (
        wing.aspect_ratio(),
        wing.quarter_chord_sweep_rad(),
        wing.leading_edge_sweep_rad(),
    );
    assert!((lc4.to_degrees() - 45.0).abs() < 1e-9);
    let t_te = wing.trailing_edge_sweep_rad().tan();
    let (bi, bo, cfi, cfo) = (0.208, 0.708, 0.2094, 0.1554);
    // CFOCA as liftfp.f: flap chord at the segment MAC station over the segment MAC.
    let (ci, co) = (wing.local_chord_m(bi), wing.local_chord_m(bo));
    let tr = co / ci;
    let eta_mac = (1.0 + 2.0 * tr) / (3.0 * (1.0 + tr));
    let e = (cfi - eta_mac * (cfi - cfo)) / segment_mac_m(ci, co);
    let lhl = (((bo - bi) * t_te + (cfi - cfo)) / (bo - bi)).atan();
    let e_n = flap_chord_ratio_normal(e, lc4, lle, lhl);
    let (cb, t_hl) = (0.01125, 0.0225);
    let cb_cf = cb * 2.0 / (cfi + cfo);
    let tan_bl = ((cfi - cfo) * (1.0 + cb_cf) + (bo - bi) * t_te) / (bo - bi);
    let cb_n = balance_chord_ratio_normal(cb_cf, lc4, t_te.atan(), tan_bl.atan());
    let section = section_derivatives(
        &c,
        &SectionInputs {
            thickness_ratio: 0.06,
            flap_chord_ratio: e,
            te_half_angle_tan_90_99: 0.0522,
            te_half_angle_tan_95_99: 0.0391,
            balance_ratio: balance_ratio(cb, t_hl, 0.5 * (cfi + cfo)),
            nose_shape: NoseShape::Round,
            log10_reynolds_mac: (4.26e6 * wing.mean_chord_m()).log10(),
            mach: 0.6,
        },
    )
    .unwrap();
    let inputs = WingInputs {
        aspect_ratio: a,
        quarter_chord_sweep_rad: lc4,
        hinge_sweep_rad: lhl,
        flap_chord_ratio_normal: e_n,
        balance_chord_ratio_normal: cb_n,
        eta_inboard: bi / s,
        eta_outboard: bo / s,
        section_lift_slope_per_rad: Some(0.131 * DEG),
        flap_lift_factor: 1.0,
    };
    let w = wing_derivatives(&c, &section, &inputs).unwrap();
    let (cha, chd) = (w.ch_alpha_per_rad / DEG, w.ch_delta_per_rad / DEG);
    println!(
        "sample 5/2: A {a:.3} E {e:.4} E' {e_n:.4} Λ_HL {:.2}° cb/cf' {cb_n:.4}",
        lhl * DEG
    );
    println!("  C_hα {cha:.4e}/deg (DATCOM −3.847e-3), C_hδ {chd:.4e}/deg (DATCOM −9.630e-3)");
    assert!(((cha - -3.847e-3) / -3.847e-3).abs() < 0.01, "{cha}");
    assert!(((chd - -9.630e-3) / -9.630e-3).abs() < 0.01, "{chd}");
}

#[test]
fn admire_wing_planform() {
    let w = admire_wing();
    println!(
        "ADMIRE trapezoid: c_r {:.4} c_t {:.4} Λ_LE {:.3}° Λ_c/4 {:.3}° Λ_TE {:.3}° A {:.4} S {:.3} MAC {:.4}",
        w.root_chord_m,
        w.tip_chord_m,
        w.leading_edge_sweep_deg,
        w.quarter_chord_sweep_rad().to_degrees(),
        w.trailing_edge_sweep_rad().to_degrees(),
        w.aspect_ratio(),
        w.area_m2(),
        w.mean_chord_m()
    );
    assert!((w.root_chord_m - 7.574).abs() < 1e-3 && (w.tip_chord_m - 1.426).abs() < 1e-3);
    assert!((w.leading_edge_sweep_deg - 50.9).abs() < 0.05);
    assert!((w.quarter_chord_sweep_rad().to_degrees() - 42.7).abs() < 0.05);
    assert!(w.trailing_edge_sweep_rad().abs() < 1e-12);
    assert!((w.area_m2() - 45.0).abs() < 1e-9 && (w.mean_chord_m() - 5.2).abs() < 1e-9);
}

/// §4 worked example, file geometry: inner −0.141/−0.602, outer +0.063/−0.440 per rad.
#[test]
fn admire_elevons_worked_example() {
    let (c, wing) = (charts(), admire_wing());
    let (inner, outer) = admire_elevons();
    let re = admire_reynolds();
    assert!((re - 5.53e7).abs() < 0.01e7, "{re}");
    let q = 15_692.5;
    for (name, flap, cha_ref, chd_ref, h_ref) in [
        ("inner", inner, -0.141, -0.602, 2101.0),
        ("outer", outer, 0.063, -0.440, 1027.0),
    ] {
        let d = plain_flap_derivatives(&c, &wing, &flap, 0.5, re).unwrap();
        let h = d.hinge_moment_n_m(q, 5.0 / DEG, 10.0 / DEG);
        println!(
            "{name}: η {:.3}–{:.3} E {:.3} E' {:.3} k_lα {:.4} c_hα(M) {:.4} c_hδ(M) {:.4} \
             α_δ {:.4} K_α {:.4} K_δ {:.4} B₂ {:.4} ΔC_hα {:.4} ΔC_hδ {:.4} → C_hα {:.4} \
             C_hδ {:.4} /rad, H(5°,10°) {h:.1} N·m; clamps {:?}",
            d.eta_inboard,
            d.eta_outboard,
            d.flap_chord_ratio,
            d.flap_chord_ratio_normal,
            d.section.k_cl_alpha,
            d.section.ch_alpha_per_rad,
            d.section.ch_delta_per_rad,
            d.wing.alpha_delta,
            d.wing.k_alpha,
            d.wing.k_delta,
            d.wing.b2,
            d.wing.delta_ch_alpha_per_rad,
            d.wing.delta_ch_delta_per_rad,
            d.ch_alpha_per_rad,
            d.ch_delta_per_rad,
            d.section.clamped_lookups
        );
        assert!((d.ch_alpha_per_rad - cha_ref).abs() < 0.005, "{name} C_hα");
        assert!((d.ch_delta_per_rad - chd_ref).abs() < 0.005, "{name} C_hδ");
        assert!((h - h_ref).abs() < 0.01 * h_ref, "{name} H {h}");
    }
}

#[test]
fn ch_delta_grows_with_mach_and_balance_relieves_it() {
    let (c, wing) = (charts(), admire_wing());
    let (inner, _) = admire_elevons();
    let re = admire_reynolds();
    let at = |m: f64, f: &PlainFlapGeometry| plain_flap_derivatives(&c, &wing, f, m, re).unwrap();
    let low = at(0.3, &inner);
    let low_scaled = low.section.ch_delta_per_rad * low.section.beta;
    let mut last = 0.0;
    for m in [0.3, 0.4, 0.5, 0.6, 0.7, 0.8] {
        let d = at(m, &inner);
        assert!(d.ch_delta_per_rad.abs() > last, "M {m}");
        last = d.ch_delta_per_rad.abs();
        let section_scaled = d.section.ch_delta_per_rad * d.section.beta;
        assert!((section_scaled - low_scaled).abs() < 1e-12, "section ∝ 1/β");
    }
    let (d3, d8) = (at(0.3, &inner), at(0.8, &inner));
    let growth = d8.ch_delta_per_rad / d3.ch_delta_per_rad;
    let beta_ratio = d3.section.beta / d8.section.beta;
    println!(
        "C_hδ M0.3 {:.4}, M0.8 {:.4}: ×{growth:.3} (β ratio {beta_ratio:.3})",
        d3.ch_delta_per_rad, d8.ch_delta_per_rad
    );
    // C_hδ = −a/β + b: the α_δ·c_hα term and ΔC_hδ do not vary with Mach, so the wing
    // value grows a little faster than 1/β.
    assert!(
        (growth / beta_ratio - 1.0).abs() < 0.15,
        "{growth} vs {beta_ratio}"
    );

    let plain = at(0.5, &inner);
    for nose in [NoseShape::Round, NoseShape::Elliptic, NoseShape::Sharp] {
        let balanced = PlainFlapGeometry {
            balance_chord_m: 0.25 * inner.chord_m,
            nose_shape: nose,
            ..inner
        };
        let d = at(0.5, &balanced);
        println!(
            "{nose:?} nose c_b/c_f 0.25: B {:.3} C_hα {:.4} C_hδ {:.4}",
            d.balance_ratio, d.ch_alpha_per_rad, d.ch_delta_per_rad
        );
        assert!(d.balance_ratio > 0.2);
        assert!(
            d.ch_delta_per_rad.abs() < plain.ch_delta_per_rad.abs(),
            "{nose:?}"
        );
    }
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let (c, wing) = (charts(), admire_wing());
    let (inner, outer) = admire_elevons();
    let re = admire_reynolds();
    let run = |w: &WingPlanform, f: &PlainFlapGeometry, m: f64, r: f64| {
        plain_flap_derivatives(&c, w, f, m, r)
    };
    assert!(run(&wing, &inner, 1.2, re).unwrap_err().contains("Mach"));
    assert!(run(&wing, &inner, 1.0, re).is_err());
    assert!(run(&wing, &inner, f64::NAN, re).is_err());
    assert!(run(&wing, &inner, 0.5, f64::NAN).is_err());
    assert!(run(&wing, &inner, 0.5, -1.0).is_err());
    let nan_chord = PlainFlapGeometry {
        chord_m: f64::NAN,
        ..inner
    };
    assert!(run(&wing, &nan_chord, 0.5, re).is_err());
    let swapped = PlainFlapGeometry {
        inboard_station_m: inner.outboard_station_m,
        outboard_station_m: inner.inboard_station_m,
        ..inner
    };
    assert!(run(&wing, &swapped, 0.5, re)
        .unwrap_err()
        .contains("stations"));
    let past_tip = PlainFlapGeometry {
        outboard_station_m: 5.5,
        ..outer
    };
    assert!(run(&wing, &past_tip, 0.5, re).is_err());
    let too_deep = PlainFlapGeometry {
        chord_m: 1.5,
        ..outer
    };
    assert!(run(&wing, &too_deep, 0.5, re).is_err());
    let skewed = PlainFlapGeometry {
        hinge_sweep_deg: Some(10.0),
        ..inner
    };
    assert!(run(&wing, &skewed, 0.5, re)
        .unwrap_err()
        .contains("hinge sweep"));
    let thick = PlainFlapGeometry {
        thickness_ratio: -0.1,
        ..inner
    };
    assert!(run(&wing, &thick, 0.5, re).is_err());
    let nan_wing = WingPlanform {
        span_m: f64::NAN,
        ..wing
    };
    assert!(run(&nan_wing, &inner, 0.5, re).is_err());
    assert!(WingPlanform::from_area_span_mac(45.0, 10.0, 9.0, 0.0).is_err());
    let section = section_derivatives(
        &c,
        &SectionInputs {
            thickness_ratio: 0.05,
            flap_chord_ratio: 0.25,
            te_half_angle_tan_90_99: 0.05,
            te_half_angle_tan_95_99: 0.05,
            balance_ratio: 0.0,
            nose_shape: NoseShape::Round,
            log10_reynolds_mac: 7.0,
            mach: 0.5,
        },
    )
    .unwrap();
    let inputs = WingInputs {
        aspect_ratio: 3.0,
        quarter_chord_sweep_rad: 0.3,
        hinge_sweep_rad: 0.0,
        flap_chord_ratio_normal: 0.3,
        balance_chord_ratio_normal: 0.0,
        eta_inboard: 0.6,
        eta_outboard: 0.4,
        section_lift_slope_per_rad: None,
        flap_lift_factor: 1.0,
    };
    assert!(wing_derivatives(&c, &section, &inputs).is_err());
    let nan_a = WingInputs {
        aspect_ratio: f64::NAN,
        eta_outboard: 0.9,
        ..inputs
    };
    assert!(wing_derivatives(&c, &section, &nan_a).is_err());
}
