//! `vsdeha aircraft`: the trim at (M, H) and, at each α asked, the coefficients and the
//! stability and control derivatives the aircraft model gives (`aircraft::derivatives`), as
//! JSON — so that the model can be held against ADMIRE's data without reading code.

use aircraft::derivatives::{point, Point};
use aircraft::scenario::RollTurn;
use aircraft::trim::trim;
use aircraft::{AircraftData, Surface};
use clap::Args;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;

#[derive(Args, Clone, Debug)]
pub struct AircraftArgs {
    /// Mach number of the trim
    #[arg(long, default_value_t = 0.5)]
    pub mach: f64,
    /// altitude of the trim, m
    #[arg(long, default_value_t = 1000.0)]
    pub altitude: f64,
    /// angles of attack for the coefficients, deg (comma separated)
    #[arg(long, value_delimiter = ',', default_value = "0,2,4,6,8,10,12")]
    pub alpha: Vec<f64>,
}

#[derive(Serialize)]
struct TrimReport {
    mach: f64,
    altitude_m: f64,
    airspeed_m_s: f64,
    alpha_deg: f64,
    thrust_n: f64,
    throttle: f64,
    surfaces_deg: BTreeMap<String, f64>,
}

/// A surface's hinge-moment slopes at the trim's Mach number, and for a DATCOM surface the
/// method's intermediate values.
#[derive(Serialize)]
struct HingeReport {
    method: &'static str,
    ch_alpha_per_rad: f64,
    ch_delta_per_rad: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    datcom: Option<aircraft::hinge::HingeDerivatives>,
}

#[derive(Serialize)]
struct Report {
    aircraft: String,
    trim: TrimReport,
    /// per surface type, at the trim's Mach number and 1000 m ISA's Reynolds number
    hinge: BTreeMap<String, HingeReport>,
    points: Vec<Point>,
}

fn hinge_report(data: &AircraftData, mach: f64) -> Result<BTreeMap<String, HingeReport>, String> {
    let mut out = BTreeMap::new();
    // the LE flap never moves (ADMIRE's FCS holds it at 0)
    for (name, surface) in data
        .surfaces
        .named()
        .into_iter()
        .filter(|(n, _)| *n != "leading_edge_flap")
    {
        let (ch_alpha_per_rad, ch_delta_per_rad) = surface.hinge_slopes_at(mach);
        let datcom = match &surface.plain_flap {
            Some(flap) => {
                Some(flap.derivatives(&data.charts, &data.wing_planform, surface.chord_m, mach)?)
            }
            None => None,
        };
        let method = if datcom.is_some() {
            "USAF DATCOM 6.1.3/6.1.6 plain flap"
        } else {
            "constants of the data file"
        };
        out.insert(
            name.to_string(),
            HingeReport {
                method,
                ch_alpha_per_rad,
                ch_delta_per_rad,
                datcom,
            },
        );
    }
    Ok(out)
}

pub fn run(resources: &Path, a: AircraftArgs) -> Result<(), String> {
    let report = report(resources, &a)?;
    println!("{report:#}");
    Ok(())
}

/// The report `run` prints, as JSON.
pub fn report(resources: &Path, a: &AircraftArgs) -> Result<serde_json::Value, String> {
    let scenario = RollTurn::load(&resources.join("scenarios/roll-turn.toml"))?;
    let path = resources.join(&scenario.aircraft);
    let data = AircraftData::load(&path)?;
    let (lo, hi) = data.aero.mach_range();
    if !(a.mach >= lo && a.mach <= hi) {
        return Err(format!(
            "--mach {}: the aerodynamic tables cover Mach {lo}–{hi}",
            a.mach
        ));
    }
    let (lo, hi) = data.aero.alpha_range_deg();
    if let Some(bad) = a.alpha.iter().find(|x| !(**x >= lo && **x <= hi)) {
        return Err(format!(
            "--alpha {bad}: the aerodynamic tables cover α {lo}…{hi}°"
        ));
    }
    let t = trim(&data, a.mach, a.altitude)?;
    let surfaces_deg = Surface::ALL
        .iter()
        .filter(|&&s| s != Surface::LeadingEdgeFlap)
        .map(|&s| (s.code().to_string(), t.surfaces.get(s).to_degrees()))
        .collect();
    let report = Report {
        aircraft: scenario.aircraft.clone(),
        trim: TrimReport {
            mach: a.mach,
            altitude_m: a.altitude,
            airspeed_m_s: t.airspeed_m_s,
            alpha_deg: t.alpha_rad.to_degrees(),
            thrust_n: t.throttle * data.engine.max_thrust_n,
            throttle: t.throttle,
            surfaces_deg,
        },
        hinge: hinge_report(&data, a.mach)?,
        points: a
            .alpha
            .iter()
            .map(|deg| point(&data, a.mach, deg.to_radians()))
            .collect(),
    };
    serde_json::to_value(&report).map_err(|e| e.to_string())
}
