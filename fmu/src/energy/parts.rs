//! The energy primitives every stage and drive books with: a stage's energy split by the sign
//! of its power, the five stages of eq. 7.1–7.5, and each stage's residual. They import
//! nothing of the physics that uses them.

use serde::{Deserialize, Serialize};

/// A stage's energy split by the sign of its power: what went forward through the chain and
/// what came back (an assistive load driving the rod, a pump run as a motor), J. The signed
/// integral of eq. 7.1–7.5 is their difference; the gross energy the forward part.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct SignedParts {
    pub forward_j: f64,
    /// returned energy, ≥ 0
    pub returned_j: f64,
}

impl SignedParts {
    pub fn book(&mut self, power_w: f64, dt: f64) {
        if power_w >= 0.0 {
            self.forward_j += power_w * dt;
        } else {
            self.returned_j -= power_w * dt;
        }
    }

    /// The trapezoid of a power going from `p0` to `p1` over `dt`, split at its zero crossing.
    pub fn book_trapezoid(&mut self, dt: f64, p0: f64, p1: f64) {
        if (p0 >= 0.0) == (p1 >= 0.0) {
            self.book(0.5 * (p0 + p1), dt);
        } else {
            // the linear power crosses zero at a fraction p0 / (p0 − p1) of the step
            let f = p0 / (p0 - p1);
            self.book(0.5 * p0, f * dt);
            self.book(0.5 * p1, (1.0 - f) * dt);
        }
    }

    pub fn signed_j(&self) -> f64 {
        self.forward_j - self.returned_j
    }

    pub fn magnitude_j(&self) -> f64 {
        self.forward_j + self.returned_j
    }
}

/// The five stages of eq. 7.1–7.5 split by sign ([`SignedParts`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct StageParts {
    pub electrical: SignedParts,
    pub shaft: SignedParts,
    #[serde(rename = "dhp_hydraulic")]
    pub pump_hydraulic: SignedParts,
    pub cylinder_hydraulic: SignedParts,
    pub cylinder_mechanical: SignedParts,
}

impl StageParts {
    /// Each stage's forward part, in the order of eq. 7.1–7.5.
    pub fn forward_j(&self) -> [f64; 5] {
        self.in_order().map(|p| p.forward_j)
    }

    /// Each stage's returned part, in the order of eq. 7.1–7.5.
    pub fn returned_j(&self) -> [f64; 5] {
        self.in_order().map(|p| p.returned_j)
    }

    fn in_order(&self) -> [SignedParts; 5] {
        [
            self.electrical,
            self.shaft,
            self.pump_hydraulic,
            self.cylinder_hydraulic,
            self.cylinder_mechanical,
        ]
    }
}

/// Each conversion stage's residual as a fraction of the energy entering it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct StageResiduals {
    pub electrical_to_shaft: Option<f64>,
    pub shaft_to_pump: Option<f64>,
    pub pump_to_cylinder: Option<f64>,
    pub cylinder_to_load: Option<f64>,
}
