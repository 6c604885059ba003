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
pub(crate) fn bracket(breakpoints: &[f64], x: f64) -> (usize, f64) {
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

fn ends(breakpoints: &[f64]) -> (f64, f64) {
    (
        breakpoints.first().copied().unwrap_or(f64::NAN),
        breakpoints.last().copied().unwrap_or(f64::NAN),
    )
}

fn lerp(a: f64, b: f64, w: f64) -> f64 {
    a + (b - a) * w
}

/// A coefficient over (Mach, α): rows Mach, columns α.
#[derive(Debug, Clone, PartialEq, Deserialize)]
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

    fn check(&self, name: &str, unit: &str, grid: (usize, usize)) -> Result<(), String> {
        check_unit(name, &self.unit, unit)?;
        check_block(name, &self.values, grid.0, "Mach numbers", grid.1)
    }
}

/// The unit the code reads a table in; a table in any other is refused, not converted.
fn check_unit(name: &str, given: &str, expected: &str) -> Result<(), String> {
    if given != expected {
        return Err(format!(
            "{name}: unit \"{given}\", but the model reads it as \"{expected}\""
        ));
    }
    Ok(())
}

/// `rows` holds one row of `n_alpha` finite values for each of `n_rows` `what`.
fn check_block(
    name: &str,
    rows: &[Vec<f64>],
    n_rows: usize,
    what: &str,
    n_alpha: usize,
) -> Result<(), String> {
    if rows.len() != n_rows {
        return Err(format!("{name}: {} rows for {n_rows} {what}", rows.len()));
    }
    for (i, r) in rows.iter().enumerate() {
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

/// What a 3-D table's deflection axis is: an increment over a signed deflection, or over the
/// size of an antisymmetric one (the sign applied by the caller), which must start at 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DeflectionAxis {
    Signed,
    Magnitude,
}

/// An increment over (Mach, deflection, α) as its file gives it: `values[mach][deflection][alpha]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct Table3File {
    unit: String,
    source: String,
    deflection_deg: Vec<f64>,
    values: Vec<Vec<Vec<f64>>>,
}

/// An increment over (Mach, deflection, α): `values[mach][deflection][alpha]`, looked up from a
/// copy in one block (a look-up then reads one array, not three levels of them: the tables
/// took a third of a flight with ADMIRE's own actuators).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(from = "Table3File")]
pub struct Table3 {
    unit: String,
    source: String,
    deflection_deg: Vec<f64>,
    /// as the file gives them, for `check`'s messages (private, so `block` cannot fall behind)
    values: Vec<Vec<Vec<f64>>>,
    /// `values` row after row, when every row has `row_len` values (else empty: `check` refuses)
    block: Vec<f64>,
    row_len: usize,
}

impl From<Table3File> for Table3 {
    fn from(f: Table3File) -> Self {
        let row_len = f.values.first().and_then(|m| m.first()).map_or(0, Vec::len);
        let rectangular = f
            .values
            .iter()
            .all(|m| m.len() == f.deflection_deg.len() && m.iter().all(|r| r.len() == row_len));
        let block = if rectangular {
            f.values.iter().flatten().flatten().copied().collect()
        } else {
            Vec::new()
        };
        Table3 {
            unit: f.unit,
            source: f.source,
            deflection_deg: f.deflection_deg,
            values: f.values,
            block,
            row_len,
        }
    }
}

/// Where a deflection falls on a table's deflection axis: found once for the tables of a group,
/// which share their axis (`AeroTables::check`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct DeflectionPoint {
    index: usize,
    weight: f64,
}

impl Table3 {
    pub fn at(&self, g: &GridPoint, deflection_rad: f64) -> f64 {
        self.at_point(g, &self.point(deflection_rad))
    }

    /// Where `deflection_rad` falls on this table's deflection axis.
    pub(crate) fn point(&self, deflection_rad: f64) -> DeflectionPoint {
        let (index, weight) = bracket(&self.deflection_deg, deflection_rad.to_degrees());
        DeflectionPoint { index, weight }
    }

    /// The increment at `g` and a deflection point found on this table's axis (or on one equal
    /// to it).
    pub(crate) fn at_point(&self, g: &GridPoint, d: &DeflectionPoint) -> f64 {
        let (k, wd) = (d.index, d.weight);
        let rows = self.deflection_deg.len();
        debug_assert!(k + 1 < rows && g.alpha_index + 1 < self.row_len);
        let plane = |i: usize| {
            let at_deflection = |j: usize| {
                let start = (i * rows + j) * self.row_len + g.alpha_index;
                let r = &self.block[start..start + 2];
                lerp(r[0], r[1], g.alpha_weight)
            };
            lerp(at_deflection(k), at_deflection(k + 1), wd)
        };
        lerp(plane(g.mach_index), plane(g.mach_index + 1), g.mach_weight)
    }

    /// One block of rows per Mach number, one row per deflection; an increment vanishes at
    /// zero deflection, and a magnitude axis starts there.
    fn check(
        &self,
        name: &str,
        unit: &str,
        axis: DeflectionAxis,
        grid: (usize, usize),
    ) -> Result<(), String> {
        check_unit(name, &self.unit, unit)?;
        let d = &self.deflection_deg;
        check_breakpoints(&format!("{name}.deflection_deg"), d)?;
        if axis == DeflectionAxis::Magnitude && d[0] != 0.0 {
            return Err(format!(
                "{name}.deflection_deg: an antisymmetric deflection's size starts at 0, not {}",
                d[0]
            ));
        }
        let zero = d.iter().position(|&x| x == 0.0).ok_or_else(|| {
            format!("{name}.deflection_deg: has no 0, where the increment vanishes")
        })?;
        if self.values.len() != grid.0 {
            return Err(format!(
                "{name}: {} Mach blocks for {} Mach numbers",
                self.values.len(),
                grid.0
            ));
        }
        for (m, block) in self.values.iter().enumerate() {
            let block_name = format!("{name}, Mach block {}", m + 1);
            check_block(&block_name, block, d.len(), "deflections", grid.1)?;
            if block[zero].iter().any(|v| v.abs() > 1e-12) {
                return Err(format!(
                    "{block_name}: the increment at 0° deflection is not 0"
                ));
            }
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
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Longitudinal {
    pub normal: Table2,
    pub axial: Table2,
    pub pitch: Table2,
}

/// Side force, rolling and yawing moment per rad of one argument: β, the rudder, the canards'
/// antisymmetric deflection.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LateralPerRad {
    pub side_per_rad: Table2,
    pub roll_per_rad: Table2,
    pub yaw_per_rad: Table2,
}

/// Lateral coefficients per unit non-dimensional rate (p·b/2V or r·b/2V).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LateralRate {
    pub side: Table2,
    pub roll: Table2,
    pub yaw: Table2,
}

/// Normal force and pitching moment per unit q·c̄/2V or α̇·c̄/2V.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LongitudinalRate {
    pub normal: Table2,
    pub pitch: Table2,
}

/// Increments of a pair deflected together, over the pair's common deflection.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Symmetric {
    pub normal: Table3,
    pub axial: Table3,
    pub pitch: Table3,
}

/// Increments of a pair deflected in opposition (left +δ, right −δ), over δ ≥ 0; the odd ones
/// change sign with δ, the axial force does not. The couplings are linear in δ.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Antisymmetric {
    pub roll: Table3,
    pub side: Table3,
    pub yaw: Table3,
    pub axial: Table3,
    /// how the pair's antisymmetric slope changes with the pair's symmetric deflection (ADMIRE's
    /// `crmda`, `cymda`, `ccda` terms), per rad of (δl − δr)/2, over (δl + δr)/2
    pub roll_coupling_per_rad: Table3,
    pub side_coupling_per_rad: Table3,
    pub yaw_coupling_per_rad: Table3,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElevonPair {
    pub symmetric: Symmetric,
    pub antisymmetric: Antisymmetric,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Canard {
    pub symmetric: Symmetric,
    /// linear in ADMIRE: per rad of (δ_left − δ_right)/2
    pub antisymmetric: LateralPerRad,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroTables {
    pub alpha_deg: Vec<f64>,
    pub mach: Vec<f64>,
    #[serde(rename = "static")]
    pub zero_deflection: Longitudinal,
    pub sideslip: LateralPerRad,
    pub roll_rate: LateralRate,
    pub yaw_rate: LateralRate,
    pub pitch_rate: LongitudinalRate,
    pub alpha_rate: LongitudinalRate,
    pub inner_elevon: ElevonPair,
    pub outer_elevon: ElevonPair,
    pub canard: Canard,
    pub rudder: LateralPerRad,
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

    /// The Mach numbers the tables cover; beyond them the lookups hold the end values.
    pub fn mach_range(&self) -> (f64, f64) {
        ends(&self.mach)
    }

    /// The angles of attack the tables cover, deg.
    pub fn alpha_range_deg(&self) -> (f64, f64) {
        ends(&self.alpha_deg)
    }

    /// Every table has one value per grid point and the unit the model reads it in; every
    /// increment vanishes at zero deflection.
    pub fn check(&self) -> Result<(), String> {
        check_breakpoints("alpha_deg", &self.alpha_deg)?;
        check_breakpoints("mach", &self.mach)?;
        let grid = (self.mach.len(), self.alpha_deg.len());
        const PER_HALF: &str = "1/rad of (left - right)/2";
        let z = &self.zero_deflection;
        let mut two: Vec<(String, &str, &Table2)> = vec![
            ("static.normal".into(), "-", &z.normal),
            ("static.axial".into(), "-", &z.axial),
            ("static.pitch".into(), "-", &z.pitch),
        ];
        for (name, r) in [
            ("pitch_rate", &self.pitch_rate),
            ("alpha_rate", &self.alpha_rate),
        ] {
            two.push((format!("{name}.normal"), "per unit rate", &r.normal));
            two.push((format!("{name}.pitch"), "per unit rate", &r.pitch));
        }
        for (name, r) in [("roll_rate", &self.roll_rate), ("yaw_rate", &self.yaw_rate)] {
            two.push((format!("{name}.side"), "per unit rate", &r.side));
            two.push((format!("{name}.roll"), "per unit rate", &r.roll));
            two.push((format!("{name}.yaw"), "per unit rate", &r.yaw));
        }
        for (name, unit, l) in [
            ("sideslip", "1/rad", &self.sideslip),
            ("rudder", "1/rad", &self.rudder),
            ("canard.antisymmetric", PER_HALF, &self.canard.antisymmetric),
        ] {
            two.push((format!("{name}.side_per_rad"), unit, &l.side_per_rad));
            two.push((format!("{name}.roll_per_rad"), unit, &l.roll_per_rad));
            two.push((format!("{name}.yaw_per_rad"), unit, &l.yaw_per_rad));
        }
        for (name, unit, t) in two {
            t.check(&name, unit, grid)?;
        }
        use DeflectionAxis::{Magnitude, Signed};
        let mut three: Vec<(String, &str, DeflectionAxis, &Table3)> = Vec::new();
        // the tables of a group over one argument share its axis: it is located once for them
        let mut groups: Vec<(String, Vec<(&str, &Table3)>)> = Vec::new();
        for (name, s) in [
            ("inner_elevon.symmetric", &self.inner_elevon.symmetric),
            ("outer_elevon.symmetric", &self.outer_elevon.symmetric),
            ("canard.symmetric", &self.canard.symmetric),
        ] {
            let group = [
                ("normal", &s.normal),
                ("axial", &s.axial),
                ("pitch", &s.pitch),
            ];
            for (field, t) in group {
                three.push((format!("{name}.{field}"), "-", Signed, t));
            }
            groups.push((name.to_string(), group.to_vec()));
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
            let odd = [
                ("roll", &p.roll),
                ("side", &p.side),
                ("yaw", &p.yaw),
                ("axial", &p.axial),
            ];
            for (field, t) in odd {
                three.push((format!("{name}.{field}"), "-", Magnitude, t));
            }
            let couplings = [
                ("roll_coupling_per_rad", &p.roll_coupling_per_rad),
                ("side_coupling_per_rad", &p.side_coupling_per_rad),
                ("yaw_coupling_per_rad", &p.yaw_coupling_per_rad),
            ];
            for (field, t) in couplings {
                three.push((format!("{name}.{field}"), PER_HALF, Signed, t));
            }
            groups.push((name.to_string(), odd.to_vec()));
            groups.push((name.to_string(), couplings.to_vec()));
        }
        for (name, unit, axis, t) in three {
            t.check(&name, unit, axis, grid)?;
        }
        for (name, group) in groups {
            let (first, axis) = (group[0].0, &group[0].1.deflection_deg);
            if let Some((field, _)) = group.iter().find(|(_, t)| &t.deflection_deg != axis) {
                return Err(format!(
                    "{name}.{field}.deflection_deg: differs from {name}.{first}'s, which the \
                     look-ups share"
                ));
            }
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

    fn shipped() -> AeroTables {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../resources/aircraft/admire-aero.toml");
        let t: AeroTables = crate::toml_file::read(&path).unwrap();
        t.check().unwrap();
        t
    }

    /// The look-up from the one block is the look-up through the file's nested rows, to the
    /// bit, over the grid, between its points and beyond its ends.
    #[test]
    fn a_look_up_from_the_block_is_the_nested_rows_look_up() {
        let t = shipped();
        let table = &t.outer_elevon.symmetric.pitch;
        let nested = |g: &GridPoint, deflection_rad: f64| {
            let (k, wd) = bracket(&table.deflection_deg, deflection_rad.to_degrees());
            let plane = |i: usize| {
                let at_deflection = |j: usize| {
                    let r = &table.values[i][j];
                    lerp(r[g.alpha_index], r[g.alpha_index + 1], g.alpha_weight)
                };
                lerp(at_deflection(k), at_deflection(k + 1), wd)
            };
            lerp(plane(g.mach_index), plane(g.mach_index + 1), g.mach_weight)
        };
        for mach in [0.0, 0.22, 0.5, 0.77, 1.1, 3.0] {
            for alpha_deg in [-20.0, -3.3, 0.0, 7.9, 21.0, 40.0, 120.0] {
                let g = t.point(mach, f64::to_radians(alpha_deg));
                for d_deg in [-40.0, -30.0, -12.5, 0.0, 3.3, 29.9, 30.0, 45.0] {
                    let d = f64::to_radians(d_deg);
                    assert_eq!(
                        table.at(&g, d).to_bits(),
                        nested(&g, d).to_bits(),
                        "Mach {mach}, α {alpha_deg}°, δ {d_deg}°"
                    );
                }
            }
        }
    }

    /// The tables of a group over one argument share their axis, which the look-ups locate once
    /// for them: one that differs is refused, by name.
    #[test]
    fn a_group_whose_axes_differ_is_refused() {
        let mut t = shipped();
        t.outer_elevon.symmetric.pitch.deflection_deg[1] = -26.0;
        let e = t.check().unwrap_err();
        assert!(
            e.contains("outer_elevon.symmetric.pitch.deflection_deg: differs from outer_elevon.symmetric.normal's"),
            "{e}"
        );
        let mut t = shipped();
        t.inner_elevon
            .antisymmetric
            .yaw_coupling_per_rad
            .deflection_deg[0] = -31.0;
        let e = t.check().unwrap_err();
        assert!(
            e.contains("inner_elevon.antisymmetric.yaw_coupling_per_rad"),
            "{e}"
        );
    }
}
