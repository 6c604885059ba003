//! The VSDEHA's control strategy (§5.5, Figure 5.8): position error → P(I) → flow demand →
//! pump-unit selector → valve selector → assistive-load block → valve delay control → valves,
//! with the locker resetting the loop inside its tolerance.

pub mod assistive_load;
pub mod delay_control;
pub mod pump_unit_selector;
pub mod valve_selector;

/// Direction of motion asked of the cylinder.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum Direction {
    #[default]
    Hold,
    Extend,
    Retract,
}

impl Direction {
    pub fn from_flow(q: f64) -> Self {
        if q > 0.0 {
            Direction::Extend
        } else if q < 0.0 {
            Direction::Retract
        } else {
            Direction::Hold
        }
    }
}
