//! Elevon actuators that are FMI 2.0 co-simulation FMUs with the surface-actuator interface
//! (README: inputs `deflection_command` (rad) and `hinge_moment` (N·m), outputs `deflection`
//! (rad), `electrical_power`, `energy_electrical`, `energy_hydraulic_input` …), loaded with the
//! `fmi` crate, one instance per elevon. Variables are found by name.

use aircraft::flight::{ActuatorEnergy, ElevonActuators};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::schema::fmi2::ScalarVariableElement;
use fmi::traits::FmiImport;
use std::path::Path;

/// Value references of the interface, looked up by name in the model description.
#[derive(Debug, Clone, Copy)]
struct Refs {
    command: u32,
    hinge: u32,
    deflection: u32,
    power: u32,
    energy_electrical: u32,
    energy_hydraulic: u32,
    /// the engine-shaft outputs, where the FMU has them (a third-party one may not): energy,
    /// power, returned, heat into fluid and into electronics
    boundary: Option<[u32; 7]>,
    /// the fault interface, where the FMU has it: fault, fault_severity, actuator_mode,
    /// fault_detected_time, monitor_largest_lag
    fault: Option<[u32; 5]>,
}

/// The fault interface's variables, in the order of `Refs::fault`.
const FAULT: [&str; 5] = [
    "fault",
    "fault_severity",
    "actuator_mode",
    "fault_detected_time",
    "monitor_largest_lag",
];

/// What one instance reports of its faults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaultReport {
    /// 0 active, 1 degraded, 2 damped, 3 locked
    pub mode: i32,
    /// the FMU's time at detection, s (None while none was)
    pub detected_at_s: Option<f64>,
    pub monitor_largest_lag_m: f64,
}

/// The engine-shaft outputs read when an FMU has them all, in the order of `Refs::boundary`.
const BOUNDARY: [&str; 7] = [
    "energy_engine_shaft",
    "engine_shaft_power",
    "energy_returned",
    "heat_fluid",
    "heat_electronics",
    "energy_bus_drawn",
    "energy_pump_delivered",
];

/// One instance to make: its name, its surface's inertia about the hinge line (kg·m², set where
/// the FMU has `surface_inertia`), and the command (rad) and hinge moment (N·m) it is held at
/// through the pre-roll.
#[derive(Debug, Clone, Copy)]
pub struct InstanceStart<'a> {
    pub name: &'a str,
    pub surface_inertia_kg_m2: f64,
    pub command_rad: f64,
    pub hinge_moment_nm: f64,
}

pub struct FmuElevons {
    // instances borrow the import's unpacked files: keep it alive after them
    instances: Vec<InstanceCS>,
    _import: Fmi2Import,
    refs: Refs,
    time_s: f64,
    /// cumulative energies at the end of the pre-roll: electrical, hydraulic, then the
    /// boundary's (engine shaft, -, returned, heat fluid, heat electronics, bus, pump)
    baseline: Vec<[f64; 9]>,
    /// the engine-shaft parameters, where the FMU has them
    pub boundary_parameters: Option<crate::standby::BoundaryParameters>,
}

impl FmuElevons {
    /// Loads the FMU, makes four instances, gives each its surface's inertia about the hinge
    /// line (kg·m², where the FMU has `surface_inertia`), then sets `parameters` (Real
    /// parameters by name) on each, and holds each at its initial command for `preroll_s` (the
    /// aircraft is frozen meanwhile), so the flight starts from rest. Energies are counted
    /// from the end of the pre-roll.
    pub fn new(
        fmu: &Path,
        parameters: &[(String, f64)],
        surface_inertias_kg_m2: [f64; 4],
        initial_commands: [f64; 4],
        initial_hinge: [f64; 4],
        dt: f64,
        preroll_s: f64,
    ) -> Result<Self, String> {
        let starts: Vec<InstanceStart> = ["LOE", "LIE", "RIE", "ROE"]
            .iter()
            .enumerate()
            .map(|(k, &name)| InstanceStart {
                name,
                surface_inertia_kg_m2: surface_inertias_kg_m2[k],
                command_rad: initial_commands[k],
                hinge_moment_nm: initial_hinge[k],
            })
            .collect();
        Self::named(fmu, parameters, &starts, dt, preroll_s)
    }

    /// As [`FmuElevons::new`], the four elevons held at `flight`'s trim: its commands and the
    /// hinge moments there, each surface's inertia from the aircraft's data.
    pub fn at_trim(
        fmu: &Path,
        parameters: &[(String, f64)],
        flight: &aircraft::flight::Flight,
        dt: f64,
        preroll_s: f64,
    ) -> Result<Self, String> {
        use aircraft::Surface;
        let trim = &flight.trim.surfaces;
        let h = flight.aircraft.hinge_moments(trim);
        let data = &flight.aircraft.data;
        Self::new(
            fmu,
            parameters,
            Surface::ELEVONS.map(|s| data.hinge_inertia_kg_m2(s)),
            Surface::ELEVONS.map(|s| trim.get(s)),
            Surface::ELEVONS.map(|s| h.get(s)),
            dt,
            preroll_s,
        )
    }

    /// As [`FmuElevons::new`], one instance per start (a bench of one actuator, say).
    pub fn named(
        fmu: &Path,
        parameters: &[(String, f64)],
        starts: &[InstanceStart],
        dt: f64,
        preroll_s: f64,
    ) -> Result<Self, String> {
        let import: Fmi2Import =
            fmi::import::from_path(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        let md = import.model_description();
        let variable = |name: &str| md.model_variables.variables.iter().find(|v| v.name == name);
        let find = |name: &str| variable(name).map(|v| v.value_reference);
        // every variable the harness reads; a missing one is named, all at once
        let required = [
            "deflection_command",
            "hinge_moment",
            "deflection",
            "electrical_power",
            "energy_electrical",
            "energy_hydraulic_input",
        ];
        let missing: Vec<&str> = required
            .iter()
            .copied()
            .filter(|n| find(n).is_none())
            .collect();
        if !missing.is_empty() {
            return Err(format!(
                "{}: the FMU lacks {} of the surface-actuator interface (README, \"The surface-actuator interface\")",
                fmu.display(),
                missing.join(", ")
            ));
        }
        // a parameter is set as the type the FMU declares it (an Integer's value whole)
        let mut parameter_refs = Vec::new();
        for (name, value) in parameters {
            let v = variable(name)
                .ok_or_else(|| format!("{}: the FMU has no parameter '{name}'", fmu.display()))?;
            let integer = matches!(v.elem, ScalarVariableElement::Integer(_));
            if integer && (value.fract() != 0.0 || value.abs() > f64::from(i32::MAX)) {
                return Err(format!(
                    "{}: parameter '{name}' is an Integer, {value} is not a whole number",
                    fmu.display()
                ));
            }
            parameter_refs.push((v.value_reference, *value, integer));
        }
        // a third-party FMU may not take the surface's inertia: it then moves what it models
        let inertia_ref = find("surface_inertia");
        let need = |name: &str| find(name).unwrap_or_default();
        let refs = Refs {
            command: need("deflection_command"),
            hinge: need("hinge_moment"),
            deflection: need("deflection"),
            power: need("electrical_power"),
            energy_electrical: need("energy_electrical"),
            energy_hydraulic: need("energy_hydraulic_input"),
            boundary: BOUNDARY
                .iter()
                .map(|n| find(n))
                .collect::<Option<Vec<u32>>>()
                .map(|v| [v[0], v[1], v[2], v[3], v[4], v[5], v[6]]),
            fault: FAULT
                .iter()
                .map(|n| find(n))
                .collect::<Option<Vec<u32>>>()
                .map(|v| [v[0], v[1], v[2], v[3], v[4]]),
        };
        let parameter_names = [
            "generator_efficiency",
            "pump_standby_power",
            "pump_rated_efficiency",
            "pump_rated_flow",
            "pump_outlet_pressure",
            "pump_actuators_sharing_standby",
        ];
        let boundary_refs: Vec<(&str, Option<u32>)> =
            parameter_names.iter().map(|n| (*n, find(n))).collect();
        let mut instances = Vec::new();
        for &InstanceStart {
            name,
            surface_inertia_kg_m2: inertia,
            ..
        } in starts
        {
            let mut inst = import
                .instantiate_cs(name, false, true)
                .map_err(|e| format!("{}: instantiating {name}: {e}", fmu.display()))?;
            Common::setup_experiment(&mut inst, None, 0.0, None)
                .map_err(|e| format!("{name}: setup: {e:?}"))?;
            if let Some(r) = inertia_ref {
                inst.set_real(&[r], &[inertia])
                    .map_err(|e| format!("{name}: surface_inertia = {inertia}: {e:?}"))?;
            }
            for &(r, v, integer) in &parameter_refs {
                let set = if integer {
                    inst.set_integer(&[r], &[v as i32])
                } else {
                    inst.set_real(&[r], &[v])
                };
                set.map_err(|e| format!("{name}: setting parameter {r} = {v}: {e:?}"))?;
            }
            Common::enter_initialization_mode(&mut inst).map_err(|e| format!("{name}: {e:?}"))?;
            Common::exit_initialization_mode(&mut inst).map_err(|e| format!("{name}: {e:?}"))?;
            instances.push(inst);
        }
        let mut s = FmuElevons {
            instances,
            _import: import,
            refs,
            time_s: 0.0,
            baseline: vec![[0.0; 9]; starts.len()],
            boundary_parameters: None,
        };
        let n = (preroll_s / dt).round() as usize;
        let mut out = vec![0.0; starts.len()];
        let initial_commands: Vec<f64> = starts.iter().map(|s| s.command_rad).collect();
        let initial_hinge: Vec<f64> = starts.iter().map(|s| s.hinge_moment_nm).collect();
        for _ in 0..n {
            s.step_all(dt, &initial_commands, &initial_hinge, &mut out)?;
        }
        for k in 0..starts.len() {
            let v = s.read_energies(k)?;
            s.baseline[k] = [v[1], v[2], v[3], 0.0, v[5], v[6], v[7], v[8], v[9]];
        }
        let find = |name: &str| {
            boundary_refs
                .iter()
                .find(|(n, _)| *n == name)
                .and_then(|(_, r)| *r)
        };
        s.boundary_parameters = s.read_boundary_parameters(&find);
        Ok(s)
    }

    /// The generator's efficiency and the central pump's parameters (standby, rated
    /// efficiency, rated flow, actuators sharing, outlet pressure), read from the first
    /// instance; None for an FMU without them.
    fn read_boundary_parameters(
        &mut self,
        find: &dyn Fn(&str) -> Option<u32>,
    ) -> Option<crate::standby::BoundaryParameters> {
        let inst = &mut self.instances[0];
        let mut one = |name: &str| {
            let r = find(name)?;
            let mut v = [0.0];
            inst.get_real(&[r], &mut v).ok()?;
            Some(v[0])
        };
        let generator_efficiency = one("generator_efficiency")?;
        let pump = match (
            one("pump_standby_power"),
            one("pump_rated_efficiency"),
            one("pump_rated_flow"),
            one("pump_outlet_pressure"),
        ) {
            (Some(standby_w), Some(rated_efficiency), Some(rated_flow_m3_s), Some(pressure_pa)) => {
                let r = find("pump_actuators_sharing_standby")?;
                let mut k = [0];
                inst.get_integer(&[r], &mut k).ok()?;
                Some(crate::standby::PumpParameters {
                    standby_w,
                    rated_efficiency,
                    rated_flow_m3_s,
                    sharing: k[0].max(1) as u32,
                    pressure_pa,
                })
            }
            _ => None,
        };
        Some(crate::standby::BoundaryParameters {
            generator_efficiency,
            pump,
        })
    }

    /// Steps every instance by `dt` with its command and hinge moment; writes the deflections.
    pub fn step_all(
        &mut self,
        dt: f64,
        commands: &[f64],
        hinge: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let r = self.refs;
        for (k, inst) in self.instances.iter_mut().enumerate() {
            inst.set_real(&[r.command, r.hinge], &[commands[k], hinge[k]])
                .map_err(|e| {
                    format!(
                        "elevon {k}: set_real: {e:?}: an input beyond its range (command {:.4} rad, hinge moment {:.0} N·m)",
                        commands[k], hinge[k]
                    )
                })?;
            inst.do_step(self.time_s, dt, true)
                .map_err(|e| format!("elevon {k}: do_step at {} s: {e:?}", self.time_s))?;
            let mut d = [0.0];
            inst.get_real(&[r.deflection], &mut d)
                .map_err(|e| format!("elevon {k}: get_real: {e:?}"))?;
            out[k] = d[0];
        }
        self.time_s += dt;
        Ok(())
    }

    /// The FMU's time, s (the flight's plus the pre-roll).
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Puts fault `fault` (the FMU's enumeration, 0 none) of `severity` in force on instance `k`.
    pub fn set_fault(&mut self, k: usize, fault: i32, severity: f64) -> Result<(), String> {
        let r = self
            .refs
            .fault
            .ok_or("the FMU has no fault interface (fault, fault_severity, actuator_mode)")?;
        let inst = &mut self.instances[k];
        inst.set_real(&[r[1]], &[severity])
            .map_err(|e| format!("elevon {k}: fault_severity {severity}: {e:?}"))?;
        inst.set_integer(&[r[0]], &[fault])
            .map_err(|e| format!("elevon {k}: fault {fault}: {e:?}"))?;
        Ok(())
    }

    /// What instance `k` reports of its faults.
    pub fn fault_report(&mut self, k: usize) -> Result<FaultReport, String> {
        let r = self.refs.fault.ok_or("the FMU has no fault interface")?;
        let inst = &mut self.instances[k];
        let mut mode = [0];
        inst.get_integer(&[r[2]], &mut mode)
            .map_err(|e| format!("elevon {k}: get_integer: {e:?}"))?;
        let mut v = [0.0; 2];
        inst.get_real(&[r[3], r[4]], &mut v)
            .map_err(|e| format!("elevon {k}: get_real: {e:?}"))?;
        Ok(FaultReport {
            mode: mode[0],
            detected_at_s: (v[0] >= 0.0).then_some(v[0]),
            monitor_largest_lag_m: v[1],
        })
    }

    /// Power and energies of instance `k` since the pre-roll.
    pub fn energy(&mut self, k: usize) -> Result<ActuatorEnergy, String> {
        let has_boundary = self.refs.boundary.is_some();
        let v = self.read_energies(k)?;
        let b = self.baseline[k];
        let since = |i: usize| has_boundary.then(|| v[i + 1] - b[i]);
        Ok(ActuatorEnergy {
            power_w: Some(v[0]),
            electrical_j: Some(v[1] - b[0]),
            hydraulic_j: Some(v[2] - b[1]),
            engine_shaft_j: since(2),
            engine_shaft_power_w: has_boundary.then_some(v[4]),
            returned_j: since(4),
            heat_fluid_j: since(5),
            heat_electronics_j: since(6),
            bus_drawn_j: since(7),
            pump_delivered_j: since(8),
        })
    }

    /// Power, the two cumulative energies and the boundary's outputs (zero without them) of
    /// elevon `k`, in one call.
    fn read_energies(&mut self, k: usize) -> Result<[f64; 10], String> {
        let r = self.refs;
        let mut v = [0.0; 10];
        // one call, no allocation per sample: the interface's three, then the boundary's seven
        let b = r.boundary.unwrap_or_default();
        let refs = [
            r.power,
            r.energy_electrical,
            r.energy_hydraulic,
            b[0],
            b[1],
            b[2],
            b[3],
            b[4],
            b[5],
            b[6],
        ];
        let n = if r.boundary.is_some() { refs.len() } else { 3 };
        self.instances[k]
            .get_real(&refs[..n], &mut v[..n])
            .map_err(|e| format!("elevon {k}: get_real: {e:?}"))?;
        Ok(v)
    }
}

impl ElevonActuators for FmuElevons {
    fn step(
        &mut self,
        _t: f64,
        dt: f64,
        commands: &[f64; 4],
        hinge: &[f64; 4],
    ) -> Result<[f64; 4], String> {
        let mut out = [0.0; 4];
        self.step_all(dt, commands, hinge, &mut out)?;
        Ok(out)
    }

    /// Powers and energies since the pre-roll.
    fn energies(&mut self) -> Result<[ActuatorEnergy; 4], String> {
        let mut e = [ActuatorEnergy::default(); 4];
        for (k, e) in e.iter_mut().enumerate() {
            *e = self.energy(k)?;
        }
        Ok(e)
    }
}
