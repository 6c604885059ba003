//! Digital hydraulic pump (§5.3.4, §6.1, Ch. 4): fixed gear-pump units on one shaft, their
//! reconstructed flow and torque curves, the map generator, and the pump-unit state.

pub mod curve;
pub mod database;
pub mod fit;
pub mod gear_loss_model;
pub mod maps;
pub mod thesis_tables;
pub mod units;

pub use curve::UnitCurve;
pub use maps::PumpMaps;
