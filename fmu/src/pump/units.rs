//! The units file: gear-unit curves by name (`resources/pumps/units.toml`).

use super::UnitCurve;
use crate::data_file::read_toml;
use crate::ModelError;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Unit curves file: `[units.<name>]` tables of [`UnitCurve`] coefficients.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UnitsFile {
    pub units: std::collections::BTreeMap<String, UnitCurve>,
}

/// The unit curves named `names` in the units file `file` (relative to `resources`), in order;
/// a missing name is an error naming the file.
pub fn load_unit_curves(
    resources: &Path,
    file: &str,
    names: &[String],
) -> Result<Vec<UnitCurve>, ModelError> {
    let path = resources.join(file);
    let units: UnitsFile = read_toml(&path)?;
    names
        .iter()
        .map(|name| {
            units.units.get(name).cloned().ok_or_else(|| {
                ModelError::parse(&path, format!("no unit named '{name}' (config pump.units)"))
            })
        })
        .collect()
}
