//! A constant-chord plain flap on a trapezoidal wing: the arguments of the section and wing
//! methods derived from the geometry.

use super::*;
use serde::{Deserialize, Serialize};

/// A plain flap of constant chord along the trailing edge of a [`WingPlanform`], so its hinge
/// line is parallel to the trailing edge.
///
/// The trailing-edge angles and the hinge-line thickness default to the NACA 00xx thickness
/// form at the given t/c (tan ½φ′_TE ≈ 1.094 t/c, tan ½φ″_TE ≈ 1.126 t/c); give them to override.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlainFlapGeometry {
    /// c_f, streamwise chord aft of the hinge line
    pub chord_m: f64,
    /// spanwise stations y of the flap's ends, from the centreline
    pub inboard_station_m: f64,
    pub outboard_station_m: f64,
    /// airfoil t/c
    pub thickness_ratio: f64,
    /// tan ½φ′_TE (90–99 % chord); default from NACA 00xx
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub te_half_angle_tan_90_99: Option<f64>,
    /// tan ½φ″_TE (95–99 % chord); default from NACA 00xx
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub te_half_angle_tan_95_99: Option<f64>,
    /// airfoil thickness at the hinge line at the segment MAC; default from NACA 00xx
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hinge_thickness_m: Option<f64>,
    /// c_b, balance chord ahead of the hinge line; 0 = no balance
    pub balance_chord_m: f64,
    pub nose_shape: NoseShape,
    /// Λ_HL; must match the wing's trailing-edge sweep (within 0.1°) when given
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hinge_sweep_deg: Option<f64>,
}

/// NACA four-digit symmetric half-thickness (open trailing edge) at chord fraction x, as a
/// fraction of the chord.
pub fn naca00_half_thickness(thickness_ratio: f64, x: f64) -> f64 {
    5.0 * thickness_ratio
        * (0.2969 * x.sqrt() - 0.1260 * x - 0.3516 * x * x + 0.2843 * x.powi(3)
            - 0.1015 * x.powi(4))
}

/// (tan ½φ′_TE, tan ½φ″_TE) of a NACA 00xx section: upper-surface slopes 90–99 % and
/// 95–99 % chord (DATCOM's PHETE and PHETEP definitions).
pub fn naca00_te_half_angle_tans(thickness_ratio: f64) -> (f64, f64) {
    let y = |x| naca00_half_thickness(thickness_ratio, x);
    ((y(0.90) - y(0.99)) / 0.09, (y(0.95) - y(0.99)) / 0.04)
}

/// Wing-method results for a flap of [`PlainFlapGeometry`], with the arguments derived.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HingeDerivatives {
    /// C_hα, per rad of local angle of attack
    pub ch_alpha_per_rad: f64,
    /// C_hδ, per rad of flap deflection
    pub ch_delta_per_rad: f64,
    /// S_f = c_f·(y_o − y_i); H = −C_h·q·S_f·c_f
    pub reference_area_m2: f64,
    pub reference_chord_m: f64,
    /// E = c_f/c̄ at the flap segment's MAC
    pub flap_chord_ratio: f64,
    /// E′, normal to the quarter-chord line
    pub flap_chord_ratio_normal: f64,
    /// B of DATCOM 6.1.3.1 (0 = no balance)
    pub balance_ratio: f64,
    /// c_b/c_f normal to the quarter-chord line
    pub balance_chord_ratio_normal: f64,
    pub eta_inboard: f64,
    pub eta_outboard: f64,
    pub aspect_ratio: f64,
    pub quarter_chord_sweep_rad: f64,
    pub leading_edge_sweep_rad: f64,
    pub hinge_sweep_rad: f64,
    pub te_half_angle_tan_90_99: f64,
    pub te_half_angle_tan_95_99: f64,
    pub hinge_thickness_m: f64,
    pub log10_reynolds_mac: f64,
    /// section values (k_lα, c_hα(M), c_hδ(M), …)
    pub section: SectionDerivatives,
    /// wing values (B₂, K_α, K_δ, α_δ, ΔC_hα, ΔC_hδ, …)
    pub wing: WingDerivatives,
}

#[cfg(test)]
impl HingeDerivatives {
    /// H = −(C_hα·α + C_hδ·δ)·q·S_f·c_f, N·m, positive opposing a positive deflection (the
    /// aircraft's own is `aero::hinge_moments`).
    pub fn hinge_moment_n_m(
        &self,
        dynamic_pressure_pa: f64,
        alpha_rad: f64,
        delta_rad: f64,
    ) -> f64 {
        let ch = self.ch_alpha_per_rad * alpha_rad + self.ch_delta_per_rad * delta_rad;
        -ch * dynamic_pressure_pa * self.reference_area_m2 * self.reference_chord_m
    }
}

fn check_flap(wing: &WingPlanform, f: &PlainFlapGeometry) -> Result<(), String> {
    let s = wing.semispan_m();
    let (yi, yo) = (f.inboard_station_m, f.outboard_station_m);
    if !(yi >= 0.0 && yi < yo && yo <= s * (1.0 + 1e-9)) {
        return Err(format!(
            "flap stations {yi}..{yo} m: need 0 ≤ y_i < y_o ≤ b/2 = {s} m"
        ));
    }
    if !(f.chord_m > 0.0) || !(f.balance_chord_m >= 0.0) {
        let (c, b) = (f.chord_m, f.balance_chord_m);
        return Err(format!(
            "flap chord {c} m must be positive, balance chord {b} m not negative"
        ));
    }
    for y in [yi, yo.min(s)] {
        let c = wing.local_chord_m(y);
        if !(f.chord_m + f.balance_chord_m < c) {
            return Err(format!(
                "flap plus balance chord exceeds the wing chord {c} m at y {y} m"
            ));
        }
    }
    if !(f.thickness_ratio >= 0.0 && f.thickness_ratio <= 0.3) {
        return Err(format!(
            "thickness ratio {} outside [0, 0.3]",
            f.thickness_ratio
        ));
    }
    if let Some(t) = f.hinge_thickness_m {
        if !(t >= 0.0 && t.is_finite()) {
            return Err(format!("hinge thickness {t} m is negative or not finite"));
        }
    }
    Ok(())
}

/// Λ_HL: a constant-chord flap hinges parallel to the trailing edge; a given value must agree.
fn hinge_sweep_rad(wing: &WingPlanform, f: &PlainFlapGeometry) -> Result<f64, String> {
    let te = wing.trailing_edge_sweep_rad();
    match f.hinge_sweep_deg {
        None => Ok(te),
        Some(deg) if (deg.to_radians() - te).abs() <= HINGE_SWEEP_TOLERANCE_RAD => Ok(te),
        Some(deg) => Err(format!(
            "hinge sweep {deg}° differs from the trailing-edge sweep {:.3}° of the wing; a \
             constant-chord trailing-edge flap hinges parallel to the trailing edge",
            te.to_degrees()
        )),
    }
}

/// DATCOM 6.1.3 → 6.1.6 for a constant-chord plain flap on a trapezoidal wing.
///
/// Derived arguments: E = c_f/c̄ at the MAC of the flapped segment (as `liftfp.f`'s CFOCA);
/// η = y/(b/2); E′ and c_b/c_f turned normal to the quarter-chord line; B from c_b and the
/// hinge-line thickness; Λ_HL = trailing-edge sweep; K′ = 1 (linear, δ ≤ 10°).
///
/// C_h is based on twice the area-moment of the flap about its hinge line, which for a
/// constant-chord flap is S_f·c_f with S_f = c_f·(y_o − y_i): the hinge moment is
/// H = −C_h·q·S_f·c_f, positive when it opposes a positive (trailing-edge-down) deflection
/// (`aero::hinge_moments`). `reynolds_mac` is on the wing MAC
/// ([`reynolds_number_mac`]). Errors, never panics, for Mach outside [0, 1), non-finite or
/// out-of-domain geometry.
pub fn plain_flap_derivatives(
    charts: &DatcomCharts,
    wing: &WingPlanform,
    flap: &PlainFlapGeometry,
    mach: f64,
    reynolds_mac: f64,
) -> Result<HingeDerivatives, String> {
    if !(0.0..1.0).contains(&mach) {
        return Err(format!("Mach {mach} outside the subsonic method's [0, 1)"));
    }
    if !(reynolds_mac > 0.0 && reynolds_mac.is_finite()) {
        return Err(format!(
            "Reynolds number {reynolds_mac} is not positive and finite"
        ));
    }
    wing.check()?;
    check_flap(wing, flap)?;
    let s = wing.semispan_m();
    let (yi, yo) = (flap.inboard_station_m, flap.outboard_station_m.min(s));
    let segment_chord = segment_mac_m(wing.local_chord_m(yi), wing.local_chord_m(yo));
    let e = flap.chord_m / segment_chord;
    let tc = flap.thickness_ratio;
    let (naca_90, naca_95) = naca00_te_half_angle_tans(tc);
    let tan_90 = flap.te_half_angle_tan_90_99.unwrap_or(naca_90);
    let tan_95 = flap.te_half_angle_tan_95_99.unwrap_or(naca_95);
    let t_hl = flap
        .hinge_thickness_m
        .unwrap_or(2.0 * naca00_half_thickness(tc, 1.0 - e) * segment_chord);
    let balance = balance_ratio(flap.balance_chord_m, t_hl, flap.chord_m);

    let (lc4, lle) = (
        wing.quarter_chord_sweep_rad(),
        wing.leading_edge_sweep_rad(),
    );
    let lhl = hinge_sweep_rad(wing, flap)?;
    let te = wing.trailing_edge_sweep_rad();
    let e_normal = flap_chord_ratio_normal(e, lc4, lle, lhl);
    // Constant balance chord: its leading edge is parallel to the hinge line.
    let cb_normal = balance_chord_ratio_normal(flap.balance_chord_m / flap.chord_m, lc4, te, lhl);
    let log_re = reynolds_mac.log10();

    let section = section_derivatives(
        charts,
        &SectionInputs {
            thickness_ratio: tc,
            flap_chord_ratio: e,
            te_half_angle_tan_90_99: tan_90,
            te_half_angle_tan_95_99: tan_95,
            balance_ratio: balance,
            nose_shape: flap.nose_shape,
            log10_reynolds_mac: log_re,
            mach,
        },
    )?;
    let wing_inputs = WingInputs {
        aspect_ratio: wing.aspect_ratio(),
        quarter_chord_sweep_rad: lc4,
        hinge_sweep_rad: lhl,
        flap_chord_ratio_normal: e_normal,
        balance_chord_ratio_normal: cb_normal,
        eta_inboard: yi / s,
        eta_outboard: yo / s,
        section_lift_slope_per_rad: None,
        flap_lift_factor: 1.0,
    };
    let w = wing_derivatives(charts, &section, &wing_inputs)?;
    Ok(HingeDerivatives {
        ch_alpha_per_rad: w.ch_alpha_per_rad,
        ch_delta_per_rad: w.ch_delta_per_rad,
        reference_area_m2: flap.chord_m * (yo - yi),
        reference_chord_m: flap.chord_m,
        flap_chord_ratio: e,
        flap_chord_ratio_normal: e_normal,
        balance_ratio: balance,
        balance_chord_ratio_normal: cb_normal,
        eta_inboard: wing_inputs.eta_inboard,
        eta_outboard: wing_inputs.eta_outboard,
        aspect_ratio: wing_inputs.aspect_ratio,
        quarter_chord_sweep_rad: lc4,
        leading_edge_sweep_rad: lle,
        hinge_sweep_rad: lhl,
        te_half_angle_tan_90_99: tan_90,
        te_half_angle_tan_95_99: tan_95,
        hinge_thickness_m: t_hl,
        log10_reynolds_mac: log_re,
        section,
        wing: w,
    })
}

/// Reynolds number on the wing MAC, ρ·V·c̄/μ, with μ from Sutherland's law (ISA constants).
pub fn reynolds_number_mac(
    density_kg_m3: f64,
    airspeed_m_s: f64,
    temperature_k: f64,
    mac_m: f64,
) -> f64 {
    let mu = SUTHERLAND_C1 * temperature_k.powf(1.5) / (temperature_k + SUTHERLAND_S_K);
    density_kg_m3 * airspeed_m_s * mac_m / mu
}
