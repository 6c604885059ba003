//! The control surfaces of the delta-canard configuration and their deflections, rad.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Surface {
    LeftCanard,
    RightCanard,
    LeftOuterElevon,
    LeftInnerElevon,
    RightInnerElevon,
    RightOuterElevon,
    Rudder,
    LeadingEdgeFlap,
}

impl Surface {
    pub const ALL: [Surface; 8] = [
        Surface::LeftCanard,
        Surface::RightCanard,
        Surface::LeftOuterElevon,
        Surface::LeftInnerElevon,
        Surface::RightInnerElevon,
        Surface::RightOuterElevon,
        Surface::Rudder,
        Surface::LeadingEdgeFlap,
    ];
    /// The four elevons, in ADMIRE's order.
    pub const ELEVONS: [Surface; 4] = [
        Surface::LeftOuterElevon,
        Surface::LeftInnerElevon,
        Surface::RightInnerElevon,
        Surface::RightOuterElevon,
    ];

    pub fn index(self) -> usize {
        self as usize
    }

    /// ADMIRE's abbreviation.
    pub fn code(self) -> &'static str {
        match self {
            Surface::LeftCanard => "LC",
            Surface::RightCanard => "RC",
            Surface::LeftOuterElevon => "LOE",
            Surface::LeftInnerElevon => "LIE",
            Surface::RightInnerElevon => "RIE",
            Surface::RightOuterElevon => "ROE",
            Surface::Rudder => "RUD",
            Surface::LeadingEdgeFlap => "LEF",
        }
    }
}

/// One value per surface (deflections in rad, hinge moments in N·m …).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Surfaces(pub [f64; 8]);

impl Surfaces {
    pub fn get(&self, s: Surface) -> f64 {
        self.0[s.index()]
    }
    pub fn set(&mut self, s: Surface, v: f64) {
        self.0[s.index()] = v;
    }
}

/// Surface commands from the symmetric (pitch) and antisymmetric (roll) elevon deflections, the
/// rudder and the canards: elevons on the left get sym + anti, on the right sym − anti.
pub fn allocate(symmetric: f64, antisymmetric: f64, rudder: f64, canard: f64) -> Surfaces {
    let mut d = Surfaces::default();
    d.set(Surface::LeftOuterElevon, symmetric + antisymmetric);
    d.set(Surface::LeftInnerElevon, symmetric + antisymmetric);
    d.set(Surface::RightInnerElevon, symmetric - antisymmetric);
    d.set(Surface::RightOuterElevon, symmetric - antisymmetric);
    d.set(Surface::LeftCanard, canard);
    d.set(Surface::RightCanard, canard);
    d.set(Surface::Rudder, rudder);
    d
}
