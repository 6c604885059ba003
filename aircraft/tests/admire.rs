//! The aircraft model held against ADMIRE 4.1: derivatives at M 0.5 / 1000 m taken
//! through the aerodynamics function and compared with the values ADMIRE's own data give
//! (resources/aircraft/admire-4.1-data.md, §3, §4, §6: single surface ±5° secants, β ±1°, rates
//! ±0.01; side force CY = −CC), the trim against ADMIRE's trim tables (§9), and two physics
//! checks that ADMIRE's numbers satisfy: the open-loop pitch instability and a roll mode of about
//! 0.34 s.

use aircraft::atmosphere::isa;
use aircraft::derivatives::point;
use aircraft::trim::trim;
use aircraft::{AircraftData, Surface};
use std::path::PathBuf;

fn data() -> AircraftData {
    let r = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../resources");
    AircraftData::load(&r.join("aircraft/admire.toml")).unwrap()
}

const ALPHAS: [f64; 7] = [0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0];

/// ADMIRE 4.1 at M 0.5, 1000 m, α 0, 2, …, 12° (admire-4.1-data.md).
const CL: [f64; 7] = [-0.0070, 0.1049, 0.2169, 0.3285, 0.4393, 0.5574, 0.6740];
const CD: [f64; 7] = [0.0124, 0.0137, 0.0195, 0.0327, 0.0537, 0.0840, 0.1239];
const CM: [f64; 7] = [-0.0125, -0.0059, 0.0018, 0.0107, 0.0196, 0.0285, 0.0374];
/// per degree of one surface: CL, Cm, CY (= −CC), Cl, Cn
const LOE: [[f64; 7]; 5] = [
    [
        0.00353, 0.00352, 0.00347, 0.00345, 0.00342, 0.00339, 0.00329,
    ],
    [
        -0.00152, -0.00150, -0.00150, -0.00151, -0.00148, -0.00142, -0.00130,
    ],
    [
        -0.00020, -0.00020, -0.00019, -0.00019, -0.00018, -0.00017, -0.00017,
    ],
    [
        0.00085, 0.00086, 0.00084, 0.00082, 0.00081, 0.00078, 0.00075,
    ],
    [
        0.00010, 0.00010, 0.00010, 0.00010, 0.00009, 0.00009, 0.00008,
    ],
];
const LIE: [[f64; 7]; 5] = [
    [
        0.00600, 0.00598, 0.00590, 0.00586, 0.00581, 0.00575, 0.00594,
    ],
    [
        -0.00250, -0.00247, -0.00246, -0.00248, -0.00243, -0.00234, -0.00230,
    ],
    [
        -0.00105, -0.00104, -0.00102, -0.00100, -0.00097, -0.00095, -0.00093,
    ],
    [
        0.00075, 0.00076, 0.00075, 0.00073, 0.00071, 0.00069, 0.00066,
    ],
    [
        0.00041, 0.00041, 0.00041, 0.00041, 0.00039, 0.00038, 0.00036,
    ],
];
const LC: [[f64; 7]; 5] = [
    [
        0.00063, 0.00059, 0.00053, 0.00053, 0.00059, 0.00063, 0.00056,
    ],
    [
        0.00152, 0.00153, 0.00154, 0.00155, 0.00156, 0.00157, 0.00158,
    ],
    [
        0.00024, 0.00033, 0.00043, 0.00050, 0.00055, 0.00059, 0.00069,
    ],
    [
        -0.00005, -0.00009, -0.00012, -0.00015, -0.00017, -0.00019, -0.00022,
    ],
    [
        0.00025, 0.00028, 0.00031, 0.00034, 0.00037, 0.00041, 0.00041,
    ],
];
/// rudder per degree: CY (= −CC), Cl, Cn
const RUD: [[f64; 7]; 3] = [
    [0.00340; 7],
    [0.00037; 7],
    [
        -0.00154, -0.00153, -0.00153, -0.00153, -0.00153, -0.00153, -0.00153,
    ],
];
/// per rad: CY_β, Cl_β, Cn_β
const BETA: [[f64; 7]; 3] = [
    [
        -0.6875, -0.6895, -0.6916, -0.6937, -0.6957, -0.6921, -0.6832,
    ],
    [
        -0.0392, -0.0700, -0.1008, -0.1287, -0.1540, -0.1777, -0.1966,
    ],
    [0.0619, 0.0660, 0.0700, 0.0730, 0.0748, 0.0766, 0.0749],
];
/// per unit rate: Cl_p, Cl_r, Cn_p, Cn_r, Cm_q
const RATES: [[f64; 7]; 5] = [
    [-0.2861; 7],
    [0.0476, 0.0594, 0.0712, 0.0896, 0.1147, 0.1398, 0.1478],
    [
        -0.0141, -0.0341, -0.0542, -0.0742, -0.0942, -0.1143, -0.1249,
    ],
    [-0.2711; 7],
    [
        -1.5031, -1.5446, -1.5861, -1.6276, -1.6690, -1.7105, -1.6981,
    ],
];

/// Within 10 % of ADMIRE's value, or within `floor` where that value is small.
fn close(ours: f64, admire: f64, floor: f64) -> bool {
    (ours - admire).abs() <= (0.1 * admire.abs()).max(floor)
}

/// Every coefficient and derivative of `admire-4.1-data.md` §3, α 0–12° at M 0.5, within 10 % (floors for
/// small values: 0.002 for the coefficients, 5e-5 per degree, 0.005 per rad of β, 0.01 per unit
/// rate), with its sign.
#[test]
fn derivatives_match_admire_at_mach_0_5() {
    let d = data();
    let mut misses = Vec::new();
    let mut n = 0;
    let mut check = |what: String, ours: f64, admire: f64, floor: f64| {
        n += 1;
        if !close(ours, admire, floor) || ours * admire < 0.0 && admire.abs() > floor {
            misses.push(format!("{what}: {ours:.5} vs {admire:.5}"));
        }
    };
    for (k, &alpha) in ALPHAS.iter().enumerate() {
        let p = point(&d, 0.5, alpha.to_radians());
        let at = |s: &str| format!("α {alpha}° {s}");
        let c = p.static_coefficients;
        check(at("CL"), c.CL, CL[k], 0.002);
        check(at("CD"), c.CD, CD[k], 0.002);
        check(at("Cm"), c.Cm, CM[k], 0.002);
        for (name, table) in [("LOE", &LOE), ("LIE", &LIE), ("LC", &LC)] {
            let e = p.per_deg[name];
            for (j, (key, v)) in [
                ("CL", e.CL),
                ("Cm", e.Cm),
                ("CY", e.CY),
                ("Cl", e.Cl),
                ("Cn", e.Cn),
            ]
            .into_iter()
            .enumerate()
            {
                check(at(&format!("{name} {key}/deg")), v, table[j][k], 5e-5);
            }
        }
        let e = p.per_deg[Surface::Rudder.code()];
        for (j, (key, v)) in [("CY", e.CY), ("Cl", e.Cl), ("Cn", e.Cn)]
            .into_iter()
            .enumerate()
        {
            check(at(&format!("RUD {key}/deg")), v, RUD[j][k], 5e-5);
        }
        let b = p.per_rad;
        for (j, (key, v)) in [
            ("CY_beta", b.CY_beta),
            ("Cl_beta", b.Cl_beta),
            ("Cn_beta", b.Cn_beta),
        ]
        .into_iter()
        .enumerate()
        {
            check(at(key), v, BETA[j][k], 0.005);
        }
        let r = p.rates;
        for (j, (key, v)) in [
            ("Cl_p", r.Cl_p),
            ("Cl_r", r.Cl_r),
            ("Cn_p", r.Cn_p),
            ("Cn_r", r.Cn_r),
            ("Cm_q", r.Cm_q),
        ]
        .into_iter()
        .enumerate()
        {
            check(at(key), v, RATES[j][k], 0.01);
        }
    }
    assert!(
        misses.is_empty(),
        "{} of {n} outside the tolerance:\n{}",
        misses.len(),
        misses.join("\n")
    );
}

/// ADMIRE's trim tables at 1000 m (`fcsx0.h`, `fcsu0.h`; admire-4.1-data.md §9): α and the
/// four (equal) elevons; canards and rudder at 0. Within 0.3°. The thrust is held against the
/// drag ADMIRE's data give at ADMIRE's own trim, q·S·CD with CD = CN·sinα + CT·cosα evaluated
/// through ADMIRE's build-up at that α and those elevons (cai 0, as its trim closes), within
/// 10 %: 9508, 10276 and 23224 N.
const ADMIRE_TRIMS: [(f64, f64, f64, f64); 3] = [
    (0.3, 6.033, 1.157, 0.03732),
    (0.5, 2.532, -0.441, 0.01452),
    (0.8, 1.129, -1.054, 0.01282),
];

#[test]
fn trim_matches_admire_at_mach_0_3_0_5_0_8() {
    let d = data();
    let mut wrong = Vec::new();
    for (mach, alpha_deg, elevon_deg, cd) in ADMIRE_TRIMS {
        let t = trim(&d, mach, 1000.0).unwrap();
        assert!(
            t.residual.iter().all(|r| *r < 1e-9),
            "M {mach}: {:?}",
            t.residual
        );
        if (t.alpha_rad.to_degrees() - alpha_deg).abs() > 0.3 {
            wrong.push(format!("M {mach}: α {:.3}°", t.alpha_rad.to_degrees()));
        }
        for s in Surface::ALL {
            let want = if Surface::ELEVONS.contains(&s) {
                elevon_deg
            } else {
                0.0
            };
            let got = t.surfaces.get(s).to_degrees();
            if (got - want).abs() > 0.3 {
                wrong.push(format!("M {mach}: {} {got:.3}°", s.code()));
            }
        }
        let thrust = t.throttle * d.engine.max_thrust_n;
        let air = isa(1000.0);
        let v = mach * air.speed_of_sound_m_s;
        let drag = 0.5 * air.density_kg_m3 * v * v * d.geometry.wing_area_m2 * cd;
        if (thrust - drag).abs() > 0.1 * drag {
            wrong.push(format!(
                "M {mach}: thrust {thrust:.0} N against {drag:.0} N"
            ));
        }
    }
    assert!(wrong.is_empty(), "{wrong:?}");
}

/// The dimensional roll and pitch derivatives at the M 0.5 / 1000 m trim.
fn dimensional(d: &AircraftData) -> (f64, f64, f64, f64) {
    let t = trim(d, 0.5, 1000.0).unwrap();
    let air = isa(1000.0);
    let v = t.airspeed_m_s;
    let qs = 0.5 * air.density_kg_m3 * v * v * d.geometry.wing_area_m2;
    let (b, c) = (d.geometry.span_m, d.geometry.mean_chord_m);
    let p = point(d, 0.5, t.alpha_rad);
    let h = 0.5_f64.to_radians();
    let (up, down) = (
        point(d, 0.5, t.alpha_rad + h),
        point(d, 0.5, t.alpha_rad - h),
    );
    let cl_alpha = (up.static_coefficients.CL - down.static_coefficients.CL) / (2.0 * h);
    let cm_alpha = (up.static_coefficients.Cm - down.static_coefficients.Cm) / (2.0 * h);
    let l_p = qs * b * p.rates.Cl_p * (b / (2.0 * v)) / d.mass.ixx_kg_m2;
    let z_alpha = -qs * cl_alpha / (d.mass.mass_kg * v);
    let m_alpha = qs * c * cm_alpha / d.mass.iyy_kg_m2;
    let m_q = qs * c * p.rates.Cm_q * (c / (2.0 * v)) / d.mass.iyy_kg_m2;
    (l_p, z_alpha, m_alpha, m_q)
}

/// ADMIRE is unstable in pitch without its flight control: the short-period pair
/// [α̇, q̇] = [[Z_α, 1], [M_α, M_q]]·[α, q] has a real root in the right half-plane
/// (ADMIRE's Cm rises with α, admire-4.1-data.md §3).
#[test]
fn open_loop_pitch_is_unstable() {
    let (_, z_alpha, m_alpha, m_q) = dimensional(&data());
    let (tr, det) = (z_alpha + m_q, z_alpha * m_q - m_alpha);
    let root = 0.5 * (tr + (tr * tr - 4.0 * det).max(0.0).sqrt());
    assert!(
        det < 0.0 && root > 0.0,
        "det {det}, largest root {root} 1/s"
    );
}

/// The roll mode, τ = −1/L_p, about 0.34 s at M 0.5 (ADMIRE's Cl_p −0.286 gives 0.35 s).
#[test]
fn roll_mode_time_constant_is_about_0_34_s() {
    let (l_p, ..) = dimensional(&data());
    let tau = -1.0 / l_p;
    assert!((tau - 0.34).abs() < 0.034, "τ {tau:.3} s");
}

/// ADMIRE's aileron power depends on the elevons' symmetric setting (its `crmda` term): the
/// inner elevons' roll for δai = 5° about δei at M 0.5, admire-4.1-data.md §5 (α 0, 4, 8, 12°),
/// within 2 % (or 5e-5): with it the symmetric and antisymmetric tables superpose as ADMIRE's
/// pair does.
#[test]
fn aileron_power_follows_the_symmetric_elevon_setting() {
    use aircraft::aero::{coefficients, RateHats};
    use aircraft::Surfaces;
    let d = data();
    let admire: [(f64, [f64; 4]); 5] = [
        (-20.0, [0.00330, 0.00331, 0.00341, 0.00383]),
        (-10.0, [0.00686, 0.00691, 0.00664, 0.00640]),
        (0.0, [0.00747, 0.00746, 0.00714, 0.00668]),
        (10.0, [0.00762, 0.00750, 0.00680, 0.00599]),
        (20.0, [0.00240, 0.00271, 0.00273, 0.00286]),
    ];
    let cl = |alpha: f64, lie: f64, rie: f64| {
        let mut s = Surfaces::default();
        s.set(Surface::LeftInnerElevon, lie.to_radians());
        s.set(Surface::RightInnerElevon, rie.to_radians());
        coefficients(&d, 0.5, alpha.to_radians(), 0.0, &RateHats::default(), &s).Cl
    };
    let mut wrong = Vec::new();
    for (dei, row) in admire {
        for (alpha, want) in [0.0, 4.0, 8.0, 12.0].into_iter().zip(row) {
            let got = cl(alpha, dei + 5.0, dei - 5.0) - cl(alpha, dei, dei);
            if !close_within(got, want, 0.02, 5e-5) {
                wrong.push(format!("δei {dei}°, α {alpha}°: {got:.5} vs {want:.5}"));
            }
        }
    }
    assert!(wrong.is_empty(), "{wrong:?}");
}

fn close_within(ours: f64, admire: f64, relative: f64, floor: f64) -> bool {
    (ours - admire).abs() <= (relative * admire.abs()).max(floor)
}

/// Between the tables' points: at α 3, 5, 7, 9, 11° (between the α breakpoints) and at M 0.65
/// (between two Mach rows) the static CL, CD, Cm and the LOE's and LIE's CL, Cm, Cl per degree
/// (±5° secants) against ADMIRE 4.1 evaluated there by the research pass's harness (the same
/// build-up as admire-4.1-data.md), within 3 % (floors 2e-4, 2e-5 per degree): the bilinear
/// tables' error where they interpolate.
#[test]
fn between_the_grid_points_the_tables_follow_admire() {
    type Point = (f64, f64, [f64; 3], [f64; 3], [f64; 3]);
    const ADMIRE: [Point; 10] = [
        (
            0.5,
            3.0,
            [0.16094, 0.01585, -0.00262],
            [0.003486, -0.001493, 0.000853],
            [0.005923, -0.002453, 0.000754],
        ),
        (
            0.5,
            5.0,
            [0.27276, 0.02515, 0.00628],
            [0.003463, -0.001502, 0.000833],
            [0.005884, -0.002468, 0.000736],
        ),
        (
            0.5,
            7.0,
            [0.38399, 0.04226, 0.01518],
            [0.003436, -0.001510, 0.000814],
            [0.005838, -0.002483, 0.000720],
        ),
        (
            0.5,
            9.0,
            [0.49833, 0.06781, 0.02409],
            [0.003405, -0.001451, 0.000796],
            [0.005785, -0.002385, 0.000703],
        ),
        (
            0.5,
            11.0,
            [0.61599, 0.10283, 0.03299],
            [0.003361, -0.001362, 0.000770],
            [0.005883, -0.002319, 0.000680],
        ),
        (
            0.65,
            3.0,
            [0.16905, 0.01626, -0.00489],
            [0.003078, -0.001546, 0.000767],
            [0.005735, -0.002619, 0.000690],
        ),
        (
            0.65,
            5.0,
            [0.28174, 0.02618, 0.00165],
            [0.003007, -0.001548, 0.000748],
            [0.005601, -0.002623, 0.000673],
        ),
        (
            0.65,
            7.0,
            [0.39375, 0.04434, 0.00866],
            [0.002931, -0.001543, 0.000724],
            [0.005460, -0.002615, 0.000652],
        ),
        (
            0.65,
            9.0,
            [0.50754, 0.07121, 0.01567],
            [0.002852, -0.001507, 0.000701],
            [0.005312, -0.002554, 0.000631],
        ),
        (
            0.65,
            11.0,
            [0.62377, 0.10783, 0.02268],
            [0.002745, -0.001397, 0.000679],
            [0.005254, -0.002449, 0.000611],
        ),
    ];
    let d = data();
    let mut wrong = Vec::new();
    for (mach, alpha, stat, loe, lie) in ADMIRE {
        let p = point(&d, mach, alpha.to_radians());
        let c = p.static_coefficients;
        for (k, ours, admire) in [
            ("CL", c.CL, stat[0]),
            ("CD", c.CD, stat[1]),
            ("Cm", c.Cm, stat[2]),
        ] {
            if !close_within(ours, admire, 0.03, 2e-4) {
                wrong.push(format!("M {mach} α {alpha}° {k}: {ours:.5} vs {admire:.5}"));
            }
        }
        // secants over ±5° of one surface, as ADMIRE's numbers are
        for (name, surface, want) in [
            ("LOE", Surface::LeftOuterElevon, loe),
            ("LIE", Surface::LeftInnerElevon, lie),
        ] {
            let at = |deg: f64| {
                let mut s = aircraft::Surfaces::default();
                s.set(surface, deg.to_radians());
                aircraft::aero::coefficients(
                    &d,
                    mach,
                    alpha.to_radians(),
                    0.0,
                    &aircraft::aero::RateHats::default(),
                    &s,
                )
            };
            let (up, down) = (at(5.0), at(-5.0));
            for (k, ours, admire) in [
                ("CL", (up.CL - down.CL) / 10.0, want[0]),
                ("Cm", (up.Cm - down.Cm) / 10.0, want[1]),
                ("Cl", (up.Cl - down.Cl) / 10.0, want[2]),
            ] {
                if !close_within(ours, admire, 0.03, 2e-5) {
                    wrong.push(format!(
                        "M {mach} α {alpha}° {name} {k}/deg: {ours:.6} vs {admire:.6}"
                    ));
                }
            }
        }
    }
    assert!(wrong.is_empty(), "{wrong:?}");
}
