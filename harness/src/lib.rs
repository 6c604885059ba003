//! The `vsdeha` command's library: bench runs, pump maps, FMU packaging.

pub mod actuator_run;
pub mod aircraft_fmu;
pub mod aircraft_report;
pub mod bench;
pub mod closed_loop;
pub mod design;
pub mod failures;
pub mod fmu_elevons;
pub mod fmu_parameters;
pub mod fuzz;
pub mod mission;
pub mod mission_sweep;
pub mod motor_report;
pub mod package;
pub mod plots;
pub mod pumps;
pub mod response;
pub mod roll_turn;
pub mod scratch;
pub mod sizing;
pub mod ssp;
pub mod standby;
pub mod sweep;
pub mod timing;
pub mod trade;
pub mod tradeoff;
pub mod uncertainty;

use std::path::{Path, PathBuf};

/// The repository's resources directory, found from the working directory or the source tree.
pub fn default_resources() -> PathBuf {
    let candidates = [
        std::env::current_dir().ok().map(|d| d.join("resources")),
        Some(
            PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                .join("..")
                .join("resources"),
        ),
    ];
    candidates
        .into_iter()
        .flatten()
        .find(|p| p.join("vsdeha").is_dir())
        .unwrap_or_else(|| PathBuf::from("resources"))
}

/// The threads this machine runs at once (1 where it cannot tell).
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Writes `text` to `path`; an error names the file.
pub fn write_file(path: &Path, text: &str) -> Result<(), String> {
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}
