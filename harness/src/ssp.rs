//! `vsdeha ssp`: the roll-turn as an SSP (the FMI project's System Structure and
//! Parameterization standard, SSP 1.0): `aircraft.fmu`, four elevon actuator FMUs of one
//! architecture, ADMIRE's actuator (`ideal.fmu`) on the canards and the rudder, their
//! connections with units on every connector, and each component's parameters as an SSV file.
//! Any SSP master flies it: fmpy's `simulate_ssp`, libcosim's `from_ssp_file`.
//!
//! The aircraft is held at its trim for [`HOLD_S`] while the actuators settle on the trim's
//! commands (the harness's pre-roll), then flies the roll-turn of
//! `resources/scenarios/roll-turn.toml`.

use aircraft::scenario::RollTurn;
use aircraft::{AircraftData, Surface};
use clap::Args;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct SspArgs {
    /// the architecture on the four elevons (an FMU this project packages)
    #[arg(long, default_value = "vsdeha")]
    pub actuator: String,
    /// output directory: the SSP is written as `roll-turn-<actuator>.ssp`
    #[arg(long, default_value = "out/ssp")]
    pub out: PathBuf,
}

/// How long the aircraft is held at its trim before the roll-turn, s (the harness's pre-roll,
/// as aircraft.fmu's `hold_before` defaults to).
pub const HOLD_S: f64 = vsdeha::flight::fmu::DEFAULT_HOLD_S;
/// aircraft.fmu's default scenario, its parameters' defaults.
const SCENARIO: &str = vsdeha::flight::fmu::SCENARIO_FILE;
/// The surfaces ADMIRE's actuator flies in the SSP: the harness's (the leading-edge flap is
/// held at its trim, inside the aircraft).
use aircraft::flight::OTHERS;

/// A unit of the SSP: its name and SI exponents (kg, m, s, rad).
const UNITS: &[(&str, [i32; 4])] = &[
    ("rad", [0, 0, 0, 1]),
    ("m", [0, 1, 0, 0]),
    ("N.m", [1, 2, -2, 0]),
    ("J", [1, 2, -2, 0]),
    ("W", [1, 2, -3, 0]),
    ("s", [0, 0, 1, 0]),
    ("rad/s", [0, 0, -1, 1]),
    ("kg.m2", [1, 2, 0, 0]),
    ("1/s", [0, 0, -1, 0]),
];

fn units_xml(prefix: &str, used: &[&str], indent: &str) -> String {
    let mut x = String::new();
    let _ = writeln!(x, "{indent}<{prefix}:Units>");
    for (name, [kg, m, s, rad]) in UNITS.iter().filter(|u| used.contains(&u.0)) {
        let mut base = String::new();
        for (k, e) in [("kg", kg), ("m", m), ("s", s), ("rad", rad)] {
            if *e != 0 {
                let _ = write!(base, r#" {k}="{e}""#);
            }
        }
        let _ = writeln!(
            x,
            r#"{indent}  <ssc:Unit name="{name}"><ssc:BaseUnit{base}/></ssc:Unit>"#
        );
    }
    let _ = writeln!(x, "{indent}</{prefix}:Units>");
    x
}

/// A parameter's value in an SSV: a Real with its unit ("" dimensionless), or an Integer.
#[derive(Clone, Copy)]
enum Value {
    Real(f64, &'static str),
    Integer(i32),
}

type Parameter = (&'static str, Value);

fn ssv(name: &str, parameters: &[Parameter]) -> String {
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<ssv:ParameterSet xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{name}">"#
    );
    let _ = writeln!(x, "  <ssv:Parameters>");
    for (p, v) in parameters {
        let value = match v {
            Value::Real(v, "") => format!(r#"<ssv:Real value="{v:?}"/>"#),
            Value::Real(v, u) => format!(r#"<ssv:Real value="{v:?}" unit="{u}"/>"#),
            Value::Integer(v) => format!(r#"<ssv:Integer value="{v}"/>"#),
        };
        let _ = writeln!(
            x,
            r#"    <ssv:Parameter name="{p}">{value}</ssv:Parameter>"#
        );
    }
    let _ = writeln!(x, "  </ssv:Parameters>");
    let used: Vec<&str> = parameters
        .iter()
        .filter_map(|p| match p.1 {
            Value::Real(_, u) if !u.is_empty() => Some(u),
            _ => None,
        })
        .collect();
    if !used.is_empty() {
        x.push_str(&units_xml("ssv", &used, "  "));
    }
    let _ = writeln!(x, "</ssv:ParameterSet>");
    x
}

/// One component of the system: its name, FMU, connectors (name, kind, unit) and parameters.
struct Component {
    name: String,
    fmu: String,
    connectors: Vec<(String, &'static str, &'static str)>,
    parameters: Vec<Parameter>,
}

/// A connection from a component's connector to another's.
type Connection = ((String, String), (String, String));

fn link(from: (&str, &str), to: (&str, &str)) -> Connection {
    (
        (from.0.to_string(), from.1.to_string()),
        (to.0.to_string(), to.1.to_string()),
    )
}

/// Surface `code`'s loop through the aircraft: its command to the actuator, the actuator's
/// deflection back.
fn surface_loop(code: &str) -> [Connection; 2] {
    [
        link(
            ("aircraft", &format!("command_{code}")),
            (code, "deflection_command"),
        ),
        link(
            (code, "deflection"),
            ("aircraft", &format!("deflection_{code}")),
        ),
    ]
}

/// The roll-turn's system: its components and connections (from, to), each end
/// (component, connector).
struct System {
    components: Vec<Component>,
    connections: Vec<Connection>,
    stop_s: f64,
}

/// The roll-turn's system with `actuator` on the elevons.
fn system(resources: &Path, actuator: &str) -> Result<System, String> {
    let scenario = RollTurn::load(&resources.join(SCENARIO))?;
    let data = AircraftData::load(&resources.join(&scenario.aircraft))?;
    let fmu = format!("resources/{actuator}.fmu");
    let mut aircraft = Component {
        name: "aircraft".into(),
        fmu: "resources/aircraft.fmu".into(),
        connectors: vec![],
        parameters: vec![
            ("trim_mach", Value::Real(scenario.mach, "")),
            ("trim_altitude", Value::Real(scenario.altitude_m, "m")),
            ("canard_ratio", Value::Real(scenario.canard_ratio, "")),
            ("internal_step", Value::Real(scenario.step_s, "s")),
            ("hold_before", Value::Real(HOLD_S, "s")),
            ("other_surfaces", Value::Integer(0)),
        ],
    };
    for o in ["roll", "altitude", "load_factor"] {
        aircraft.connectors.push((
            o.into(),
            "output",
            if o == "altitude" {
                "m"
            } else if o == "roll" {
                "rad"
            } else {
                ""
            },
        ));
    }
    let mut components = Vec::new();
    let mut connections = Vec::new();
    for s in Surface::ELEVONS {
        let code = s.code();
        for (c, kind, unit) in [
            (format!("command_{code}"), "output", "rad"),
            (format!("hinge_moment_{code}"), "output", "N.m"),
            (format!("deflection_{code}"), "input", "rad"),
        ] {
            aircraft.connectors.push((c, kind, unit));
        }
        components.push(Component {
            name: code.into(),
            fmu: fmu.clone(),
            connectors: vec![
                ("deflection_command".into(), "input", "rad"),
                ("hinge_moment".into(), "input", "N.m"),
                ("deflection".into(), "output", "rad"),
                ("energy_engine_shaft".into(), "output", "J"),
                ("engine_shaft_power".into(), "output", "W"),
            ],
            parameters: vec![(
                "surface_inertia",
                Value::Real(data.hinge_inertia_kg_m2(s), "kg.m2"),
            )],
        });
        // command and deflection as every surface's, the hinge moment between them
        let [command, deflection] = surface_loop(code);
        connections.push(command);
        connections.push(link(
            ("aircraft", &format!("hinge_moment_{code}")),
            (code, "hinge_moment"),
        ));
        connections.push(deflection);
    }
    let ideal = &data.ideal_actuator;
    for s in OTHERS {
        let code = s.code();
        let sd = data.surface(s);
        aircraft
            .connectors
            .push((format!("command_{code}"), "output", "rad"));
        aircraft
            .connectors
            .push((format!("deflection_{code}"), "input", "rad"));
        components.push(Component {
            name: code.into(),
            fmu: "resources/ideal.fmu".into(),
            connectors: vec![
                ("deflection_command".into(), "input", "rad"),
                ("deflection".into(), "output", "rad"),
            ],
            parameters: vec![
                ("bandwidth", Value::Real(ideal.bandwidth_rad_s, "1/s")),
                ("delay", Value::Real(ideal.delay_s, "s")),
                (
                    "rate_limit",
                    Value::Real(sd.rate_limit_deg_s.to_radians(), "rad/s"),
                ),
                (
                    "deflection_min",
                    Value::Real(sd.min_deg.to_radians(), "rad"),
                ),
                (
                    "deflection_max",
                    Value::Real(sd.max_deg.to_radians(), "rad"),
                ),
            ],
        });
        connections.extend(surface_loop(code));
    }
    components.insert(0, aircraft);
    Ok(System {
        components,
        connections,
        stop_s: HOLD_S + scenario.duration_s,
    })
}

/// The system structure description (`SystemStructure.ssd`).
fn ssd(name: &str, s: &System) -> String {
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="{name}" generationTool="vsdeha ssp">"#
    );
    let _ = writeln!(x, r#"  <ssd:System name="{name}">"#);
    let _ = writeln!(x, "    <ssd:Elements>");
    for c in &s.components {
        let _ = writeln!(
            x,
            r#"      <ssd:Component name="{}" type="application/x-fmu-sharedlibrary" source="{}">"#,
            c.name, c.fmu
        );
        let _ = writeln!(x, "        <ssd:Connectors>");
        for (n, kind, unit) in &c.connectors {
            let real = if unit.is_empty() {
                "<ssc:Real/>".to_string()
            } else {
                format!(r#"<ssc:Real unit="{unit}"/>"#)
            };
            let _ = writeln!(
                x,
                r#"          <ssd:Connector name="{n}" kind="{kind}">{real}</ssd:Connector>"#
            );
        }
        let _ = writeln!(x, "        </ssd:Connectors>");
        let _ = writeln!(x, "        <ssd:ParameterBindings>");
        let _ = writeln!(
            x,
            r#"          <ssd:ParameterBinding type="application/x-ssp-parameter-set" source="resources/{}.ssv"/>"#,
            c.name
        );
        let _ = writeln!(x, "        </ssd:ParameterBindings>");
        let _ = writeln!(x, "      </ssd:Component>");
    }
    let _ = writeln!(x, "    </ssd:Elements>");
    let _ = writeln!(x, "    <ssd:Connections>");
    for ((a, ac), (b, bc)) in &s.connections {
        let _ = writeln!(
            x,
            r#"      <ssd:Connection startElement="{a}" startConnector="{ac}" endElement="{b}" endConnector="{bc}"/>"#
        );
    }
    let _ = writeln!(x, "    </ssd:Connections>");
    let _ = writeln!(x, "  </ssd:System>");
    let used: Vec<&str> = UNITS.iter().map(|u| u.0).collect();
    x.push_str(&units_xml("ssd", &used, "  "));
    let _ = writeln!(
        x,
        r#"  <ssd:DefaultExperiment startTime="0.0" stopTime="{:?}"/>"#,
        s.stop_s
    );
    let _ = writeln!(x, "</ssd:SystemStructureDescription>");
    x
}

/// Writes `out/roll-turn-<actuator>.ssp` (the FMUs packaged with the library in force);
/// returns its path.
pub fn write(resources: &Path, actuator: &str, out: &Path) -> Result<PathBuf, String> {
    if vsdeha::fmi::model_by_identifier(actuator).is_none() {
        return Err(format!(
            "--actuator {actuator}: not an actuator this project packages ({})",
            crate::package::identifiers().join(", ")
        ));
    }
    let name = format!("roll-turn-{actuator}");
    let s = system(resources, actuator)?;
    // the FMUs packaged into a folder of this process's own, removed after
    let staging = out.join(format!(".{name}-{}", std::process::id()));
    let path = out.join(format!("{name}.ssp"));
    let written = stage_fmus(resources, actuator, &staging).and_then(|fmus| {
        crate::package::write_zip(&path, |add| {
            add("SystemStructure.ssd", ssd(&name, &s).as_bytes())?;
            for c in &s.components {
                add(
                    &format!("resources/{}.ssv", c.name),
                    ssv(&c.name, &c.parameters).as_bytes(),
                )?;
            }
            for f in &fmus {
                let bytes = std::fs::read(f).map_err(|e| format!("{}: {e}", f.display()))?;
                let entry = f.file_name().and_then(|n| n.to_str()).unwrap_or_default();
                add(&format!("resources/{entry}"), &bytes)?;
            }
            Ok(())
        })
    });
    let _ = std::fs::remove_dir_all(&staging);
    written.map(|()| path)
}

/// The SSP's FMUs, packaged into `staging`: the aircraft, ADMIRE's actuator and `actuator`'s.
fn stage_fmus(resources: &Path, actuator: &str, staging: &Path) -> Result<Vec<PathBuf>, String> {
    let mut ids = vec!["aircraft", "ideal"];
    if actuator != "ideal" {
        ids.push(actuator);
    }
    crate::package::package_named(&ids, resources, staging, None)
}

pub fn run(resources: &Path, a: SspArgs) -> Result<(), String> {
    std::fs::create_dir_all(&a.out).map_err(|e| format!("{}: {e}", a.out.display()))?;
    let path = write(resources, &a.actuator, &a.out)?;
    println!("wrote {}", path.display());
    Ok(())
}
