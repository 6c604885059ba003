//! Aircraft data file (`resources/aircraft/admire.toml`): every number with its unit in its name;
//! the aerodynamic tables in their own file (`admire-aero.toml`, [`crate::tables`]).

use crate::tables::AeroTables;
use serde::{Deserialize, Serialize};
use std::path::Path;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassData {
    pub mass_kg: f64,
    pub ixx_kg_m2: f64,
    pub iyy_kg_m2: f64,
    pub izz_kg_m2: f64,
    pub ixz_kg_m2: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    pub wing_area_m2: f64,
    pub span_m: f64,
    pub mean_chord_m: f64,
}

/// Surface limits and hinge-moment model Ch = ch0 + ch_alpha·α + ch_delta·δ; the hinge moment
/// opposing positive deflection is −Ch·q·S·c.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurfaceData {
    pub min_deg: f64,
    pub max_deg: f64,
    pub rate_limit_deg_s: f64,
    pub area_m2: f64,
    pub chord_m: f64,
    pub ch0: f64,
    pub ch_alpha_per_rad: f64,
    pub ch_delta_per_rad: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurfacesData {
    pub canard: SurfaceData,
    pub inner_elevon: SurfaceData,
    pub outer_elevon: SurfaceData,
    pub rudder: SurfaceData,
    pub leading_edge_flap: SurfaceData,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EngineData {
    pub max_thrust_n: f64,
    pub time_constant_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IdealActuatorData {
    /// first-order bandwidth, rad/s (ADMIRE: 20)
    pub bandwidth_rad_s: f64,
    /// computation delay in front, s (ADMIRE: 0.02)
    pub delay_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AircraftData {
    pub name: String,
    pub mass: MassData,
    pub geometry: Geometry,
    /// the aerodynamic tables' file, relative to this file
    pub aero_tables: String,
    /// the tables themselves, read from `aero_tables`
    #[serde(skip)]
    pub aero: AeroTables,
    pub surfaces: SurfacesData,
    pub engine: EngineData,
    pub ideal_actuator: IdealActuatorData,
}

/// A TOML file into `T`; a parse error names the file and the line.
fn read_toml<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    toml::from_str(&text).map_err(|e| {
        let line = e
            .span()
            .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1)
            .unwrap_or(0);
        format!("{}: line {line}: {}", path.display(), e.message())
    })
}

impl AircraftData {
    pub fn load(path: &Path) -> Result<Self, String> {
        let mut data: AircraftData = read_toml(path)?;
        let tables = path
            .parent()
            .unwrap_or(Path::new("."))
            .join(&data.aero_tables);
        data.aero = read_toml(&tables)?;
        data.aero
            .check()
            .map_err(|e| format!("{}: {e}", tables.display()))?;
        Ok(data)
    }

    pub fn surface(&self, s: crate::Surface) -> &SurfaceData {
        use crate::Surface::*;
        match s {
            LeftCanard | RightCanard => &self.surfaces.canard,
            LeftOuterElevon | RightOuterElevon => &self.surfaces.outer_elevon,
            LeftInnerElevon | RightInnerElevon => &self.surfaces.inner_elevon,
            Rudder => &self.surfaces.rudder,
            LeadingEdgeFlap => &self.surfaces.leading_edge_flap,
        }
    }
}
