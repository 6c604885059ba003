//! Faults an actuator can suffer, the monitor that detects them and the modes it passivates
//! into. An architecture lists the faults it models ([`FaultKind`], the FMU's `fault` 1…n)
//! and owns their physics and its reaction; the fault in force and the monitor live in its
//! state, so a saved state restores them exactly.

use serde::{Deserialize, Serialize};

/// A fault an architecture models.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaultKind {
    pub name: &'static str,
    pub description: &'static str,
    /// what the severity means for it, with its unit
    pub severity: &'static str,
    /// the severities it takes, [min, max]
    pub severity_range: (f64, f64),
}

/// `fault` if it is one of `kinds` with a severity in its range, or why not.
pub fn check(kinds: &[FaultKind], fault: ActiveFault) -> Result<(), String> {
    let kind = kinds.get(fault.kind).ok_or_else(|| {
        format!(
            "fault {} is not one this actuator models (1–{})",
            fault.kind + 1,
            kinds.len()
        )
    })?;
    let (lo, hi) = kind.severity_range;
    if !(fault.severity >= lo && fault.severity <= hi) {
        return Err(format!(
            "fault_severity {} is outside [{lo}, {hi}] for fault {} ({}: {})",
            fault.severity,
            fault.kind + 1,
            kind.name,
            kind.severity
        ));
    }
    Ok(())
}

/// The part (unit, valve) a fault's severity names, 1 to `n`, as an index 0 to n − 1, or why
/// not: a severity is a Real, so a part must be a whole number.
pub fn named_part(fault: ActiveFault, n: usize, part: &str) -> Result<usize, String> {
    let v = fault.severity;
    if v.fract() != 0.0 || !(1.0..=n as f64).contains(&v) {
        return Err(format!(
            "fault_severity {v} names no {part}: a whole number 1 to {n}"
        ));
    }
    Ok(v as usize - 1)
}

/// The enumeration as the FMU documents it: "1 name: description (severity: …); 2 …".
pub fn enumeration(kinds: &[FaultKind]) -> String {
    kinds
        .iter()
        .enumerate()
        .map(|(k, f)| {
            format!(
                "{} {}: {} (severity: {})",
                k + 1,
                f.name,
                f.description,
                f.severity
            )
        })
        .collect::<Vec<_>>()
        .join("; ")
}

/// The fault in force: `kind` indexes the architecture's [`FaultKind`] list.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ActiveFault {
    pub kind: usize,
    pub severity: f64,
}

/// What the actuator does: its normal loop, a degraded one, or passivated (damped: its
/// chambers joined through a damping orifice, the surface floats; locked: every valve shut, the
/// trapped fluid holds the surface).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Mode {
    #[default]
    Active,
    Degraded,
    Damped,
    Locked,
}

impl Mode {
    /// The FMU's `actuator_mode`: 0 active, 1 degraded, 2 damped, 3 locked.
    pub fn code(self) -> i32 {
        match self {
            Mode::Active => 0,
            Mode::Degraded => 1,
            Mode::Damped => 2,
            Mode::Locked => 3,
        }
    }
}

/// An in-line model monitor: a model of the actuator the loop was designed to (the
/// requirement's reference actuator: a delay, a first order, its rate capped at what every
/// elevon actuator must reach) follows the position reference;
/// the sensed rod position lagging the model by more than `threshold_m` for `confirmation_s`
/// trips it: behind it while the model is on its way, away from it either side once the model
/// has arrived. So a healthy actuator faster than the model is never flagged (ours), while a
/// runaway, a jam and a frozen or drifting sensor all leave the rod (as sensed) off a model
/// that follows the command.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MonitorParams {
    /// the model's delay, s
    pub model_delay_s: f64,
    /// the model's bandwidth, rad/s
    pub model_bandwidth_rad_s: f64,
    /// the model's rate limit, m/s at the rod
    pub model_rate_m_s: f64,
    /// within this of the reference the model has arrived, and a rod either side of it lags, m
    pub arrival_band_m: f64,
    /// the discrepancy that counts, m at the rod
    pub threshold_m: f64,
    /// how long it must last before the monitor trips, s
    pub confirmation_s: f64,
}

impl MonitorParams {
    pub fn validate(&self, table: &str) -> Result<(), String> {
        if !(self.model_delay_s >= 0.0 && self.model_delay_s <= 1.0) {
            return Err(format!(
                "field '{table}.model_delay_s' must be 0 to 1 s, got {}",
                self.model_delay_s
            ));
        }
        crate::data_file::require_positive(&[
            (
                &format!("{table}.model_bandwidth_rad_s"),
                self.model_bandwidth_rad_s,
            ),
            (&format!("{table}.model_rate_m_s"), self.model_rate_m_s),
            (&format!("{table}.arrival_band_m"), self.arrival_band_m),
            (&format!("{table}.threshold_m"), self.threshold_m),
            (&format!("{table}.confirmation_s"), self.confirmation_s),
        ])
    }
}

/// The monitor's state: the model's rod position, the references it has yet to act on, since
/// when the discrepancy has lasted, and when it tripped (latched until the actuator is rebuilt).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Monitor {
    pub model_position_m: f64,
    /// (time, reference) of the samples inside the model's delay, oldest first
    pub references: std::collections::VecDeque<(f64, f64)>,
    pub discrepancy_since_s: Option<f64>,
    pub tripped_at_s: Option<f64>,
    /// the largest lag it has seen, m (how near a healthy actuator comes to its threshold)
    pub largest_lag_m: f64,
    /// false until its first sample, which starts the model where the rod is sensed
    pub started: bool,
}

impl Monitor {
    pub fn new(position_m: f64) -> Self {
        Monitor {
            model_position_m: position_m,
            references: std::collections::VecDeque::from([(f64::MIN, position_m)]),
            discrepancy_since_s: None,
            tripped_at_s: None,
            largest_lag_m: 0.0,
            started: false,
        }
    }

    /// Whether a restored monitor holds only numbers.
    pub fn is_finite(&self) -> bool {
        self.model_position_m.is_finite()
            && self.largest_lag_m.is_finite()
            && self
                .references
                .iter()
                .all(|(t, x)| !t.is_nan() && x.is_finite())
    }

    /// One sample at time `t_s`, `dt_s` after the last: the model steps towards the
    /// reference of `model_delay_s` ago (exactly, as a first order over the sample, then capped
    /// at its rate), the sensed position's lag behind it is compared with the threshold. True
    /// once, when it trips.
    pub fn sample(
        &mut self,
        p: &MonitorParams,
        t_s: f64,
        dt_s: f64,
        reference_m: f64,
        sensed_m: f64,
    ) -> bool {
        let dt_s = dt_s.max(0.0);
        if !self.started {
            *self = Monitor::new(sensed_m);
            self.started = true;
        }
        self.references.push_back((t_s, reference_m));
        while self
            .references
            .get(1)
            .is_some_and(|&(t, _)| t <= t_s - p.model_delay_s + 1e-12)
        {
            self.references.pop_front();
        }
        let delayed_m = self.references.front().map_or(reference_m, |&(_, x)| x);
        let decay = (-p.model_bandwidth_rad_s * dt_s).exp();
        let travel = (delayed_m - self.model_position_m) * (1.0 - decay);
        let cap = p.model_rate_m_s * dt_s;
        self.model_position_m += travel.clamp(-cap, cap);
        if self.tripped_at_s.is_some() {
            return false;
        }
        // on its way, the model is passed by a faster rod unflagged; arrived (within its band
        // of the reference), any departure from it counts
        let remaining = reference_m - self.model_position_m;
        let lag = if remaining.abs() > p.arrival_band_m {
            (self.model_position_m - sensed_m) * remaining.signum()
        } else {
            (sensed_m - self.model_position_m).abs()
        };
        self.largest_lag_m = self.largest_lag_m.max(lag);
        if lag <= p.threshold_m {
            self.discrepancy_since_s = None;
            return false;
        }
        let since = *self.discrepancy_since_s.get_or_insert(t_s);
        if t_s - since >= p.confirmation_s - 1e-12 {
            self.tripped_at_s = Some(t_s);
            return true;
        }
        false
    }
}

/// Where an architecture's rod sensor faults sit in its [`FaultKind`] list.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorFaults {
    /// reads off by the severity, m
    pub biased: usize,
    /// holds the reading it had when the fault began
    pub frozen: usize,
}

impl SensorFaults {
    /// The two kinds, for an architecture's list.
    pub const KINDS: [FaultKind; 2] = [
        FaultKind {
            name: "sensor_biased",
            description: "the rod position sensor reads off by a constant",
            severity: "the bias, m at the rod, -0.05 to 0.05",
            severity_range: (-0.05, 0.05),
        },
        FaultKind {
            name: "sensor_frozen",
            description: "the rod position sensor holds the reading it had when the fault began",
            severity: "none, 0",
            severity_range: (0.0, 0.0),
        },
    ];

    /// The rod position a loop and its monitor read at rod position `x_m` with `fault` in
    /// force; `frozen` keeps a frozen sensor's reading (cleared once it is healthy again).
    pub fn sensed_m(&self, fault: Option<ActiveFault>, x_m: f64, frozen: &mut Option<f64>) -> f64 {
        match fault {
            Some(f) if f.kind == self.biased => x_m + f.severity,
            Some(f) if f.kind == self.frozen => *frozen.get_or_insert(x_m),
            _ => {
                *frozen = None;
                x_m
            }
        }
    }
}

/// How an actuator whose closed valves lock the rod (the VSDEHA, the DEHA) detects a fault and
/// passivates: each seat valve's position switch flags a valve that does not follow its
/// command, and the selection then does without it (degraded); the in-line model monitor, or
/// the inverter's own trip, locks it (every valve to the chambers shut, the trapped fluid holds
/// the rod).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LockingReaction {
    pub monitor: MonitorParams,
    /// a valve whose position disagrees with its command this many times its switching time
    /// one way and back is flagged
    pub valve_monitor_factor: f64,
    /// the motor's independent channels, each a winding set on its own inverter
    pub motor_channels: u32,
}

impl LockingReaction {
    pub fn validate(&self) -> Result<(), String> {
        self.monitor.validate("fault_reaction.monitor")?;
        validate_motor_channels(self.motor_channels)?;
        crate::data_file::require_positive(&[(
            "fault_reaction.valve_monitor_factor",
            self.valve_monitor_factor,
        )])
    }
}

/// Most channels a motor-driven actuator's drive is installed with: a duplex.
pub const MAX_MOTOR_CHANNELS: u32 = 2;

pub fn validate_motor_channels(channels: u32) -> Result<(), String> {
    if (1..=MAX_MOTOR_CHANNELS).contains(&channels) {
        Ok(())
    } else {
        Err(format!(
            "field 'fault_reaction.motor_channels' = {channels} must be 1 (simplex) or 2 (duplex)"
        ))
    }
}

/// A seat valve's position switch: `disagreement_s` counts how long the valve's spool has been
/// on the other side of half stroke from where its coil (`energised`) puts it; true once that
/// lasts longer than `allowed_s`, when the valve is flagged.
pub fn valve_disagrees(
    disagreement_s: &mut f64,
    energised: bool,
    spool: f64,
    dt_s: f64,
    allowed_s: f64,
) -> bool {
    *disagreement_s = if (spool > 0.5) != energised {
        *disagreement_s + dt_s
    } else {
        0.0
    };
    *disagreement_s >= allowed_s - 1e-12
}

/// How long a seat valve of `params` may disagree with its command before its position switch
/// flags it: `factor` times its switching time over 95 % of its stroke one way and back, the
/// longest a healthy valve takes when its command reverses mid-stroke.
pub fn valve_switch_allowance_s(
    params: &crate::hydraulics::seat_valve::SeatValveParams,
    factor: f64,
) -> f64 {
    factor * (params.switching_time_s(true, 0.95) + params.switching_time_s(false, 0.95))
}

/// Faults several architectures share, for their lists.
pub mod kinds {
    use super::FaultKind;

    pub const MOTOR_TORQUE_LOSS: FaultKind = FaultKind {
        name: "motor_torque_loss",
        description:
            "the motor gives only part of its torque limit (a duplex channel or winding lost)",
        severity: "the share of torque left, 0 to 1",
        severity_range: (0.0, 1.0),
    };
    pub const INVERTER_TRIP: FaultKind = FaultKind {
        name: "inverter_trip",
        description: "an inverter trips: a simplex motor gives no torque and the shaft coasts; a duplex loses the tripped channel's share",
        severity: "none, 0",
        severity_range: (0.0, 0.0),
    };
    pub const LEAKAGE_GROWTH: FaultKind = FaultKind {
        name: "leakage_growth",
        description: "the piston seal's leakage grows by a factor (wear)",
        severity: "k, 1 to 1e6",
        severity_range: (1.0, 1.0e6),
    };
    pub const PUMP_UNIT_LOST: FaultKind = FaultKind {
        name: "pump_unit_lost",
        description: "one pump unit delivers nothing: its valve stays at rest (open, the unit recirculating) whatever its command",
        severity: "the unit, 1 to the number of units (smallest first)",
        severity_range: (1.0, 5.0),
    };
}

/// The share of its torque limit a motor of `channels` equal channels has under `fault`, given
/// where the motor faults sit in the architecture's list: what the torque loss leaves; after an
/// inverter's trip, the other channels' share (none of a simplex).
pub fn torque_share(
    fault: Option<ActiveFault>,
    torque_loss: usize,
    inverter_trip: usize,
    channels: u32,
) -> f64 {
    match fault {
        Some(f) if f.kind == torque_loss => f.severity,
        Some(f) if f.kind == inverter_trip => 1.0 - 1.0 / f64::from(channels.max(1)),
        _ => 1.0,
    }
}

/// Puts `fault` in force on a motor-driven actuator of `channels` motor channels: its drive
/// keeps the share of its torque limit the fault leaves ([`torque_share`]). A drive that cannot
/// model it refuses it, and nothing changes.
pub fn set_on_drive(
    faults: &mut FaultState,
    drive: &mut crate::motor::Drive,
    fault: Option<ActiveFault>,
    (torque_loss, inverter_trip): (usize, usize),
    channels: u32,
) -> Result<(), String> {
    drive.set_torque_available(torque_share(fault, torque_loss, inverter_trip, channels))?;
    faults.fault = fault;
    Ok(())
}

/// What a monitored actuator keeps of its faults, in its state: the fault in force, the
/// monitor, the mode it passivated into, when a fault was first detected, a frozen sensor's
/// reading.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FaultState {
    pub fault: Option<ActiveFault>,
    pub monitor: Monitor,
    pub mode: Mode,
    pub detected_at_s: Option<f64>,
    /// the frozen sensor's reading, m
    pub frozen_reading_m: Option<f64>,
}

impl FaultState {
    /// Healthy, the rod at `x0_m`.
    pub fn new(x0_m: f64) -> Self {
        FaultState {
            fault: None,
            monitor: Monitor::new(x0_m),
            mode: Mode::Active,
            detected_at_s: None,
            frozen_reading_m: None,
        }
    }

    /// Whether fault `kind` (an index of the architecture's list) is in force.
    pub fn is(&self, kind: usize) -> bool {
        self.fault.is_some_and(|f| f.kind == kind)
    }

    /// The rod position the loop and the monitor read at rod position `x_m`.
    pub fn sensed_m(&mut self, sensor: SensorFaults, x_m: f64) -> f64 {
        sensor.sensed_m(self.fault, x_m, &mut self.frozen_reading_m)
    }

    /// Passivates into `mode` (damped or locked) at `t_s`, unless it already has; the first
    /// detection's time is kept. True when it passivates now.
    pub fn passivate(&mut self, mode: Mode, t_s: f64) -> bool {
        if self.mode == mode {
            return false;
        }
        self.mode = mode;
        self.detected_at_s.get_or_insert(t_s);
        true
    }

    /// A motor-driven actuator's reaction after its monitor's sample: the monitor's trip, or the
    /// trip of a simplex drive's inverter, passivates into `mode` (true when it does now); a
    /// duplex drive's tripped channel, which reports its own trip, leaves it degraded on the
    /// other channel.
    pub fn react_to_drive(
        &mut self,
        monitor_tripped: bool,
        inverter_tripped: bool,
        motor_channels: u32,
        mode: Mode,
        t_s: f64,
        x_m: f64,
    ) -> bool {
        if monitor_tripped || (inverter_tripped && motor_channels <= 1) {
            return self.passivate(mode, t_s);
        }
        if inverter_tripped {
            self.degrade(t_s, x_m);
        }
        false
    }

    /// A flagged part at `t_s`: an active loop goes on degraded, its monitor restarted from
    /// the rod's position `x_m` (the loop reconfigured is judged afresh).
    pub fn degrade(&mut self, t_s: f64, x_m: f64) {
        self.detected_at_s.get_or_insert(t_s);
        if self.mode == Mode::Active {
            self.mode = Mode::Degraded;
            self.monitor = Monitor::new(x_m);
        }
    }

    pub fn status(&self) -> FaultStatus {
        FaultStatus {
            mode: self.mode,
            detected_at_s: self.detected_at_s,
            largest_lag_m: self.monitor.largest_lag_m,
        }
    }

    /// Whether a restored one holds only numbers and a fault `check` accepts.
    pub fn is_valid(&self, check: impl Fn(ActiveFault) -> Result<(), String>) -> bool {
        self.monitor.is_finite() && self.fault.is_none_or(|f| check(f).is_ok())
    }
}

/// What the FMU reports of an actuator's faults: its mode and when it detected a fault.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FaultStatus {
    pub mode: Mode,
    pub detected_at_s: Option<f64>,
    /// the monitor's largest lag so far, m (0 without a monitor)
    pub largest_lag_m: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: MonitorParams = MonitorParams {
        model_delay_s: 0.0,
        model_bandwidth_rad_s: 20.0,
        model_rate_m_s: 0.131,
        arrival_band_m: 1.0e-3,
        threshold_m: 1.0e-3,
        confirmation_s: 0.05,
    };

    /// A rod that follows the model is never flagged; one that stays put while the reference
    /// steps 5 mm is, once the discrepancy has lasted the confirmation time.
    #[test]
    fn the_monitor_trips_on_a_lasting_discrepancy_only() {
        let mut m = Monitor::new(0.0);
        for k in 1..=1000 {
            let t = k as f64 * 1e-3;
            let follows = m.model_position_m + (0.005 - m.model_position_m) * 0.02;
            assert!(!m.sample(&P, t, 1e-3, 0.005, follows));
        }
        let mut m = Monitor::new(0.0);
        let mut tripped = None;
        for k in 1..=1000 {
            let t = k as f64 * 1e-3;
            if m.sample(&P, t, 1e-3, 0.005, 0.0) {
                tripped = Some(t);
            }
        }
        // the model passes 1 mm after −ln(0.8)/20 = 11.2 ms, then 50 ms of confirmation
        let t = tripped.expect("it trips");
        assert!((t - 0.062).abs() < 1.5e-3, "tripped at {t} s");
        assert_eq!(m.tripped_at_s, Some(t));
    }

    /// A rod far ahead of the model on a 40 mm step (a fast actuator) is never flagged; the
    /// model's travel is capped at its rate, 0.131 m/s × 1 ms a sample.
    #[test]
    fn the_monitor_does_not_flag_an_actuator_faster_than_its_model() {
        let mut m = Monitor::new(0.0);
        assert!(!m.sample(&P, 0.0, 1e-3, 0.0, 0.0));
        for k in 1..=1000 {
            let before = m.model_position_m;
            assert!(!m.sample(&P, k as f64 * 1e-3, 1e-3, 0.04, 0.04));
            assert!(m.model_position_m - before <= 0.131e-3 + 1e-15);
        }
    }
}
