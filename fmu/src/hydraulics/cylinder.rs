//! Hydraulic cylinder (§5.3.1): equation of motion 5.8 and chamber continuity 5.9.
//!
//! The bench's four-chamber cylinder (Table 6.9) is used with chambers joined in pairs
//! (A with C pushing the rod out, B with D pulling it in, Figure 5.2), so both it and the
//! aircraft's plain symmetric cylinder (Figure 5.1) are a two-sided piston whose sides carry
//! the summed areas.

#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize, serde::Serialize)]
pub struct CylinderParams {
    /// area pressurised to extend the rod (A + C on the bench), m²
    pub area_extend_m2: f64,
    /// area pressurised to retract the rod (B + D on the bench), m²
    pub area_retract_m2: f64,
    pub stroke_m: f64,
    /// moved mass M_T, kg
    pub mass_kg: f64,
    /// dead volume of each side (lines, manifold), m³
    pub dead_volume_m3: f64,
    /// laminar leakage between the two sides, m⁵/(N·s)
    pub leakage_m5_ns: f64,
    /// stiffness of the end stops, N/m
    pub end_stop_stiffness_n_m: f64,
}

impl CylinderParams {
    /// Table 6.9 areas joined in pairs: extend A + C, retract B + D.
    pub fn bench_joined_pairs() -> Self {
        CylinderParams {
            area_extend_m2: 1.571e-3 + 7.07e-4,
            area_retract_m2: 1.119e-3 + 1.347e-3,
            stroke_m: 0.2,
            mass_kg: 27.0,
            dead_volume_m3: 1.0e-4,
            leakage_m5_ns: 0.0,
            end_stop_stiffness_n_m: 1.0e8,
        }
    }

    /// Volume of the extend side at rod position x, m³.
    pub fn volume_extend(&self, x: f64) -> f64 {
        self.dead_volume_m3 + self.area_extend_m2 * x.clamp(0.0, self.stroke_m)
    }

    /// Volume of the retract side at rod position x, m³.
    pub fn volume_retract(&self, x: f64) -> f64 {
        self.dead_volume_m3 + self.area_retract_m2 * (self.stroke_m - x).clamp(0.0, self.stroke_m)
    }

    /// End-stop force pushing the rod back into its stroke, and its gradient dF/dx.
    pub fn end_stop(&self, x: f64) -> (f64, f64) {
        let k = self.end_stop_stiffness_n_m;
        if x < 0.0 {
            (-k * x, -k)
        } else if x > self.stroke_m {
            (-k * (x - self.stroke_m), -k)
        } else {
            (0.0, 0.0)
        }
    }
}
