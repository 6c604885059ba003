//! The requirements file of `vsdeha design-dhp` (thesis Ch. 4 Phase 1 Step 1–2): what the pump
//! must deliver, the candidates to design, the map grid and the post-processing tolerance.

use serde::Deserialize;
use std::path::Path;
use vsdeha::pump::maps::Criterion;
use vsdeha::ModelError;

/// Distribution of the unit displacements (§4.2.1, Figure 4.3), or a pump given outright.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub enum Pattern {
    #[serde(rename = "equal")]
    Equal,
    #[serde(rename = "power of 2")]
    PowerOfTwo,
    #[serde(rename = "power of 3")]
    PowerOfThree,
    #[serde(rename = "fibonacci")]
    Fibonacci,
    /// displacements given in the file: Phase 1 is skipped (the bench pump, §6.1.3)
    #[serde(rename = "given")]
    Given,
}

impl Pattern {
    pub fn name(self) -> &'static str {
        match self {
            Pattern::Equal => "equal",
            Pattern::PowerOfTwo => "power of 2",
            Pattern::PowerOfThree => "power of 3",
            Pattern::Fibonacci => "fibonacci",
            Pattern::Given => "given",
        }
    }

    /// D_k / D_1 for k = 1..n (§4.2.1, L816).
    pub fn multipliers(self, n: usize) -> Vec<f64> {
        match self {
            Pattern::Equal | Pattern::Given => vec![1.0; n],
            Pattern::PowerOfTwo => (0..n).map(|k| 2f64.powi(k as i32)).collect(),
            Pattern::PowerOfThree => (0..n).map(|k| 3f64.powi(k as i32)).collect(),
            Pattern::Fibonacci => {
                let mut m: Vec<f64> = vec![1.0, 1.0];
                while m.len() < n {
                    let k = m.len();
                    m.push(m[k - 1] + m[k - 2]);
                }
                m.truncate(n);
                m
            }
        }
    }
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Requirements {
    /// q_V_min, m³/s
    pub min_flow_m3_s: f64,
    /// q_V_max, m³/s
    pub max_flow_m3_s: f64,
    /// p_max, Pa: the maps stop at or below it, and each database unit's data should reach it
    pub max_pressure_pa: f64,
    /// ω_min, rad/s
    pub min_speed_rad_s: f64,
    /// ω_max, rad/s
    pub max_speed_rad_s: f64,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Optimisation {
    /// η_V*, the estimated volumetric efficiency of Phase 1
    pub volumetric_efficiency_estimate: f64,
    /// tol of eq. 4.8
    pub objective_tolerance: f64,
    /// lowest calculated speed ω_c_min the optimiser may use, rad/s (the thesis states no bound)
    pub calculated_min_speed_floor_rad_s: f64,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapGrid {
    /// the pressure band the average efficiency is taken over, Pa (the map starts at 0)
    pub min_pressure_pa: f64,
    pub max_pressure_pa: f64,
    pub pressure_step_pa: f64,
    pub flow_step_m3_s: f64,
    /// "pump": p·q/(T·ω), eq. 4.15; "electrical": p·q over the drive's input (Annex B losses)
    pub criterion: Criterion,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PostProcessing {
    /// an isolated combination is replaced by its neighbours' if that costs at most this much
    /// efficiency at the cell (absolute; §6.1.3 "small and can be neglected")
    pub isolated_efficiency_tolerance: f64,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Candidate {
    pub units: usize,
    pub pattern: Pattern,
    /// only with pattern "given", m³/rev
    #[serde(default)]
    pub displacements_m3_rev: Option<Vec<f64>>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignFile {
    pub description: String,
    pub requirements: Requirements,
    /// Phase 1's inputs: needed when a candidate is to be designed, refused when every pump
    /// is given (nothing would read them)
    #[serde(default)]
    pub optimisation: Option<Optimisation>,
    pub maps: MapGrid,
    pub post_processing: PostProcessing,
    /// hold each candidate's maps against Tables 6.3–6.5 (the bench pump)
    #[serde(default)]
    pub compare_with_thesis_tables_6_3_to_6_5: bool,
    #[serde(rename = "candidate")]
    pub candidates: Vec<Candidate>,
}

impl DesignFile {
    pub fn load(path: &Path) -> Result<Self, ModelError> {
        let file: DesignFile = vsdeha::data_file::read_toml(path)?;
        file.validate().map_err(|m| ModelError::parse(path, m))?;
        Ok(file)
    }

    fn validate(&self) -> Result<(), String> {
        let r = &self.requirements;
        let mut positive = vec![
            ("requirements.min_flow_m3_s", r.min_flow_m3_s),
            ("requirements.max_pressure_pa", r.max_pressure_pa),
            ("requirements.min_speed_rad_s", r.min_speed_rad_s),
            ("maps.pressure_step_pa", self.maps.pressure_step_pa),
            ("maps.flow_step_m3_s", self.maps.flow_step_m3_s),
        ];
        let designed = self.candidates.iter().any(|c| c.pattern != Pattern::Given);
        match (&self.optimisation, designed) {
            (Some(o), true) => {
                positive.push(("optimisation.objective_tolerance", o.objective_tolerance));
                positive.push((
                    "optimisation.calculated_min_speed_floor_rad_s",
                    o.calculated_min_speed_floor_rad_s,
                ));
                let eta = o.volumetric_efficiency_estimate;
                if !(eta > 0.0 && eta <= 1.0) {
                    return Err(
                        "optimisation.volumetric_efficiency_estimate must lie in (0, 1]".into(),
                    );
                }
            }
            (None, true) => {
                return Err("a candidate to design needs the [optimisation] table (Phase 1)".into())
            }
            (Some(_), false) => return Err(
                "[optimisation] is not read: every candidate's pump is given (pattern \"given\")"
                    .into(),
            ),
            (None, false) => {}
        }
        vsdeha::data_file::require_positive(&positive)?;
        if !(r.max_flow_m3_s > r.min_flow_m3_s) {
            return Err("requirements.max_flow_m3_s must exceed min_flow_m3_s".into());
        }
        if !(r.max_speed_rad_s > r.min_speed_rad_s) {
            return Err("requirements.max_speed_rad_s must exceed min_speed_rad_s".into());
        }
        if !(self.maps.max_pressure_pa > self.maps.min_pressure_pa
            && self.maps.min_pressure_pa >= 0.0)
        {
            return Err("maps: need 0 <= min_pressure_pa < max_pressure_pa".into());
        }
        if self.maps.max_pressure_pa > r.max_pressure_pa {
            return Err(format!(
                "maps.max_pressure_pa {} lies above requirements.max_pressure_pa {}: the maps stop at the system's pressure",
                self.maps.max_pressure_pa, r.max_pressure_pa
            ));
        }
        if self.candidates.is_empty() {
            return Err("no [[candidate]]".into());
        }
        for (k, c) in self.candidates.iter().enumerate() {
            let at = format!("candidate {}", k + 1);
            if !(1..=5).contains(&c.units) {
                return Err(format!("{at}: units must be 1 to 5, got {}", c.units));
            }
            match (c.pattern, &c.displacements_m3_rev) {
                (Pattern::Given, Some(d)) if d.len() == c.units && d.iter().all(|&x| x > 0.0) => {}
                (Pattern::Given, _) => {
                    return Err(format!(
                        "{at}: pattern \"given\" needs displacements_m3_rev, {} positive values",
                        c.units
                    ))
                }
                (_, Some(_)) => {
                    return Err(format!(
                        "{at}: displacements_m3_rev is read only with pattern \"given\""
                    ))
                }
                _ => {}
            }
        }
        Ok(())
    }
}
