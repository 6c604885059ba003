//! Pump-unit selector (§5.5.2, Figure 5.9): the selection map gives the unit combination for
//! the flow demand at the system pressure (the highest chamber pressure), and the motor speed
//! is the speed at which that combination delivers the demand (the speed map's function).

use crate::pump::curve::combination_speed;
use crate::pump::{PumpMaps, UnitCurve};

/// Combination and motor speed for a flow demand.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PumpCommand {
    pub combination: u8,
    pub speed_rad_s: f64,
}

pub fn select(
    maps: &PumpMaps,
    units: &[UnitCurve],
    system_pressure_pa: f64,
    flow_demand_m3_s: f64,
    idle_speed_rad_s: f64,
) -> PumpCommand {
    let q = flow_demand_m3_s.abs();
    if q <= 0.0 {
        return PumpCommand {
            combination: 0,
            speed_rad_s: idle_speed_rad_s,
        };
    }
    let q_grid = q.min(*maps.flows_m3_s.last().unwrap_or(&q));
    let combination = maps.combination_at(system_pressure_pa, q_grid);
    if combination == 0 {
        return PumpCommand {
            combination: 0,
            speed_rad_s: idle_speed_rad_s,
        };
    }
    let w = combination_speed(units, combination as usize, q_grid, system_pressure_pa)
        .clamp(maps.spec.min_speed_rad_s, maps.spec.max_speed_rad_s);
    PumpCommand {
        combination,
        speed_rad_s: w,
    }
}
