//! The committed modelDescription.xml is what the code's variable table writes, and it parses
//! as FMI 2.0 with the names and value references of the code.

use fmi_schema::fmi2::Fmi2ModelDescription;
use std::str::FromStr;
use vsdeha::fmi::model::FmuModel;
use vsdeha::fmi::model_description::model_description;
use vsdeha::fmi::vsdeha_model::VsdehaFmu;

fn committed() -> String {
    std::fs::read_to_string(
        vsdeha_tests::resources()
            .join("..")
            .join("modelDescription.xml"),
    )
    .unwrap()
}

#[test]
fn committed_xml_is_the_generated_one() {
    assert!(
        committed() == model_description::<VsdehaFmu>(),
        "modelDescription.xml is stale: regenerate with `cargo run --release -- model-description > modelDescription.xml`"
    );
}

#[test]
fn xml_parses_and_matches_the_variable_table() {
    let md = Fmi2ModelDescription::from_str(&committed()).expect("fmi-schema parses it");
    assert_eq!(md.guid, VsdehaFmu::info().guid);
    let cs = md.co_simulation.as_ref().expect("co-simulation");
    assert_eq!(cs.model_identifier, "vsdeha");
    let vars = &md.model_variables.variables;
    assert_eq!(vars.len(), VsdehaFmu::variables().len());
    for (x, v) in vars.iter().zip(VsdehaFmu::variables()) {
        assert_eq!(x.name, v.name);
        assert_eq!(x.value_reference, v.value_reference, "{}", v.name);
    }
    let mut refs: Vec<u32> = VsdehaFmu::variables()
        .iter()
        .map(|v| v.value_reference)
        .collect();
    refs.sort();
    refs.dedup();
    assert_eq!(
        refs.len(),
        VsdehaFmu::variables().len(),
        "value references are unique"
    );
}
