//! DATCOM 6.1.6.1/6.1.6.2: the wing (3-D) hinge-moment slopes.

use super::*;
use serde::{Deserialize, Serialize};

/// Arguments of the wing (3-D) method.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WingInputs {
    /// A, geometric (hinge.f uses A, not βA)
    pub aspect_ratio: f64,
    /// Λ_c/4
    pub quarter_chord_sweep_rad: f64,
    /// Λ_HL
    pub hinge_sweep_rad: f64,
    /// E′, flap chord ratio normal to the quarter-chord line ([`flap_chord_ratio_normal`])
    pub flap_chord_ratio_normal: f64,
    /// c_b/c_f normal to the quarter-chord line ([`balance_chord_ratio_normal`]); 0 = none
    pub balance_chord_ratio_normal: f64,
    /// η_i, η_o: ends of the control as fractions of b/2
    pub eta_inboard: f64,
    pub eta_outboard: f64,
    /// section c_lα(M) to use instead of the section method's (DATCOM's CLASEC input)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub section_lift_slope_per_rad: Option<f64>,
    /// K′ of Fig 6.1.1.1-40 on the flap lift; 1 for deflections up to 10°
    pub flap_lift_factor: f64,
}

/// Wing (3-D) results, per rad; C_h based on twice the area-moment of the flap about its hinge.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WingDerivatives {
    /// A·cos Λ/(A + 2 cos Λ), lifting-line factor on c_hα
    pub lifting_line_factor: f64,
    /// 2 cos Λ/(A + 2 cos Λ), induced-angle factor in C_hδ
    pub induced_factor: f64,
    /// section c_lα used in ΔC_hα and α_δ
    pub section_lift_slope_per_rad: f64,
    /// B₂, Fig 6.1.6.1-19c
    pub b2: f64,
    /// K_α = [K_i(1 − η_i) − K_o(1 − η_o)]/(η_o − η_i), Fig 6.1.6.1-19b
    pub k_alpha: f64,
    /// K_δ, the same from Fig 6.1.6.2-15b
    pub k_delta: f64,
    /// Fig 6.1.6.1-19a value
    pub ch_alpha_increment_factor: f64,
    /// ΔC_hα, lifting-surface correction
    pub delta_ch_alpha_per_rad: f64,
    /// flap lift effectiveness Δc_l/δ = K′·k_lδ·(c_lδ)_theory
    pub flap_lift_per_rad: f64,
    /// α_δ = −(Δc_l/δ)/c_lα
    pub alpha_delta: f64,
    /// Fig 6.1.6.2-15a value
    pub ch_delta_increment_factor: f64,
    /// ΔC_hδ, lifting-surface correction
    pub delta_ch_delta_per_rad: f64,
    pub ch_alpha_per_rad: f64,
    pub ch_delta_per_rad: f64,
    pub clamped_lookups: Vec<String>,
}

fn check_wing_inputs(w: &WingInputs) -> Result<(), String> {
    let right = std::f64::consts::FRAC_PI_2;
    if !(w.aspect_ratio > 0.0 && w.aspect_ratio.is_finite()) {
        return Err(format!(
            "aspect ratio {} is not positive and finite",
            w.aspect_ratio
        ));
    }
    for (name, v) in [
        ("quarter-chord sweep", w.quarter_chord_sweep_rad),
        ("hinge sweep", w.hinge_sweep_rad),
    ] {
        if !(v.abs() < right) {
            return Err(format!("{name} {v} rad is not within ±90°"));
        }
    }
    if !(w.flap_chord_ratio_normal > 0.0 && w.flap_chord_ratio_normal < 1.0) {
        let e = w.flap_chord_ratio_normal;
        return Err(format!("normal flap chord ratio {e} outside (0, 1)"));
    }
    if !(w.balance_chord_ratio_normal >= 0.0 && w.balance_chord_ratio_normal.is_finite()) {
        let b = w.balance_chord_ratio_normal;
        return Err(format!(
            "normal balance chord ratio {b} is negative or not finite"
        ));
    }
    let (ei, eo) = (w.eta_inboard, w.eta_outboard);
    if !(ei >= 0.0 && eo <= 1.0 && ei < eo) {
        return Err(format!(
            "span stations η {ei}..{eo}: need 0 ≤ η_i < η_o ≤ 1"
        ));
    }
    if let Some(cla) = w.section_lift_slope_per_rad {
        if !(cla > 0.0 && cla.is_finite()) {
            return Err(format!(
                "section lift slope {cla} /rad is not positive and finite"
            ));
        }
    }
    if !(w.flap_lift_factor > 0.0 && w.flap_lift_factor <= 1.0) {
        return Err(format!("K′ = {} outside (0, 1]", w.flap_lift_factor));
    }
    Ok(())
}

/// Span factor of a control between η_i and η_o: K = [K_i(1 − η_i) − K_o(1 − η_o)]/(η_o − η_i)
/// (DATCOM 6.1.6.1 and 6.1.6.2; the charts give K for a control from η to the tip).
fn span_factor(chart: &Chart1, ei: f64, eo: f64, clamps: &mut Vec<String>) -> Result<f64, String> {
    let (ki, ko) = (chart.at(ei, clamps)?, chart.at(eo, clamps)?);
    Ok((ki * (1.0 - ei) - ko * (1.0 - eo)) / (eo - ei))
}

/// DATCOM 6.1.6.1 and 6.1.6.2 (as `hinge.f` codes them): the section slopes corrected by
/// lifting-line theory for aspect ratio and sweep, plus the lifting-surface increments ΔC_hα
/// and ΔC_hδ. Compressibility enters only through the section values.
///
/// * C_hα = A cos Λ/(A + 2 cos Λ)·c_hα(M) + ΔC_hα, ΔC_hα = \[19a\](A)·c_lα·B₂·K_α·cos Λ
/// * C_hδ = cos Λ cos Λ_HL·[c_hδ(M) + α_δ·c_hα(M)·2 cos Λ/(A + 2 cos Λ)] + ΔC_hδ,
///   ΔC_hδ = \[15a\](E′, A)·(Δc_l/δ)·B₂·K_δ·cos Λ cos Λ_HL
pub fn wing_derivatives(
    charts: &DatcomCharts,
    section: &SectionDerivatives,
    w: &WingInputs,
) -> Result<WingDerivatives, String> {
    check_wing_inputs(w)?;
    let mut clamps = Vec::new();
    let (a, en) = (w.aspect_ratio, w.flap_chord_ratio_normal);
    let (ei, eo) = (w.eta_inboard, w.eta_outboard);
    let cl = w.quarter_chord_sweep_rad.cos();
    let ch = w.hinge_sweep_rad.cos();
    let cla = w
        .section_lift_slope_per_rad
        .unwrap_or(section.cl_alpha_per_rad);
    let b2 = charts
        .wing_b2
        .at(w.balance_chord_ratio_normal, en, &mut clamps)?;
    let k_alpha = span_factor(&charts.wing_k_alpha, ei, eo, &mut clamps)?;
    let k_delta = span_factor(&charts.wing_k_delta, ei, eo, &mut clamps)?;
    let f19a = charts.wing_ch_alpha_increment.at(a, &mut clamps)?;
    let f15a = charts.wing_ch_delta_increment.at(en, a, &mut clamps)?;

    let lifting_line = a * cl / (a + 2.0 * cl);
    let induced = 2.0 * cl / (a + 2.0 * cl);
    let d_cha = f19a * cla * b2 * k_alpha * cl;
    let cha = lifting_line * section.ch_alpha_per_rad + d_cha;
    let dcl = section.cl_delta_per_rad * w.flap_lift_factor;
    let alpha_delta = -dcl / cla;
    let d_chd = f15a * dcl * b2 * k_delta * cl * ch;
    let chd =
        cl * ch * (section.ch_delta_per_rad + alpha_delta * section.ch_alpha_per_rad * induced)
            + d_chd;
    if !(cha.is_finite() && chd.is_finite()) {
        return Err(format!("non-finite result C_hα {cha}, C_hδ {chd}"));
    }
    Ok(WingDerivatives {
        lifting_line_factor: lifting_line,
        induced_factor: induced,
        section_lift_slope_per_rad: cla,
        b2,
        k_alpha,
        k_delta,
        ch_alpha_increment_factor: f19a,
        delta_ch_alpha_per_rad: d_cha,
        flap_lift_per_rad: dcl,
        alpha_delta,
        ch_delta_increment_factor: f15a,
        delta_ch_delta_per_rad: d_chd,
        ch_alpha_per_rad: cha,
        ch_delta_per_rad: chd,
        clamped_lookups: clamps,
    })
}

/// DATCOM 6.1.6: the streamwise chord ratio E turned normal to the quarter-chord line,
/// E′ = E·[cos Λ_HL/cos(Λ − Λ_HL)]·[cos(Λ − Λ_LE)/cos Λ_LE] (`hinge.f` CFOCAP).
pub fn flap_chord_ratio_normal(
    flap_chord_ratio: f64,
    quarter_chord_sweep_rad: f64,
    leading_edge_sweep_rad: f64,
    hinge_sweep_rad: f64,
) -> f64 {
    let (l, le, hl) = (
        quarter_chord_sweep_rad,
        leading_edge_sweep_rad,
        hinge_sweep_rad,
    );
    flap_chord_ratio * hl.cos() / (l - hl).cos() * (l - le).cos() / le.cos()
}

/// The same correction for c_b/c_f (`hinge.f` CBOCF): factor
/// (cos Λ + tan Λ_TE sin Λ)/(cos Λ + tan Λ_BL sin Λ), with Λ_BL the sweep of the balance's
/// leading edge. It is 1 when the balance edge is parallel to the trailing edge.
pub fn balance_chord_ratio_normal(
    balance_chord_ratio: f64,
    quarter_chord_sweep_rad: f64,
    trailing_edge_sweep_rad: f64,
    balance_edge_sweep_rad: f64,
) -> f64 {
    let (s, c) = quarter_chord_sweep_rad.sin_cos();
    balance_chord_ratio * (c + trailing_edge_sweep_rad.tan() * s)
        / (c + balance_edge_sweep_rad.tan() * s)
}
