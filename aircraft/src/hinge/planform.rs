//! The wing as one straight-tapered trapezoid: its chords, sweeps and aspect ratio, what the
//! wing method reads.

use serde::{Deserialize, Serialize};

/// A straight-tapered (single trapezoid) wing, both halves.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WingPlanform {
    pub span_m: f64,
    pub root_chord_m: f64,
    pub tip_chord_m: f64,
    pub leading_edge_sweep_deg: f64,
}

impl WingPlanform {
    /// The trapezoid with a given area, span, mean aerodynamic chord and trailing-edge sweep:
    /// c_r + c_t = 2S/b and MAC = ⅔(c_r² + c_r c_t + c_t²)/(c_r + c_t).
    pub fn from_area_span_mac(
        area_m2: f64,
        span_m: f64,
        mac_m: f64,
        trailing_edge_sweep_deg: f64,
    ) -> Result<Self, String> {
        if !(area_m2 > 0.0 && span_m > 0.0 && mac_m > 0.0 && trailing_edge_sweep_deg.abs() < 90.0) {
            return Err(format!(
                "planform S {area_m2} m², b {span_m} m, MAC {mac_m} m, TE sweep \
                 {trailing_edge_sweep_deg}°: need positive, finite values and |sweep| < 90°"
            ));
        }
        let sum = 2.0 * area_m2 / span_m;
        let product = sum * sum - 1.5 * mac_m * sum;
        let disc = sum * sum - 4.0 * product;
        if !(product >= 0.0 && disc >= 0.0) {
            return Err(format!(
                "no trapezoid has S {area_m2} m², b {span_m} m and MAC {mac_m} m \
                 (MAC must lie between S/b and 4S/(3b))"
            ));
        }
        let root = 0.5 * (sum + disc.sqrt());
        let tip = sum - root;
        let tan_le = trailing_edge_sweep_deg.to_radians().tan() + (root - tip) / (0.5 * span_m);
        let wing = Self {
            span_m,
            root_chord_m: root,
            tip_chord_m: tip,
            leading_edge_sweep_deg: tan_le.atan().to_degrees(),
        };
        wing.check()?;
        Ok(wing)
    }

    pub fn check(&self) -> Result<(), String> {
        if !(self.span_m > 0.0 && self.span_m.is_finite()) {
            return Err(format!(
                "wing span {} m is not positive and finite",
                self.span_m
            ));
        }
        if !(self.root_chord_m > 0.0 && self.root_chord_m.is_finite()) {
            return Err(format!(
                "root chord {} m is not positive and finite",
                self.root_chord_m
            ));
        }
        if !(self.tip_chord_m >= 0.0 && self.tip_chord_m.is_finite()) {
            return Err(format!(
                "tip chord {} m is negative or not finite",
                self.tip_chord_m
            ));
        }
        if !(self.leading_edge_sweep_deg.abs() < 90.0) {
            let s = self.leading_edge_sweep_deg;
            return Err(format!("leading-edge sweep {s}° is not within ±90°"));
        }
        let te = self.trailing_edge_sweep_rad();
        if !(te.abs() < std::f64::consts::FRAC_PI_2) {
            return Err(format!("trailing-edge sweep {} rad is not within ±90°", te));
        }
        Ok(())
    }

    pub fn semispan_m(&self) -> f64 {
        0.5 * self.span_m
    }

    pub fn area_m2(&self) -> f64 {
        0.5 * (self.root_chord_m + self.tip_chord_m) * self.span_m
    }

    /// A = b²/S
    pub fn aspect_ratio(&self) -> f64 {
        self.span_m * self.span_m / self.area_m2()
    }

    /// Streamwise chord at spanwise station y (0 at the centreline), m.
    pub fn local_chord_m(&self, y_m: f64) -> f64 {
        self.root_chord_m - (self.root_chord_m - self.tip_chord_m) * y_m.abs() / self.semispan_m()
    }

    /// Mean aerodynamic chord, ⅔c_r(1 + λ + λ²)/(1 + λ).
    pub fn mean_chord_m(&self) -> f64 {
        segment_mac_m(self.root_chord_m, self.tip_chord_m)
    }

    pub fn leading_edge_sweep_rad(&self) -> f64 {
        self.leading_edge_sweep_deg.to_radians()
    }

    /// Sweep of the line at chord fraction x: tan Λ_x = tan Λ_LE − x·(c_r − c_t)/(b/2).
    pub fn sweep_at_chord_fraction_rad(&self, x: f64) -> f64 {
        let taper_slope = (self.root_chord_m - self.tip_chord_m) / self.semispan_m();
        (self.leading_edge_sweep_rad().tan() - x * taper_slope).atan()
    }

    pub fn quarter_chord_sweep_rad(&self) -> f64 {
        self.sweep_at_chord_fraction_rad(0.25)
    }

    pub fn trailing_edge_sweep_rad(&self) -> f64 {
        self.sweep_at_chord_fraction_rad(1.0)
    }
}

/// MAC of a straight-tapered segment with end chords c₁ and c₂.
pub(super) fn segment_mac_m(c1: f64, c2: f64) -> f64 {
    2.0 / 3.0 * (c1 * c1 + c1 * c2 + c2 * c2) / (c1 + c2)
}
