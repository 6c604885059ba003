//! DATCOM 6.1.3.1/6.1.3.2: the section (2-D) hinge-moment slopes.

use super::*;
use serde::{Deserialize, Serialize};

/// Leading-edge shape of a nose balance (Figs 6.1.3.1-12a and 6.1.3.2-13a/b/c).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum NoseShape {
    Sharp,
    Elliptic,
    Round,
}

/// Arguments of the section (2-D) method, all streamwise.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionInputs {
    /// airfoil t/c
    pub thickness_ratio: f64,
    /// E = c_f/c
    pub flap_chord_ratio: f64,
    /// tan ½φ′_TE, upper-surface slope between 90 % and 99 % chord (DATCOM `PHETE`)
    pub te_half_angle_tan_90_99: f64,
    /// tan ½φ″_TE, between 95 % and 99 % chord (DATCOM `PHETEP`)
    pub te_half_angle_tan_95_99: f64,
    /// B = √[(c_b/c_f)² − (t_hl/2c_f)²]; 0 = no nose balance
    pub balance_ratio: f64,
    pub nose_shape: NoseShape,
    /// log10 of the Reynolds number on the wing MAC (as `hinge.f`)
    pub log10_reynolds_mac: f64,
    pub mach: f64,
}

/// Section (2-D) results, per rad, C_h = H/(q·c_f²) per unit span.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SectionDerivatives {
    /// β = √(1 − M²)
    pub beta: f64,
    /// (c_lα)_theory
    pub cl_alpha_theory_per_rad: f64,
    /// k_lα = c_lα/(c_lα)_theory, Fig 4.1.1.2-8a
    pub k_cl_alpha: f64,
    /// c_lα(M) = (1.05/β)·k_lα·(c_lα)_theory, DATCOM 4.1.1.2
    pub cl_alpha_per_rad: f64,
    /// (c_hα)_theory
    pub ch_alpha_theory_per_rad: f64,
    /// c_hα/(c_hα)_theory
    pub ch_alpha_ratio: f64,
    /// c′_hα = ratio·theory
    pub ch_alpha_prime_per_rad: f64,
    /// c″_hα = c′_hα + 2(c_lα)_th(1 − k_lα)(tan ½φ″_TE − t/c)
    pub ch_alpha_te_per_rad: f64,
    /// F_α, Fig 6.1.3.1-12a (1 without balance)
    pub balance_factor_alpha: f64,
    /// c_hα(M) = c″_hα·F_α/β
    pub ch_alpha_per_rad: f64,
    /// (c_hδ)_theory
    pub ch_delta_theory_per_rad: f64,
    /// c_hδ/(c_hδ)_theory
    pub ch_delta_ratio: f64,
    /// c′_hδ
    pub ch_delta_prime_per_rad: f64,
    /// (c_lδ)_theory, Fig 6.1.1.1-39a
    pub cl_delta_theory_per_rad: f64,
    /// k_lδ = c_lδ/(c_lδ)_theory, Fig 6.1.1.1-39b
    pub k_cl_delta: f64,
    /// c″_hδ = c′_hδ + 2(c_lδ)_th(1 − k_lδ)(tan ½φ″_TE − t/c)
    pub ch_delta_te_per_rad: f64,
    /// F_δ, Fig 6.1.3.2-13 (1 without balance)
    pub balance_factor_delta: f64,
    /// c_hδ(M) = c″_hδ·F_δ/β
    pub ch_delta_per_rad: f64,
    /// flap lift effectiveness Δc_l/δ = k_lδ·(c_lδ)_theory (incompressible, as `liftfp.f`)
    pub cl_delta_per_rad: f64,
    /// chart lookups that fell outside the breakpoints and were held at the edge
    pub clamped_lookups: Vec<String>,
}

fn check_section_inputs(s: &SectionInputs) -> Result<(), String> {
    if !(s.mach >= 0.0 && s.mach < 1.0) {
        return Err(format!(
            "Mach {} outside the subsonic method's [0, 1)",
            s.mach
        ));
    }
    if !(s.thickness_ratio >= 0.0 && s.thickness_ratio <= 0.3) {
        return Err(format!(
            "thickness ratio {} outside [0, 0.3]",
            s.thickness_ratio
        ));
    }
    if !(s.flap_chord_ratio > 0.0 && s.flap_chord_ratio < 1.0) {
        return Err(format!(
            "flap chord ratio {} outside (0, 1)",
            s.flap_chord_ratio
        ));
    }
    for (name, v) in [
        ("tan ½φ′_TE", s.te_half_angle_tan_90_99),
        ("tan ½φ″_TE", s.te_half_angle_tan_95_99),
    ] {
        if !(0.0..1.0).contains(&v) {
            return Err(format!("{name} = {v} outside [0, 1)"));
        }
    }
    if !(s.balance_ratio >= 0.0 && s.balance_ratio < 1.0) {
        return Err(format!("balance ratio {} outside [0, 1)", s.balance_ratio));
    }
    if !s.log10_reynolds_mac.is_finite() {
        return Err("log10 Reynolds number is not finite".to_string());
    }
    Ok(())
}

/// DATCOM 6.1.3.1 and 6.1.3.2: section c_hα and c_hδ from the thin-airfoil charts, corrected
/// for the real lift slope (boundary layer, trailing-edge angle), the nose balance and, by
/// Prandtl-Glauert, Mach number.
pub fn section_derivatives(
    charts: &DatcomCharts,
    s: &SectionInputs,
) -> Result<SectionDerivatives, String> {
    check_section_inputs(s)?;
    let mut clamps = Vec::new();
    let (tc, e) = (s.thickness_ratio, s.flap_chord_ratio);
    let beta = (1.0 - s.mach * s.mach).sqrt();
    let fit = &charts.section_lift_slope_theory;
    let cla_th = fit.intercept + fit.slope * tc;
    let k_cla =
        charts
            .lift_slope_ratio
            .at(s.log10_reynolds_mac, s.te_half_angle_tan_90_99, &mut clamps)?;
    // The trailing-edge-angle correction uses the 95–99 % slope against t/c (hinge.f, PHETEP).
    let te_term = s.te_half_angle_tan_95_99 - tc;

    let cha_th = charts.ch_alpha_theory.at(tc, e, &mut clamps)?;
    let cha_ratio = charts.ch_alpha_ratio.at(k_cla, e, &mut clamps)?;
    let cha1 = cha_ratio * cha_th;
    let cha2 = cha1 + 2.0 * cla_th * (1.0 - k_cla) * te_term;

    let chd_th = charts.ch_delta_theory.at(tc, e, &mut clamps)?;
    let chd_ratio = charts.ch_delta_ratio.at(k_cla, e, &mut clamps)?;
    let chd1 = chd_ratio * chd_th;
    let cld_th = charts.flap_lift_theory.at(tc, e, &mut clamps)?;
    let k_cld = charts.flap_lift_ratio.at(k_cla, e, &mut clamps)?;
    let chd2 = chd1 + 2.0 * cld_th * (1.0 - k_cld) * te_term;

    let (fa, fd) = balance_factors(charts, s, &mut clamps)?;
    Ok(SectionDerivatives {
        beta,
        cl_alpha_theory_per_rad: cla_th,
        k_cl_alpha: k_cla,
        cl_alpha_per_rad: SECTION_LIFT_SLOPE_FACTOR / beta * k_cla * cla_th,
        ch_alpha_theory_per_rad: cha_th,
        ch_alpha_ratio: cha_ratio,
        ch_alpha_prime_per_rad: cha1,
        ch_alpha_te_per_rad: cha2,
        balance_factor_alpha: fa,
        ch_alpha_per_rad: cha2 * fa / beta,
        ch_delta_theory_per_rad: chd_th,
        ch_delta_ratio: chd_ratio,
        ch_delta_prime_per_rad: chd1,
        cl_delta_theory_per_rad: cld_th,
        k_cl_delta: k_cld,
        ch_delta_te_per_rad: chd2,
        balance_factor_delta: fd,
        ch_delta_per_rad: chd2 * fd / beta,
        cl_delta_per_rad: k_cld * cld_th,
        clamped_lookups: clamps,
    })
}

/// (F_α, F_δ) of Figs 6.1.3.1-12a and 6.1.3.2-13a/b/c; both 1 without a balance, which also
/// keeps the t/c rows (0.09 and 0.15) of 13b/c from being looked up needlessly.
fn balance_factors(
    charts: &DatcomCharts,
    s: &SectionInputs,
    clamps: &mut Vec<String>,
) -> Result<(f64, f64), String> {
    let b = s.balance_ratio;
    if !(b > 0.0) {
        return Ok((1.0, 1.0));
    }
    let (a, d) = (&charts.balance_alpha, &charts.balance_delta);
    let tc = s.thickness_ratio;
    Ok(match s.nose_shape {
        NoseShape::Sharp => (a.sharp.at(b, clamps)?, d.sharp.at(b, clamps)?),
        NoseShape::Elliptic => (a.elliptic.at(b, clamps)?, d.elliptic.at(tc, b, clamps)?),
        NoseShape::Round => (a.round.at(b, clamps)?, d.round.at(tc, b, clamps)?),
    })
}

/// DATCOM 6.1.3.1 balance parameter B = √[(c_b/c_f)² − (t_hl/(2c_f))²]; 0 when the balance is
/// no longer than the nose radius allows (the root is imaginary), as `hinge.f` then drops it.
pub fn balance_ratio(balance_chord_m: f64, hinge_thickness_m: f64, flap_chord_m: f64) -> f64 {
    let arg = (balance_chord_m / flap_chord_m).powi(2)
        - (hinge_thickness_m / (2.0 * flap_chord_m)).powi(2);
    if arg > 0.0 {
        arg.sqrt()
    } else {
        0.0
    }
}
