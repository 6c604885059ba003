//! Flow laws through restrictions: value and derivative with respect to the pressure drop,
//! which the implicit network solve stamps into its Jacobian.

/// Flow through a restriction and its derivative with respect to the pressure drop.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Flow {
    /// m³/s, positive from the first port to the second
    pub q: f64,
    /// m³/(s·Pa)
    pub dq_ddp: f64,
}

impl Flow {
    pub const ZERO: Flow = Flow {
        q: 0.0,
        dq_ddp: 0.0,
    };
}

/// Pressure below which the turbulent orifice law is rounded into a laminar one, so that its
/// derivative stays finite at zero drop (0.01 bar: far below any drop that matters).
pub const LAMINAR_TRANSITION_PA: f64 = 1.0e3;

/// Turbulent orifice q = k·sign(Δp)·√|Δp| (eq. 5.10 with k = cd·A·√(2/ρ)), rounded near zero:
/// q = k·Δp / (Δp² + p_t²)^¼.
pub fn turbulent(k: f64, dp: f64) -> Flow {
    if k <= 0.0 {
        return Flow::ZERO;
    }
    let pt2 = LAMINAR_TRANSITION_PA * LAMINAR_TRANSITION_PA;
    let r2 = dp * dp + pt2;
    let r_quarter = r2.sqrt().sqrt();
    let q = k * dp / r_quarter;
    let dq_ddp = k / r_quarter * (1.0 - 0.5 * dp * dp / r2);
    Flow { q, dq_ddp }
}

/// Laminar restriction q = k·Δp (throttle, leakage; k in m⁵/(N·s)).
pub fn laminar(k: f64, dp: f64) -> Flow {
    Flow {
        q: k * dp,
        dq_ddp: k,
    }
}

/// An orifice of coefficient `k_orifice` in series with a laminar throttle `k_laminar`
/// (the brake return path of §6.2.1): Δp = (q/k_o)² + q/k_l solved for q.
pub fn orifice_then_throttle(k_orifice: f64, k_laminar: f64, dp: f64) -> Flow {
    if k_orifice <= 1e-18 || k_laminar <= 0.0 {
        return Flow::ZERO;
    }
    let s = dp.signum();
    let d = dp.abs();
    // a q² + b q − d = 0 with a = 1/k_o², b = 1/k_l
    let a = 1.0 / (k_orifice * k_orifice);
    let b = 1.0 / k_laminar;
    let root = (b * b + 4.0 * a * d).sqrt();
    let q = 2.0 * d / (b + root);
    // dq/dd = 1 / (2 a q + b) = 1 / √(b² + 4 a d)
    Flow {
        q: s * q,
        dq_ddp: 1.0 / root,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn turbulent_matches_square_root_law_away_from_zero() {
        // thesis §6.2: 20 L/min at 2 MPa for the manifold on/off valve; k = 2.36e-7
        let k = 20.0 * crate::LPM / 2.0e6_f64.sqrt();
        let f = turbulent(k, 2.0e6);
        assert!((f.q / (20.0 * crate::LPM) - 1.0).abs() < 1e-6);
        assert!((turbulent(k, -2.0e6).q + f.q).abs() < 1e-18);
    }

    #[test]
    fn derivatives_match_finite_differences() {
        for dp in [-3.0e6_f64, -500.0, 0.0, 10.0, 2.0e3, 4.0e5] {
            let h = 1e-3 * (1.0 + dp.abs() * 1e-4);
            let fd = (turbulent(3e-7, dp + h).q - turbulent(3e-7, dp - h).q) / (2.0 * h);
            assert!(
                (fd - turbulent(3e-7, dp).dq_ddp).abs() <= 1e-6 * fd.abs().max(1e-12),
                "dp {dp}"
            );
            let fd = (orifice_then_throttle(3e-7, 1e-10, dp + h).q
                - orifice_then_throttle(3e-7, 1e-10, dp - h).q)
                / (2.0 * h);
            assert!(
                (fd - orifice_then_throttle(3e-7, 1e-10, dp).dq_ddp).abs() <= 1e-5 * fd.abs(),
                "dp {dp}"
            );
        }
    }

    #[test]
    fn series_path_satisfies_both_laws() {
        let (ko, kl, dp) = (2.7e-7, 1.0e-10, 6.0e5);
        let q = orifice_then_throttle(ko, kl, dp).q;
        let drop = (q / ko).powi(2) + q / kl;
        assert!((drop - dp).abs() < 1e-6 * dp);
    }
}
