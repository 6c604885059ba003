//! Valve selector (§5.5.3, Figure 5.10): the direction picks which manifold valves connect the
//! chambers to supply and return; the combination picks which pump units are switched to the
//! supply. A new valve combination is accepted only dT_min after the previous one (0.05 s,
//! §7.1). The assistive-load block then routes the return through the brake path alone; under
//! a resistive load both returns are open, so that a load turning assistive only needs the
//! normal return to close (§7.1, Figure 7.11).

use super::Direction;
use serde::{Deserialize, Serialize};

/// Commands of the manifold (limitation and control unit), true = energised (open).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct ManifoldCommand {
    pub supply_extend: bool,
    pub supply_retract: bool,
    pub return_extend: bool,
    pub return_retract: bool,
    pub brake_extend: bool,
    pub brake_retract: bool,
}

impl ManifoldCommand {
    pub fn as_array(&self) -> [bool; 6] {
        [
            self.supply_extend,
            self.supply_retract,
            self.return_extend,
            self.return_retract,
            self.brake_extend,
            self.brake_retract,
        ]
    }

    pub fn from_array(a: [bool; 6]) -> Self {
        ManifoldCommand {
            supply_extend: a[0],
            supply_retract: a[1],
            return_extend: a[2],
            return_retract: a[3],
            brake_extend: a[4],
            brake_retract: a[5],
        }
    }

    /// Valves for a direction, with the assistive-load routing applied.
    pub fn for_direction(direction: Direction, assistive: bool) -> Self {
        let mut c = ManifoldCommand::default();
        match direction {
            Direction::Hold => {}
            Direction::Extend => {
                c.supply_extend = true;
                c.return_retract = !assistive;
                c.brake_retract = true;
            }
            Direction::Retract => {
                c.supply_retract = true;
                c.return_extend = !assistive;
                c.brake_extend = true;
            }
        }
        c
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ValveSelector {
    pub direction: Direction,
    pub combination: u8,
    last_change_s: Option<f64>,
}

impl ValveSelector {
    /// Accepts (direction, combination) if dT_min has passed since the last change.
    pub fn step(
        &mut self,
        t: f64,
        dt_min_s: f64,
        direction: Direction,
        combination: u8,
    ) -> (Direction, u8) {
        let (direction, combination) = if direction == Direction::Hold || combination == 0 {
            (Direction::Hold, 0)
        } else {
            (direction, combination)
        };
        if (direction, combination) != (self.direction, self.combination) {
            let allowed = self
                .last_change_s
                .is_none_or(|t0| t - t0 >= dt_min_s - 1e-12);
            if allowed {
                self.direction = direction;
                self.combination = combination;
                self.last_change_s = Some(t);
            }
        }
        (self.direction, self.combination)
    }
}
