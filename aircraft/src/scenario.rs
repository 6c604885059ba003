//! Roll-turn scenario files (`resources/scenarios/roll-turn.toml`).

use serde::{Deserialize, Serialize};
use std::path::Path;

/// [[t_s, value], …], linear between points, a repeated time is a step.
pub type TimeTable = Vec<[f64; 2]>;

pub fn table_value(table: &[[f64; 2]], t: f64) -> f64 {
    if table.is_empty() {
        return 0.0;
    }
    if t < table[0][0] {
        return table[0][1];
    }
    let i = table.partition_point(|p| p[0] <= t);
    if i >= table.len() {
        return table[table.len() - 1][1];
    }
    let (a, b) = (table[i - 1], table[i]);
    if b[0] <= a[0] {
        b[1]
    } else {
        a[1] + (b[1] - a[1]) * (t - a[0]) / (b[0] - a[0])
    }
}

/// The pilot: the lateral stick as a time table of roll-rate command (ADMIRE's stick gives a
/// wind-axis roll rate, 80 N ≙ 180°/s), or else a bank-angle schedule flown with the stick at
/// a gain — one or the other, never both, so that every key of the file is flown; and, when
/// asked, a pull that holds the altitude in the turn.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pilot {
    /// lateral stick as roll-rate command, deg/s
    #[serde(default)]
    pub roll_rate_deg_s: TimeTable,
    /// bank angle the pilot flies to, deg (instead of roll_rate_deg_s)
    #[serde(default)]
    pub bank_deg: TimeTable,
    /// roll-rate command per degree of bank error, 1/s (with bank_deg only)
    #[serde(default)]
    pub bank_gain_per_s: Option<f64>,
    /// longitudinal stick as pitch-rate command, deg/s, added to the altitude hold's pull
    /// (a pitch doublet, say)
    #[serde(default)]
    pub pitch_rate_deg_s: TimeTable,
    /// full lateral stick: ADMIRE's 80 N ≙ 180°/s; the pilot uses up to this, deg/s
    pub max_roll_rate_deg_s: f64,
    pub hold_altitude: bool,
    /// altitude error to climb-rate command, 1/s, and climb-rate error to vertical acceleration, 1/s
    #[serde(default = "default_altitude_gain")]
    pub altitude_gain_per_s: f64,
    #[serde(default = "default_climb_gain")]
    pub climb_rate_gain_per_s: f64,
}

impl Pilot {
    /// The stick is flown from `roll_rate_deg_s` or from `bank_deg` with `bank_gain_per_s`,
    /// never both; on a mistake, the key to name (None: the `[pilot]` table as a whole) and
    /// what is wrong with it.
    pub fn check(&self) -> Result<(), (Option<&'static str>, String)> {
        match (
            self.roll_rate_deg_s.is_empty(),
            self.bank_deg.is_empty(),
            self.bank_gain_per_s,
        ) {
            (false, true, None) | (true, false, Some(_)) => Ok(()),
            (false, _, _) => {
                let key = if self.bank_deg.is_empty() {
                    "bank_gain_per_s"
                } else {
                    "bank_deg"
                };
                Err((
                    Some(key),
                    format!(
                        "field 'pilot.{key}' is not read when the stick is flown from pilot.roll_rate_deg_s: give one or the other"
                    ),
                ))
            }
            (true, true, _) => Err((
                None,
                "[pilot] needs roll_rate_deg_s (the stick) or bank_deg with bank_gain_per_s"
                    .to_string(),
            )),
            (true, false, None) => Err((
                Some("bank_deg"),
                "field 'pilot.bank_deg' needs pilot.bank_gain_per_s".to_string(),
            )),
        }
    }
}

fn default_altitude_gain() -> f64 {
    0.3
}

fn default_climb_gain() -> f64 {
    2.0
}

/// The surface command event the response figures are taken on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Event {
    /// surface code, e.g. "LOE"
    pub surface: String,
    pub t_start_s: f64,
    pub t_end_s: f64,
}

/// A manoeuvre of the flight, the window its motion energy is booked in.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manoeuvre {
    pub name: String,
    pub t_start_s: f64,
    pub t_end_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollTurn {
    #[serde(default)]
    pub description: String,
    /// aircraft data, relative to resources/
    pub aircraft: String,
    pub mach: f64,
    pub altitude_m: f64,
    pub duration_s: f64,
    /// co-simulation step, s
    pub step_s: f64,
    /// output sampling, s
    pub output_interval_s: f64,
    /// canard deflection per symmetric elevon deflection (opposite sign)
    pub canard_ratio: f64,
    pub pilot: Pilot,
    pub event: Event,
    /// the manoeuvres, in time order and apart (none: the whole flight is one)
    #[serde(default, rename = "manoeuvre")]
    pub manoeuvres: Vec<Manoeuvre>,
    /// Dryden turbulence (none: calm air)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub turbulence: Option<crate::turbulence::TurbulenceConfig>,
}

impl RollTurn {
    pub fn load(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let s: RollTurn = crate::toml_file::parse(&text, &path.display().to_string())?;
        let bad = |f: &str, v: f64| {
            Err(format!(
                "{}: field '{f}' = {v} is not allowed",
                path.display()
            ))
        };
        if !(s.step_s > 0.0 && s.step_s <= 0.01) {
            return bad("step_s", s.step_s);
        }
        if !(s.duration_s > 0.0) {
            return bad("duration_s", s.duration_s);
        }
        if !(s.mach > 0.05 && s.mach < 1.2) {
            return bad("mach", s.mach);
        }
        if !(s.output_interval_s >= s.step_s) {
            return bad("output_interval_s", s.output_interval_s);
        }
        let line_of = |key: &str| {
            text.lines()
                .position(|l| l.trim_start().starts_with(key))
                .map_or(0, |i| i + 1)
        };
        if let Err((key, message)) = s.pilot.check() {
            return Err(match key {
                None => format!("{}: {message}", path.display()),
                Some(key) => format!("{}: line {}: {message}", path.display(), line_of(key)),
            });
        }
        let mut end = 0.0;
        for m in &s.manoeuvres {
            if !(m.t_start_s >= end && m.t_end_s > m.t_start_s && m.t_end_s <= s.duration_s) {
                return Err(format!(
                    "{}: line {}: manoeuvre '{}' ({} to {} s) must end after it starts, after the one before and within the {} s flight",
                    path.display(),
                    line_of(&format!("name = \"{}\"", m.name)),
                    m.name,
                    m.t_start_s,
                    m.t_end_s,
                    s.duration_s
                ));
            }
            end = m.t_end_s;
        }
        if crate::Surface::ALL
            .iter()
            .all(|x| x.code() != s.event.surface)
        {
            return Err(format!(
                "{}: field 'event.surface' = '{}' is no surface (LC RC LOE LIE RIE ROE RUD)",
                path.display(),
                s.event.surface
            ));
        }
        Ok(s)
    }
}
