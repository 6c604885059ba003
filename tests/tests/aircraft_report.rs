//! `vsdeha aircraft`: the trim and the model's coefficients and derivatives as JSON, the
//! derivatives taken through the aerodynamics function by central differences.

use vsdeha_harness::aircraft_report::{report, AircraftArgs};
use vsdeha_tests::resources;

fn args(alpha: Vec<f64>) -> AircraftArgs {
    AircraftArgs {
        mach: 0.5,
        altitude: 1000.0,
        alpha,
    }
}

/// Every key the report promises is there, with a number.
#[test]
fn the_report_has_the_trim_and_every_derivative() {
    let r = report(&resources(), &args(vec![0.0, 4.0, 8.0])).unwrap();
    let num = |v: &serde_json::Value, path: &str| {
        let mut x = v;
        for k in path.split('.') {
            x = &x[k];
        }
        assert!(x.as_f64().is_some_and(f64::is_finite), "{path}: {x}");
    };
    num(&r, "trim.alpha_deg");
    num(&r, "trim.thrust_n");
    for s in ["LC", "RC", "LIE", "RIE", "LOE", "ROE", "RUD"] {
        num(&r, &format!("trim.surfaces_deg.{s}"));
    }
    let points = r["points"].as_array().unwrap();
    assert_eq!(points.len(), 3);
    for p in points {
        num(p, "alpha_deg");
        for k in ["CL", "CD", "Cm"] {
            num(p, &format!("static.{k}"));
        }
        for s in ["LOE", "LIE", "LC", "RUD"] {
            for k in ["CL", "Cm", "CY", "Cl", "Cn"] {
                num(p, &format!("per_deg.{s}.{k}"));
            }
        }
        for k in ["CY_beta", "Cl_beta", "Cn_beta"] {
            num(p, &format!("per_rad.{k}"));
        }
        for k in ["Cl_p", "Cl_r", "Cn_p", "Cn_r", "Cm_q"] {
            num(p, &format!("rates.{k}"));
        }
    }
}

/// The report gives ADMIRE's own numbers (admire-4.1-data.md §3, M 0.5 / 1000 m, α 2° and 6°:
/// CL 0.1049 / 0.3285, CD 0.0137 / 0.0327, Cm −0.0059 / 0.0107, to their four decimals); a
/// left surface rolls and yaws opposite to its right twin, and the roll damping is negative (a
/// stable roll mode).
#[test]
fn the_derivatives_are_the_models() {
    let r = report(&resources(), &args(vec![2.0, 6.0])).unwrap();
    let p = &r["points"];
    for (i, admire) in [[0.1049, 0.0137, -0.0059], [0.3285, 0.0327, 0.0107]]
        .iter()
        .enumerate()
    {
        for (k, want) in ["CL", "CD", "Cm"].iter().zip(admire) {
            let got = p[i]["static"][*k].as_f64().unwrap();
            assert!((got - want).abs() < 1e-4, "point {i} {k}: {got} vs {want}");
        }
    }
    for (l, r_) in [("LOE", "ROE"), ("LIE", "RIE"), ("LC", "RC")] {
        for k in ["Cl", "Cn"] {
            let a = p[0]["per_deg"][l][k].as_f64().unwrap();
            let b = p[0]["per_deg"][r_][k].as_f64().unwrap();
            assert!((a + b).abs() < 1e-12, "{l}/{r_} {k}: {a} {b}");
        }
    }
    assert!(p[0]["rates"]["Cl_p"].as_f64().unwrap() < 0.0);
    assert!(p[0]["rates"]["Cm_q"].as_f64().unwrap() < 0.0);
}

#[test]
fn a_bad_mach_is_refused() {
    let mut a = args(vec![0.0]);
    a.mach = 3.0;
    assert!(report(&resources(), &a).unwrap_err().contains("--mach"));
}
