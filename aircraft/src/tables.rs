//! The aerodynamic tables (`resources/aircraft/admire-aero.toml`): ADMIRE 4.1's data on a
//! Mach × α grid, some with a deflection as a third argument. Lookups are multilinear and clamp
//! at the ends, as ADMIRE's own interpolation does (admire-4.1-data.md §1.1).

use serde::Deserialize;

/// Where a (Mach, α) point falls in the grid: the lower indices and the weights of the upper
/// neighbours. Found once per evaluation, shared by every table.
#[derive(Debug, Clone, Copy)]
pub struct GridPoint {
    mach_index: usize,
    mach_weight: f64,
    alpha_index: usize,
    alpha_weight: f64,
}

/// Lower index and weight of `x` in the increasing `breakpoints`, clamped to the ends.
fn bracket(breakpoints: &[f64], x: f64) -> (usize, f64) {
    let n = breakpoints.len();
    if n < 2 || !(x > breakpoints[0]) {
        return (0, 0.0);
    }
    if x >= breakpoints[n - 1] {
        return (n - 2, 1.0);
    }
    let i = breakpoints.partition_point(|&b| b <= x) - 1;
    (
        i,
        (x - breakpoints[i]) / (breakpoints[i + 1] - breakpoints[i]),
    )
}

fn lerp(a: f64, b: f64, w: f64) -> f64 {
    a + (b - a) * w
}

/// A coefficient over (Mach, α): rows Mach, columns α.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table2 {
    pub unit: String,
    pub source: String,
    pub values: Vec<Vec<f64>>,
}

impl Table2 {
    pub fn at(&self, g: &GridPoint) -> f64 {
        let row = |i: usize| {
            let r = &self.values[i];
            lerp(r[g.alpha_index], r[g.alpha_index + 1], g.alpha_weight)
        };
        lerp(row(g.mach_index), row(g.mach_index + 1), g.mach_weight)
    }

    fn check(&self, name: &str, n_mach: usize, n_alpha: usize) -> Result<(), String> {
        if self.values.len() != n_mach {
            return Err(format!(
                "{name}: {} Mach rows for {n_mach} Mach numbers",
                self.values.len()
            ));
        }
        for (i, r) in self.values.iter().enumerate() {
            if r.len() != n_alpha {
                return Err(format!(
                    "{name}: row {} has {} values for {n_alpha} angles of attack",
                    i + 1,
                    r.len()
                ));
            }
            if let Some(v) = r.iter().find(|v| !v.is_finite()) {
                return Err(format!("{name}: row {}: {v} is not a number", i + 1));
            }
        }
        Ok(())
    }
}

/// An increment over (Mach, deflection, α): `values[mach][deflection][alpha]`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table3 {
    pub unit: String,
    pub source: String,
    pub deflection_deg: Vec<f64>,
    pub values: Vec<Vec<Vec<f64>>>,
}

impl Table3 {
    pub fn at(&self, g: &GridPoint, deflection_rad: f64) -> f64 {
        let (k, wd) = bracket(&self.deflection_deg, deflection_rad.to_degrees());
        let plane = |i: usize| {
            let at_deflection = |j: usize| {
                let r = &self.values[i][j];
                lerp(r[g.alpha_index], r[g.alpha_index + 1], g.alpha_weight)
            };
            lerp(at_deflection(k), at_deflection(k + 1), wd)
        };
        lerp(plane(g.mach_index), plane(g.mach_index + 1), g.mach_weight)
    }

    fn check(&self, name: &str, n_mach: usize, n_alpha: usize) -> Result<(), String> {
        check_breakpoints(&format!("{name}.deflection_deg"), &self.deflection_deg)?;
        if self.values.len() != n_mach {
            return Err(format!(
                "{name}: {} Mach blocks for {n_mach} Mach numbers",
                self.values.len()
            ));
        }
        for block in &self.values {
            let rows = Table2 {
                unit: String::new(),
                source: String::new(),
                values: block.clone(),
            };
            if block.len() != self.deflection_deg.len() {
                return Err(format!(
                    "{name}: a Mach block has {} rows for {} deflections",
                    block.len(),
                    self.deflection_deg.len()
                ));
            }
            rows.check(name, block.len(), n_alpha)?;
        }
        Ok(())
    }
}

fn check_breakpoints(name: &str, b: &[f64]) -> Result<(), String> {
    if b.len() < 2 || b.windows(2).any(|w| !(w[1] > w[0])) || b.iter().any(|x| !x.is_finite()) {
        return Err(format!(
            "{name}: needs at least two increasing breakpoints, got {b:?}"
        ));
    }
    Ok(())
}

/// Zero-deflection coefficients: normal force (up), axial force (aft), pitching moment.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Longitudinal {
    pub normal: Table2,
    pub axial: Table2,
    pub pitch: Table2,
}

/// Side force, rolling and yawing moment per rad of one argument: β, the rudder, the canards'
/// antisymmetric deflection.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sideslip {
    pub side_per_rad: Table2,
    pub roll_per_rad: Table2,
    pub yaw_per_rad: Table2,
}

/// Lateral coefficients per unit non-dimensional rate (p·b/2V or r·b/2V).
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LateralRate {
    pub side: Table2,
    pub roll: Table2,
    pub yaw: Table2,
}

/// Normal force and pitching moment per unit q·c̄/2V or α̇·c̄/2V.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LongitudinalRate {
    pub normal: Table2,
    pub pitch: Table2,
}

/// Increments of a pair deflected together, over the pair's common deflection.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Symmetric {
    pub normal: Table3,
    pub axial: Table3,
    pub pitch: Table3,
}

/// Increments of a pair deflected in opposition (left +δ, right −δ), over δ ≥ 0; the odd ones
/// change sign with δ, the axial force does not.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Antisymmetric {
    pub roll: Table3,
    pub side: Table3,
    pub yaw: Table3,
    pub axial: Table3,
}

#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElevonPair {
    pub symmetric: Symmetric,
    pub antisymmetric: Antisymmetric,
}

#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Canard {
    pub symmetric: Symmetric,
    /// linear in ADMIRE: per rad of (δ_left − δ_right)/2
    pub antisymmetric: Sideslip,
}

#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroTables {
    pub alpha_deg: Vec<f64>,
    pub mach: Vec<f64>,
    #[serde(rename = "static")]
    pub zero_deflection: Longitudinal,
    pub sideslip: Sideslip,
    pub roll_rate: LateralRate,
    pub yaw_rate: LateralRate,
    pub pitch_rate: LongitudinalRate,
    pub alpha_rate: LongitudinalRate,
    pub inner_elevon: ElevonPair,
    pub outer_elevon: ElevonPair,
    pub canard: Canard,
    pub rudder: Sideslip,
}

impl AeroTables {
    pub fn point(&self, mach: f64, alpha_rad: f64) -> GridPoint {
        let (mach_index, mach_weight) = bracket(&self.mach, mach);
        let (alpha_index, alpha_weight) = bracket(&self.alpha_deg, alpha_rad.to_degrees());
        GridPoint {
            mach_index,
            mach_weight,
            alpha_index,
            alpha_weight,
        }
    }

    /// Every table has one value per grid point.
    pub fn check(&self) -> Result<(), String> {
        check_breakpoints("alpha_deg", &self.alpha_deg)?;
        check_breakpoints("mach", &self.mach)?;
        let (m, a) = (self.mach.len(), self.alpha_deg.len());
        let z = &self.zero_deflection;
        let mut two: Vec<(String, &Table2)> = [
            ("static.normal", &z.normal),
            ("static.axial", &z.axial),
            ("static.pitch", &z.pitch),
            ("pitch_rate.normal", &self.pitch_rate.normal),
            ("pitch_rate.pitch", &self.pitch_rate.pitch),
            ("alpha_rate.normal", &self.alpha_rate.normal),
            ("alpha_rate.pitch", &self.alpha_rate.pitch),
        ]
        .into_iter()
        .map(|(n, t)| (n.to_string(), t))
        .collect();
        let ca = &self.canard.antisymmetric;
        for (name, s) in [
            ("sideslip", &self.sideslip),
            ("rudder", &self.rudder),
            ("canard.antisymmetric", ca),
        ] {
            two.push((format!("{name}.side_per_rad"), &s.side_per_rad));
            two.push((format!("{name}.roll_per_rad"), &s.roll_per_rad));
            two.push((format!("{name}.yaw_per_rad"), &s.yaw_per_rad));
        }
        for (name, r) in [("roll_rate", &self.roll_rate), ("yaw_rate", &self.yaw_rate)] {
            two.push((format!("{name}.side"), &r.side));
            two.push((format!("{name}.roll"), &r.roll));
            two.push((format!("{name}.yaw"), &r.yaw));
        }
        for (name, t) in two {
            t.check(&name, m, a)?;
        }
        let mut three: Vec<(&str, &Table3)> = Vec::new();
        for (name, s) in [
            ("inner_elevon.symmetric", &self.inner_elevon.symmetric),
            ("outer_elevon.symmetric", &self.outer_elevon.symmetric),
            ("canard.symmetric", &self.canard.symmetric),
        ] {
            three.extend([(name, &s.normal), (name, &s.axial), (name, &s.pitch)]);
        }
        for (name, p) in [
            (
                "inner_elevon.antisymmetric",
                &self.inner_elevon.antisymmetric,
            ),
            (
                "outer_elevon.antisymmetric",
                &self.outer_elevon.antisymmetric,
            ),
        ] {
            three.extend([
                (name, &p.roll),
                (name, &p.side),
                (name, &p.yaw),
                (name, &p.axial),
            ]);
        }
        for (name, t) in three {
            t.check(name, m, a)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bracket_clamps_and_interpolates() {
        let b = [0.0, 1.0, 3.0];
        assert_eq!(bracket(&b, -1.0), (0, 0.0));
        assert_eq!(bracket(&b, 0.5), (0, 0.5));
        assert_eq!(bracket(&b, 2.0), (1, 0.5));
        assert_eq!(bracket(&b, 5.0), (1, 1.0));
        assert_eq!(bracket(&b, f64::NAN), (0, 0.0));
    }
}
