//! Writes `modelDescription.xml` (FMI 2.0, co-simulation) from a model's variable table, so the
//! XML and the code cannot disagree; the committed file at the repository root is this output,
//! checked by a test.

use super::model::{Causality, FmuModel, Initial, VarType};
use std::fmt::Write;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Shortest decimal that reads back to the same f64.
fn num(v: f64) -> String {
    format!("{v:?}")
}

pub fn model_description(model: &dyn FmuModel) -> String {
    let info = model.info();
    let vars = model.variables();
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" generationTool="vsdeha-fmu {}" variableNamingConvention="flat" numberOfEventIndicators="0">"#,
        esc(info.model_name),
        esc(info.guid),
        esc(info.description),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
        esc(info.model_identifier),
    );
    let _ = writeln!(x, "  <UnitDefinitions>");
    for u in info.units {
        let mut base = String::new();
        for (k, e) in [
            ("kg", u.kg),
            ("m", u.m),
            ("s", u.s),
            ("A", u.a),
            ("rad", u.rad),
        ] {
            if e != 0 {
                let _ = write!(base, r#" {k}="{e}""#);
            }
        }
        let _ = writeln!(x, r#"    <Unit name="{}">"#, esc(u.name));
        let _ = writeln!(x, "      <BaseUnit{base}/>");
        for (name, factor) in u.display {
            let _ = writeln!(
                x,
                r#"      <DisplayUnit name="{}" factor="{}"/>"#,
                esc(name),
                num(*factor)
            );
        }
        let _ = writeln!(x, "    </Unit>");
    }
    let _ = writeln!(x, "  </UnitDefinitions>");
    let _ = writeln!(x, "  <LogCategories>");
    for (name, d) in info.log_categories {
        let _ = writeln!(
            x,
            r#"    <Category name="{}" description="{}"/>"#,
            esc(name),
            esc(d)
        );
    }
    let _ = writeln!(x, "  </LogCategories>");
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" stepSize="{}"/>"#,
        num(info.default_start_s),
        num(info.default_stop_s),
        num(info.default_step_s)
    );
    let _ = writeln!(x, "  <ModelVariables>");
    let mut outputs = Vec::new();
    for (i, v) in vars.iter().enumerate() {
        let causality = v.causality.as_str();
        let variability = v.variability.as_str();
        let initial = match v.initial {
            Some(Initial::Exact) => r#" initial="exact""#,
            Some(Initial::Calculated) => r#" initial="calculated""#,
            None => "",
        };
        if v.causality == Causality::Output {
            outputs.push(i + 1);
        }
        let _ = writeln!(
            x,
            r#"    <!-- index {} --><ScalarVariable name="{}" valueReference="{}" causality="{causality}" variability="{variability}"{initial} description="{}">"#,
            i + 1,
            esc(v.name),
            v.value_reference,
            esc(v.description)
        );
        let mut attrs = String::new();
        if let Some(u) = v.unit {
            let _ = write!(attrs, r#" unit="{}""#, esc(u));
        }
        if let Some(d) = v.display_unit {
            let _ = write!(attrs, r#" displayUnit="{}""#, esc(d));
        }
        let bound = |m: f64| {
            if v.var_type == VarType::Integer {
                format!("{}", m as i64)
            } else {
                num(m)
            }
        };
        if let Some(m) = v.min {
            let _ = write!(attrs, r#" min="{}""#, bound(m));
        }
        if let Some(m) = v.max {
            let _ = write!(attrs, r#" max="{}""#, bound(m));
        }
        if let Some(s) = v.start {
            let s = match v.var_type {
                VarType::Real => num(s),
                VarType::Integer => format!("{}", s as i64),
                VarType::Boolean => (if s != 0.0 { "true" } else { "false" }).to_string(),
            };
            let _ = write!(attrs, r#" start="{s}""#);
        }
        let tag = v.var_type.as_str();
        let _ = writeln!(x, "      <{tag}{attrs}/>");
        let _ = writeln!(x, "    </ScalarVariable>");
    }
    let _ = writeln!(x, "  </ModelVariables>");
    let _ = writeln!(x, "  <ModelStructure>");
    let _ = writeln!(x, "    <Outputs>");
    for i in &outputs {
        let _ = writeln!(x, r#"      <Unknown index="{i}"/>"#);
    }
    let _ = writeln!(x, "    </Outputs>");
    let _ = writeln!(x, "    <InitialUnknowns>");
    for i in &outputs {
        let _ = writeln!(x, r#"      <Unknown index="{i}"/>"#);
    }
    let _ = writeln!(x, "    </InitialUnknowns>");
    let _ = writeln!(x, "  </ModelStructure>");
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}
