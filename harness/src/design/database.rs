//! The pump database of the design method (thesis Ch. 4, Phase 2 Step 1): one TOML file a
//! unit, `resources/pumps/database/<set>/<name>.toml`, holding its displacement, its flow and
//! torque curves (eq. 4.9–4.10, coefficients per pressure, linear in pressure between them,
//! eq. 4.11) and where the numbers come from.

use serde::{Deserialize, Serialize};
use std::path::Path;
use vsdeha::data_file::read_toml;
use vsdeha::pump::UnitCurve;
use vsdeha::ModelError;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DatabaseUnit {
    pub name: String,
    /// where the curve comes from (datasheet, reconstruction, loss model)
    pub source: String,
    pub curve: UnitCurve,
}

/// Every unit of a database directory, smallest displacement first (ties by name).
pub fn load_dir(dir: &Path) -> Result<Vec<DatabaseUnit>, ModelError> {
    let entries = std::fs::read_dir(dir).map_err(|source| ModelError::Io {
        path: dir.to_owned(),
        source,
    })?;
    let mut paths: Vec<_> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    paths.sort();
    let mut units = Vec::new();
    for path in paths {
        let unit: DatabaseUnit = read_toml(&path)?;
        if !(unit.curve.displacement_m3_rev > 0.0) {
            return Err(ModelError::parse(
                &path,
                "curve.displacement_m3_rev must be > 0",
            ));
        }
        units.push(unit);
    }
    if units.is_empty() {
        return Err(ModelError::parse(
            dir,
            "no unit files (*.toml) in the database",
        ));
    }
    units.sort_by(|a, b| {
        a.curve
            .displacement_m3_rev
            .total_cmp(&b.curve.displacement_m3_rev)
            .then_with(|| a.name.cmp(&b.name))
    });
    Ok(units)
}

/// The database unit nearest to `displacement_m3_rev` by ratio: the patterns of Phase 1 are
/// ratios, so 2.94 cm³/rev is nearer 4 than 2 (×1.36 against ×1.47).
pub fn nearest(units: &[DatabaseUnit], displacement_m3_rev: f64) -> &DatabaseUnit {
    units
        .iter()
        .min_by(|a, b| {
            let r = |u: &DatabaseUnit| {
                (u.curve.displacement_m3_rev / displacement_m3_rev)
                    .ln()
                    .abs()
            };
            r(a).total_cmp(&r(b))
        })
        .expect("a loaded database is never empty")
}

/// Writes one unit file with a comment header.
pub fn write_unit(dir: &Path, unit: &DatabaseUnit, header: &str) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let text = toml::to_string(unit).map_err(std::io::Error::other)?;
    std::fs::write(
        dir.join(format!("{}.toml", unit.name)),
        format!("{header}{text}"),
    )
}
