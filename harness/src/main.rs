//! `vsdeha`: run bench scenarios, regenerate pump curves and maps, package the FMUs.

use vsdeha_harness::{
    aircraft_report, bench, closed_loop, default_resources, design, failures, fuzz, mission,
    mission_sweep, motor_report, package, pumps, response, roll_turn, sizing, ssp, timing, trade,
    tradeoff, uncertainty,
};

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "vsdeha",
    version,
    about = "VSDEHA actuator model: bench scenarios, pump maps, FMU packaging"
)]
struct Cli {
    /// resources directory (default: the repository's resources/)
    #[arg(long, global = true)]
    resources: Option<PathBuf>,
    /// the FMU library to package (default: the one cargo builds beside this program; also
    /// VSDEHA_FMU_LIBRARY)
    #[arg(long, global = true)]
    fmu_library: Option<PathBuf>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a bench scenario file and write timeseries.csv and summary.json
    Bench(bench::BenchArgs),
    /// The requirement's closed-loop lines: each actuator on the aircraft in calm, trimmed level
    /// flight at each of the requirement's trims (residual oscillation) and in light and moderate
    /// turbulence (tracking ADMIRE's actuator's flight through the same gusts)
    ClosedLoop(closed_loop::ClosedLoopArgs),
    /// Each architecture's control design against its energy: design points of a plan flown
    /// through the roll-turn, the bench lines and the closed-loop lines, and with --mission
    /// through a mission too (locally or on Dask); the Pareto fronts
    Tradeoff(tradeoff::TradeoffArgs),
    /// Every architecture's installed mass and volume and the fuel it costs over a mission
    /// (mass carried, shaft energy, heat), from a `vsdeha mission` summary
    Trade(trade::TradeArgs),
    /// The verdict with its uncertainty: a plan's ranges sampled jointly (SALib), every
    /// architecture's E(1 h) and fuel as distributions, win probabilities, Sobol indices
    Uncertainty(uncertainty::UncertaintyArgs),
    /// Reconstruct the pump-unit curves from Tables 6.3–6.6 and regenerate the maps
    Pumps(pumps::PumpsArgs),
    /// Package every FMU: the actuators and the aircraft (DIR/vsdeha.fmu, …, DIR/aircraft.fmu)
    Package(package::PackageArgs),
    /// Write the roll-turn as an SSP: aircraft.fmu, four elevon FMUs of one architecture,
    /// ADMIRE's actuator on the canards and the rudder, for fmpy, libcosim or any SSP master
    Ssp(ssp::SspArgs),
    /// Print an FMU's modelDescription.xml (the repository root keeps the VSDEHA's)
    ModelDescription(ModelDescriptionArgs),
    /// Fly the ADMIRE-like roll-turn with each elevon actuator and compare them
    RollTurn(roll_turn::RollTurnArgs),
    /// The elevon duty, its §5.2 design point, and every actuator's sizing held against it
    Sizing(SizingArgs),
    /// Random legal and illegal call sequences through the C ABI of every FMU
    Fuzz(fuzz::FuzzArgs),
    /// Measure the speed figures (bench with the dq motor, FMI overhead, aircraft)
    Timing(timing::TimingArgs),
    /// Design a digital hydraulic pump by the method of thesis Ch. 4 (Phases 1–3)
    DesignDhp(design::DesignArgs),
    /// The aircraft's trim and its coefficients and derivatives at given angles of attack (JSON)
    Aircraft(aircraft_report::AircraftArgs),
    /// The PMSM of the elevon drives as sized, its operating points and its sensitivities
    Motor(motor_report::MotorArgs),
    /// Actuator FMUs against the elevon requirement: step, rates, stiffness and stepped sines
    /// at several amplitudes (describing functions), Bode plots and a requirement table
    FrequencyResponse(response::FrequencyArgs),
    /// Actuator FMUs against the elevon requirement's step, rate and stiffness lines
    StepResponse(response::StepArgs),
    /// The roll-turn with one elevon's actuator failed, every fault of every actuator: an FMEA
    /// table (fmea.json, fmea.csv, fmea.md) and each case's failed elevon and aircraft
    Failures(failures::FailuresArgs),
    /// A mission of segments (a sortie of about an hour by default) flown with each elevon
    /// actuator: energies per segment and surface, standby and motion, a chart against time
    Mission(mission::MissionArgs),
    /// A grid of missions × actuator parameters × turbulence draws (a plan file), on this
    /// machine's cores or a Dask cluster: one table (results.csv, results.json) and a chart
    Sweep(mission_sweep::SweepArgs),
    /// One case of an expanded sweep plan, its row printed as JSON (what a Dask worker runs)
    #[command(hide = true)]
    SweepCase(mission_sweep::CaseArgs),
}

#[derive(clap::Args)]
struct SizingArgs {
    /// print the derivation and the checks as JSON
    #[arg(long)]
    json: bool,
}

#[derive(clap::Args)]
struct ModelDescriptionArgs {
    /// which FMU (its model identifier)
    #[arg(long, default_value = "vsdeha")]
    model: String,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let resources = cli.resources.unwrap_or_else(default_resources);
    if let Some(lib) = cli.fmu_library {
        package::name_library(lib);
    }
    let result = match cli.command {
        Command::Bench(a) => bench::run(&resources, a),
        Command::ClosedLoop(a) => closed_loop::run(&resources, a).map(|_| ()),
        Command::Tradeoff(a) => tradeoff::run(&resources, a).map(|_| ()),
        Command::Trade(a) => trade::run(&resources, a),
        Command::Uncertainty(a) => uncertainty::run(&resources, a),
        Command::Pumps(a) => pumps::run(&resources, a),
        Command::Package(a) => package::run(&resources, a),
        Command::Ssp(a) => ssp::run(&resources, a),
        Command::RollTurn(a) => roll_turn::run(&resources, a).map(|_| ()),
        Command::Failures(a) => failures::run(&resources, a).map(|_| ()),
        Command::Mission(a) => mission::run(&resources, a).map(|_| ()),
        Command::Sweep(a) => mission_sweep::run(&resources, a).map(|_| ()),
        Command::SweepCase(a) => mission_sweep::run_one(a),
        Command::Timing(a) => timing::run(&resources, a),
        Command::Fuzz(a) => fuzz::run(&resources, a),
        Command::Sizing(a) => sizing::run(&resources, a.json),
        Command::DesignDhp(a) => design::run(&resources, a),
        Command::Aircraft(a) => aircraft_report::run(&resources, a),
        Command::Motor(a) => motor_report::run(&resources, a),
        Command::FrequencyResponse(a) => response::run_frequency(&resources, a),
        Command::StepResponse(a) => response::run_step(&resources, a),
        Command::ModelDescription(a) => package::kind(&a.model)
            .and_then(|k| package::model_from(k, &resources))
            .map(|m| {
                print!(
                    "{}",
                    vsdeha::fmi::model_description::model_description(m.as_ref())
                )
            }),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("vsdeha: {e}");
            ExitCode::from(2)
        }
    }
}
