//! The contract between an actuator model and the FMI layer.

/// Base types of FMI 2.0 scalar variables used here.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

impl VarType {
    /// The element name of the model description.
    pub fn as_str(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        }
    }
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// One scalar variable of the model description.
#[derive(Debug, Clone, Copy)]
pub struct Variable {
    pub name: &'static str,
    pub value_reference: u32,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    /// start value (inputs, parameters)
    pub start: Option<f64>,
    /// unit name of the UnitDefinitions (Real only)
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
}

impl Variable {
    pub const fn real(
        name: &'static str,
        vr: u32,
        causality: Causality,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        let (variability, initial) = match causality {
            Causality::Parameter => (Variability::Fixed, Some(Initial::Exact)),
            Causality::Input => (Variability::Continuous, None),
            _ => (Variability::Continuous, None),
        };
        Variable {
            name,
            value_reference: vr,
            var_type: VarType::Real,
            causality,
            variability,
            initial,
            start: None,
            unit: if unit.is_empty() { None } else { Some(unit) },
            display_unit: None,
            min: None,
            max: None,
            description,
        }
    }

    pub const fn integer(
        name: &'static str,
        vr: u32,
        causality: Causality,
        description: &'static str,
    ) -> Self {
        let (variability, initial) = match causality {
            Causality::Parameter => (Variability::Fixed, Some(Initial::Exact)),
            _ => (Variability::Discrete, None),
        };
        Variable {
            var_type: VarType::Integer,
            variability,
            initial,
            ..Self::real(name, vr, causality, "", description)
        }
    }

    pub const fn boolean(
        name: &'static str,
        vr: u32,
        causality: Causality,
        description: &'static str,
    ) -> Self {
        Variable {
            var_type: VarType::Boolean,
            ..Self::integer(name, vr, causality, description)
        }
    }

    pub const fn start(mut self, v: f64) -> Self {
        self.start = Some(v);
        self
    }

    pub const fn display(mut self, unit: &'static str) -> Self {
        self.display_unit = Some(unit);
        self
    }

    pub const fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    /// `value` if it lies within the declared range, else why not.
    pub fn check_range(&self, value: f64) -> Result<f64, String> {
        if self.min.is_some_and(|m| value < m) || self.max.is_some_and(|m| value > m) {
            return Err(format!(
                "'{}' = {value} is outside its range [{}, {}]",
                self.name,
                self.min.unwrap_or(f64::NEG_INFINITY),
                self.max.unwrap_or(f64::INFINITY)
            ));
        }
        Ok(value)
    }

    /// May this variable be set in the given phase?
    pub fn settable(&self, initialized: bool) -> bool {
        match self.causality {
            Causality::Input => true,
            Causality::Parameter => !initialized || self.variability == Variability::Tunable,
            _ => false,
        }
    }
}

/// Unit definitions: name, SI exponents (kg, m, s, A, K, mol, cd, rad), display units
/// (name, factor, offset).
#[derive(Debug, Clone, Copy)]
pub struct UnitDef {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub rad: i32,
    pub display: &'static [(&'static str, f64)],
}

/// Static facts the model description needs besides the variables.
#[derive(Debug, Clone, Copy)]
pub struct ModelInfo {
    pub model_identifier: &'static str,
    pub model_name: &'static str,
    pub guid: &'static str,
    pub description: &'static str,
    pub default_start_s: f64,
    pub default_stop_s: f64,
    pub default_step_s: f64,
    pub log_categories: &'static [(&'static str, &'static str)],
    pub units: &'static [UnitDef],
}

/// Whether a value was taken as given, or clamped into its range (the message says how).
pub type SetOutcome = Result<Option<String>, String>;

/// What a model gives the FMI layer, as an object (one library serves every model, chosen by
/// the GUID at instantiation). Errors are messages for the log.
pub trait FmuModel: Send {
    fn info(&self) -> &'static ModelInfo;
    /// The variable table; parameter start values come from the model's configuration file.
    fn variables(&self) -> &[Variable];

    /// Back to the state right after instantiation (all start values).
    fn reset(&mut self);

    fn get_real(&mut self, vr: u32) -> f64;
    fn get_integer(&mut self, vr: u32) -> i32;
    fn get_boolean(&mut self, vr: u32) -> bool;
    /// The value is finite and the variable settable (checked by the caller); the model checks
    /// its range: `Ok(Some(msg))` when it clamped the value (a warning), `Err` when it refused.
    /// An Integer arrives as its f64, exactly.
    fn set_value(&mut self, vr: u32, var_type: VarType, value: f64) -> SetOutcome;
    fn set_real(&mut self, vr: u32, value: f64) -> SetOutcome {
        self.set_value(vr, VarType::Real, value)
    }
    fn set_integer(&mut self, vr: u32, value: i32) -> SetOutcome {
        self.set_value(vr, VarType::Integer, value as f64)
    }
    /// No model has a settable Boolean.
    fn set_boolean(&mut self, vr: u32, _value: bool) -> SetOutcome {
        Err(format!("value reference {vr} cannot be set"))
    }

    /// Called by fmi2ExitInitializationMode with the start time: build from the parameters.
    fn initialize(&mut self, start_time_s: f64) -> Result<(), String>;
    /// Advances from the model's time by `h` (> 0, finite, checked by the caller). An error
    /// means the step could not be completed (fmi2Discard).
    fn do_step(&mut self, h: f64) -> Result<(), String>;
    fn time_s(&self) -> f64;

    /// Everything needed to continue exactly from here.
    fn save_state(&self) -> Result<Vec<u8>, String>;
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String>;

    /// Its parts as installed under the parameters in force, part by part (what the outputs
    /// `installed_mass` and `installed_volume` sum); None for a model that weighs nothing.
    fn installation(&mut self) -> Option<Result<crate::installation::Installation, String>> {
        None
    }

    /// As [`FmuModel::installation`], weighed by other laws than the FMU's own (a sample of
    /// their ranges).
    fn installation_by(
        &mut self,
        _laws: &crate::installation::InstallationLaws,
    ) -> Option<Result<crate::installation::Installation, String>> {
        None
    }
}

/// One kind of FMU the library exports: its identity, how to make an instance from the FMU's
/// resources folder, and which resource files its package carries.
#[derive(Clone, Copy)]
pub struct ModelKind {
    pub identifier: &'static str,
    /// the model description's facts, the GUID computed from the variable table
    pub info: fn() -> &'static ModelInfo,
    pub instantiate: fn(&std::path::Path) -> Result<Box<dyn FmuModel>, String>,
    /// files under `resources/` that the FMU reads (packaged into its `resources/`)
    pub resources: &'static [&'static str],
    /// the faults its `fault` input puts in force, 1…n in this order
    pub faults: fn() -> &'static [crate::fault::FaultKind],
}

impl ModelKind {
    pub fn guid(&self) -> &'static str {
        (self.info)().guid
    }
}
