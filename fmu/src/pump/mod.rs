//! Digital hydraulic pump (§5.3.4, §6.1, Ch. 4): fixed gear-pump units on one shaft, their
//! flow and torque curves, the units file, and the maps (generated and read). Fitting the
//! curves to the thesis's tables and the design method's database live with the tools.

pub mod curve;
pub mod maps;
pub mod units;

pub use curve::UnitCurve;
pub use maps::PumpMaps;
