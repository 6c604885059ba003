//! Electric drive of the DHP (§5.3.5, §5.4.2, §5.5.7): the Krause dq induction machine under
//! indirect field-oriented speed control, or the reduced model the thesis used in its
//! hydraulic simulations (2nd-order speed response, power from the Annex B loss tables) — the
//! bench's — or the permanent-magnet synchronous machine sized for the elevon ([`pmsm`]).

pub mod config;
pub mod dq;
pub mod ifoc;
pub mod losses;
pub mod params;
pub mod pmsm;
pub mod reduced;

pub use params::MotorParams;

use serde::{Deserialize, Serialize};

/// Energy passed through the drive, J, cumulative.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct DriveEnergy {
    /// grid-side input (inverter + motor), eq. 7.1
    pub electrical_j: f64,
    /// delivered to the pump shaft, eq. 7.2
    pub shaft_j: f64,
    pub inverter_loss_j: f64,
    pub stator_copper_loss_j: f64,
    pub rotor_copper_loss_j: f64,
    pub core_loss_j: f64,
    pub friction_windage_loss_j: f64,
    /// motor and inverter losses the reduced model takes lumped from Annex B
    pub lumped_loss_j: f64,
    /// change of rotor kinetic energy plus magnetic energy since the start
    pub stored_change_j: f64,
    /// the electrical input and the shaft energy counted where their power is positive
    /// (forward through the chain) and where it is negative (returned), J
    #[serde(default)]
    pub electrical_parts_j: crate::energy::parts::SignedParts,
    #[serde(default)]
    pub shaft_parts_j: crate::energy::parts::SignedParts,
}

/// A drive's instantaneous powers, W: what [`DriveEnergy`] integrates.
#[derive(Debug, Clone, Copy, Default)]
pub struct DrivePowers {
    pub input: f64,
    pub shaft: f64,
    pub inverter: f64,
    pub stator_copper: f64,
    pub rotor_copper: f64,
    /// core losses, or a PMSM's free-run (iron, friction, windage) losses
    pub core: f64,
    pub friction: f64,
}

impl DriveEnergy {
    /// Books a sub-step of `h` over which every power went linearly from `p0` to `p1`.
    pub fn book_trapezoid(&mut self, h: f64, p0: &DrivePowers, p1: &DrivePowers) {
        let trap = |a: f64, b: f64| 0.5 * h * (a + b);
        self.electrical_j += trap(p0.input, p1.input);
        self.shaft_j += trap(p0.shaft, p1.shaft);
        self.electrical_parts_j
            .book_trapezoid(h, p0.input, p1.input);
        self.shaft_parts_j.book_trapezoid(h, p0.shaft, p1.shaft);
        self.inverter_loss_j += trap(p0.inverter, p1.inverter);
        self.stator_copper_loss_j += trap(p0.stator_copper, p1.stator_copper);
        self.rotor_copper_loss_j += trap(p0.rotor_copper, p1.rotor_copper);
        self.core_loss_j += trap(p0.core, p1.core);
        self.friction_windage_loss_j += trap(p0.friction, p1.friction);
    }

    pub fn losses_j(&self) -> f64 {
        self.inverter_loss_j
            + self.stator_copper_loss_j
            + self.rotor_copper_loss_j
            + self.core_loss_j
            + self.friction_windage_loss_j
            + self.lumped_loss_j
    }
}

/// Which motor model drives the pump shaft.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MotorModelKind {
    /// Krause dq machine with IFOC, simulated with the hydraulics
    Dq,
    /// 2nd-order speed response, Annex B loss tables
    Reduced,
    /// the PMSM sized for the elevon, under field-oriented control, on a SiC inverter
    Pmsm,
}

/// The drive: speed command in, shaft speed out, energy integrated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Drive {
    Dq(Box<dq::DqDrive>),
    Reduced(Box<reduced::ReducedDrive>),
    Pmsm(Box<pmsm::PmsmDrive>),
}

/// What the drive reports after a step.
#[derive(Debug, Clone, Copy, Default)]
pub struct DriveOutput {
    pub speed_rad_s: f64,
    pub electrical_power_w: f64,
    pub electromagnetic_torque_nm: f64,
}

impl Drive {
    pub fn new(kind: MotorModelKind, params: &MotorParams, initial_speed_rad_s: f64) -> Self {
        match kind {
            MotorModelKind::Dq => Drive::Dq(Box::new(dq::DqDrive::new(
                params.clone(),
                initial_speed_rad_s,
            ))),
            MotorModelKind::Reduced => Drive::Reduced(Box::new(reduced::ReducedDrive::new(
                params.clone(),
                initial_speed_rad_s,
            ))),
            MotorModelKind::Pmsm => Drive::Pmsm(Box::new(pmsm::PmsmDrive::new(
                params.pmsm,
                params.load_inertia_kg_m2,
                initial_speed_rad_s,
            ))),
        }
    }

    pub fn speed_rad_s(&self) -> f64 {
        match self {
            Drive::Dq(d) => d.speed_rad_s(),
            Drive::Reduced(d) => d.speed_rad_s(),
            Drive::Pmsm(d) => d.speed_rad_s(),
        }
    }

    /// Advances the drive by `dt` with `speed_command` and the pump's load torque held.
    pub fn step(
        &mut self,
        dt: f64,
        substeps: usize,
        speed_command_rad_s: f64,
        load_torque_nm: f64,
    ) -> DriveOutput {
        match self {
            Drive::Dq(d) => d.step(dt, substeps, speed_command_rad_s, load_torque_nm),
            Drive::Reduced(d) => d.step(dt, speed_command_rad_s, load_torque_nm),
            Drive::Pmsm(d) => d.step(dt, substeps, speed_command_rad_s, load_torque_nm),
        }
    }

    /// Steps the drive turning a pump that is solved after it: against the pump's torque of
    /// the last step plus what the pump side has taken of the shaft so far (`pump_shaft_j`) and
    /// the drive has not yet delivered, spread over this step. Stepping on the last step's
    /// torque alone leaves (T_n − T_{n−1})·ω·dt of shaft energy unaccounted every step, which
    /// accumulates while the pump accelerates the surface; handing it back the next step keeps
    /// the two sides' energies together (the nearly energy-preserving coupling element of
    /// Benedikt, Watzenig & Hofer, "Modelling and analysis of the non-iterative coupling
    /// process for co-simulation", Math. Comput. Model. Dyn. Syst. 19(5), 2013). The correction
    /// never exceeds the pump's torque itself: near standstill it waits for the shaft to turn.
    pub fn step_against_pump(
        &mut self,
        dt: f64,
        substeps: usize,
        speed_command_rad_s: f64,
        pump_torque_nm: f64,
        pump_shaft_j: f64,
    ) -> DriveOutput {
        let owed_j = pump_shaft_j - self.energy().shaft_j;
        let turned_rad = self.speed_rad_s() * dt;
        let cap = pump_torque_nm.abs();
        let correction = if turned_rad.abs() > 0.0 {
            (owed_j / turned_rad).clamp(-cap, cap)
        } else {
            0.0
        };
        self.step(
            dt,
            substeps,
            speed_command_rad_s,
            pump_torque_nm + correction,
        )
    }

    /// Whether the drive turns steadily enough for its pump's circuit to be deferred (the PMSM:
    /// [`pmsm::PmsmDrive::is_steady`]); never for the bench's drives.
    pub fn is_steady(&self, dt: f64, speed_command_rad_s: f64, load_torque_nm: f64) -> bool {
        match self {
            Drive::Pmsm(d) => d.is_steady(dt, speed_command_rad_s, load_torque_nm),
            _ => false,
        }
    }

    /// Gives the drive `share` (0…1) of its torque limit from now on: a lost channel or
    /// winding, a tripped inverter (0: its current held at zero, the shaft coasting). Only the
    /// PMSM drive models it.
    pub fn set_torque_available(&mut self, share: f64) -> Result<(), String> {
        match self {
            Drive::Pmsm(d) => {
                d.torque_available = share.clamp(0.0, 1.0);
                Ok(())
            }
            _ => Err("only the PMSM drive models a loss of motor torque".into()),
        }
    }

    /// Puts the inverter in its safe state (an active short circuit of the windings: the
    /// back-EMF's currents brake the shaft, in proportion to its speed at low speed) or takes it
    /// out. Only the PMSM drive models it.
    pub fn set_windings_shorted(&mut self, shorted: bool) -> Result<(), String> {
        match self {
            Drive::Pmsm(d) => {
                d.windings_shorted = shorted;
                Ok(())
            }
            _ => Err("only the PMSM drive models a short circuit of its windings".into()),
        }
    }

    /// What the drive holds now, J: the rotor's (and the pump's) kinetic energy and the
    /// machine's magnetic energy, from its state.
    pub fn stored_energy_j(&self) -> f64 {
        match self {
            Drive::Dq(d) => d.stored_energy(),
            Drive::Reduced(d) => d.stored_energy(),
            Drive::Pmsm(d) => d.stored_energy(),
        }
    }

    pub fn energy(&self) -> &DriveEnergy {
        match self {
            Drive::Dq(d) => &d.energy,
            Drive::Reduced(d) => &d.energy,
            Drive::Pmsm(d) => &d.energy,
        }
    }
}

/// Steady-state grid input power of the dq drive holding `speed_rad_s` against a constant
/// `load_torque_nm`: simulated from the operating point until settled, averaged over the last
/// half second. Used to check the model against the Annex B measurements.
pub fn dq_steady_state_input_w(params: &MotorParams, speed_rad_s: f64, load_torque_nm: f64) -> f64 {
    let mut p = params.clone();
    p.speed_reference_filter = false;
    let mut d = dq::DqDrive::new(p, speed_rad_s);
    let h = 2.5e-4;
    let (settle, average) = (1.5, 0.5);
    for _ in 0..(settle / h) as usize {
        d.step(h, 1, speed_rad_s, load_torque_nm);
    }
    let e0 = d.energy.electrical_j;
    for _ in 0..(average / h) as usize {
        d.step(h, 1, speed_rad_s, load_torque_nm);
    }
    (d.energy.electrical_j - e0) / average
}

/// A saved state's drive must be of the present motor model (a dq state cannot continue as the
/// reduced drive's, nor the other way).
pub fn same_motor_model(saved: &Drive, present: &Drive) -> Result<(), String> {
    if std::mem::discriminant(saved) == std::mem::discriminant(present) {
        Ok(())
    } else {
        Err("the state belongs to another motor model".into())
    }
}
