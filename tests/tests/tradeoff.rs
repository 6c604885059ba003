//! The energy–tracking trade-off of each architecture's control (`vsdeha tradeoff`, plan
//! resources/tradeoff/elevon.toml): each data file's energy design is the one the plan's
//! selection rule picks among the points flown (of those meeting the most bench lines, those
//! holding calm level flight the best at every trim the requirement names, the lowest
//! E(1 h)), and where a digital actuator's previous control hunted, the energy design draws
//! less over the hour. (`--mission` on either engine: harness/tests/tradeoff.rs.)

use vsdeha_harness::mission_sweep::{Engine, Where};
use vsdeha_harness::tradeoff::{run, Point, TradeoffArgs};
use vsdeha_tests::resources;

fn points() -> Vec<Point> {
    let out = vsdeha_harness::scratch::path("tradeoff").expect("a scratch folder");
    run(
        &resources(),
        TradeoffArgs {
            plan: resources().join("tradeoff/elevon.toml"),
            actuators: vec![],
            out,
            mission: None,
            on: Where {
                engine: Engine::Local,
                scheduler: None,
                workers: None,
            },
        },
    )
    .expect("the trade-off runs")
}

#[test]
fn every_energy_design_is_its_selection_rule_s_choice_and_saves_over_the_previous_control() {
    let points = points();
    for id in ["vsdeha", "dha", "deha", "eha", "sha"] {
        let of: Vec<&Point> = points.iter().filter(|p| p.actuator == id).collect();
        assert!(of.len() >= 4, "{id}: {} points", of.len());
        let design = of.iter().find(|p| p.is_design).expect("a design point");
        assert!(
            design.chosen_by_rule,
            "{id}: the rule picks {:?}",
            of.iter().find(|p| p.chosen_by_rule).map(|p| &p.name)
        );
        assert_eq!(of.iter().filter(|p| p.chosen_by_rule).count(), 1, "{id}");
    }
    // the hold bands the energy designs replaced hunted through the flight control; holding
    // still costs less (VSDEHA 587.6 → 197.4 kJ over the hour, DEHA 1981.0 → 1237.4)
    for id in ["vsdeha", "deha"] {
        let e = |previous: bool| {
            points
                .iter()
                .find(|p| {
                    p.actuator == id
                        && if previous {
                            p.parameters
                                .iter()
                                .any(|(k, v)| k == "control_design" && *v == 1.0)
                        } else {
                            p.is_design
                        }
                })
                .map(|p| p.energy_1h_j)
                .expect("the point")
        };
        assert!(
            e(false) < 0.8 * e(true),
            "{id}: {} against {}",
            e(false),
            e(true)
        );
    }
}
