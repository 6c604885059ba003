//! The VSDEHA's signals for time series: names with their SI unit, and values.

use super::*;

impl Vsdeha {
    /// Names of the signals [`Vsdeha::signal_values`] gives, each with its SI unit.
    pub fn signal_names(&self) -> Vec<String> {
        let mut v: Vec<String> = [
            "time_s",
            "position_m",
            "velocity_m_s",
            "pressure_extend_pa",
            "pressure_retract_pa",
            "pressure_supply_pa",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        for k in 0..self.n_units() {
            v.push(format!("pressure_unit{}_pa", k + 1));
        }
        for k in 0..self.n_units() {
            v.push(format!("flow_unit{}_m3_s", k + 1));
        }
        for s in [
            "speed_rad_s",
            "speed_command_rad_s",
            "active_units",
            "flow_demand_m3_s",
            "locked",
            "assistive_load",
            "valve_supply_extend",
            "valve_supply_retract",
            "valve_return_extend",
            "valve_return_retract",
            "valve_brake_extend",
            "valve_brake_retract",
            "pump_torque_nm",
            "electrical_power_w",
            "energy_electrical_j",
            "energy_shaft_j",
            "energy_dhp_hydraulic_j",
            "energy_cylinder_hydraulic_j",
            "energy_cylinder_mechanical_j",
            "energy_gross_electrical_j",
            "energy_gross_shaft_j",
            "energy_gross_dhp_hydraulic_j",
            "energy_gross_cylinder_hydraulic_j",
            "energy_gross_cylinder_mechanical_j",
        ] {
            v.push(s.to_string());
        }
        v
    }

    /// Present values of the signals named by [`Vsdeha::signal_names`].
    pub fn signal_values(&self, out: &mut Vec<f64>) {
        let s = &self.state;
        out.extend_from_slice(&[
            s.time_s,
            s.circuit.position_m,
            s.circuit.velocity_m_s,
            s.extend_pressure_pa(),
            s.retract_pressure_pa(),
            s.supply_pressure_pa(),
        ]);
        out.extend_from_slice(s.unit_pressures_pa());
        out.extend_from_slice(&s.unit_flow_m3_s);
        out.extend_from_slice(&[
            self.speed_rad_s(),
            s.speed_command_rad_s,
            s.active_units as f64,
            s.demand.0,
            s.demand.1 as u8 as f64,
            s.assistive as u8 as f64,
        ]);
        for v in &s.manifold_valves {
            out.push(v.opening());
        }
        let e = &s.energy;
        out.extend_from_slice(&[s.pump_torque_nm, s.electrical_power_w]);
        out.extend_from_slice(&e.stages_j());
        out.extend_from_slice(&e.stage_parts().forward_j());
    }
}
