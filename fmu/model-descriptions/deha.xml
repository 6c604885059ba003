<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="deha" guid="{ab797772-1804-8b21-f915-d19c9e315180}" description="Digital electro-hydrostatic actuator (Nostrani 2021): three-unit digital pump (1.2/4/11 cm3/rev) on the elevon PMSM at a fixed speed, the four-chamber cylinder of Table 6.9 with regeneration, discrete velocities picked for position control, hydraulic hold between moves" generationTool="vsdeha-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="deha" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000.0"/>
    </Unit>
    <Unit name="m/rad">
      <BaseUnit m="1" rad="-1"/>
      <DisplayUnit name="mm/deg" factor="17.453292519943297"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000.0"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="L" factor="1000.0"/>
    </Unit>
    <Unit name="m2/s">
      <BaseUnit m="2" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="cm2" factor="10000.0"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="instance life cycle"/>
    <Category name="logStatusWarning" description="warnings (values clamped into their range)"/>
    <Category name="logStatusDiscard" description="steps the model could not complete"/>
    <Category name="logStatusError" description="refused calls and bad values"/>
    <Category name="logCalls" description="every call into the FMU"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="3.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 --><ScalarVariable name="deflection_command" valueReference="0" causality="input" variability="continuous" description="surface deflection command, trailing edge down positive; outside [deflection_min, deflection_max] it is clamped (warning)">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 --><ScalarVariable name="hinge_moment" valueReference="1" causality="input" variability="continuous" description="aerodynamic hinge moment on the surface, positive opposing positive deflection; beyond what the actuator resists at the present lever arm the surface blows back through its reliefs; refused beyond twice that">
      <Real unit="N.m" min="-118368.00000000001" max="118368.00000000001" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 --><ScalarVariable name="fault" valueReference="2" causality="input" variability="discrete" description="the fault in force, settable at any time: 0 none; 1 pump_unit_lost: one pump unit delivers nothing: its valve stays at rest (open, the unit recirculating) whatever its command (severity: the unit, 1 to the number of units (smallest first)); 2 valve_stuck_closed: one chamber valve stays closed whatever its command (severity: the valve, 1 to 8 (chamber A–D to the pump line 1–4, to the return 5–8)); 3 valve_stuck_open: one chamber valve stays open whatever its command (severity: the valve, 1 to 8 (chamber A–D to the pump line 1–4, to the return 5–8)); 4 motor_torque_loss: the motor gives only part of its torque limit (a duplex channel or winding lost) (severity: the share of torque left, 0 to 1); 5 inverter_trip: an inverter trips: a simplex motor gives no torque and the shaft coasts; a duplex loses the tripped channel's share (severity: none, 0); 6 sensor_biased: the rod position sensor reads off by a constant (severity: the bias, m at the rod, -0.05 to 0.05); 7 sensor_frozen: the rod position sensor holds the reading it had when the fault began (severity: none, 0) (README &quot;Faults&quot;)">
      <Integer min="0" max="7" start="0"/>
    </ScalarVariable>
    <!-- index 4 --><ScalarVariable name="fault_severity" valueReference="3" causality="input" variability="continuous" description="the fault's size, in the unit its entry in `fault` names (checked against the fault's range when the step runs)">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 5 --><ScalarVariable name="actuator_mode" valueReference="199" causality="output" variability="discrete" description="what the actuator does: 0 its normal loop, 1 a degraded one, 2 damped (chambers joined through a damping orifice, the surface floats), 3 locked (valves shut, the surface held)">
      <Integer/>
    </ScalarVariable>
    <!-- index 6 --><ScalarVariable name="fault_detected_time" valueReference="521" causality="output" variability="continuous" description="when the actuator's monitors detected a fault; -1 while none has been">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 7 --><ScalarVariable name="monitor_largest_lag" valueReference="522" causality="output" variability="continuous" description="the largest lag of the sensed rod behind the in-line monitor's model so far (its threshold is the actuator's fault_reaction.monitor.threshold_m); 0 for an actuator without a monitor">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 8 --><ScalarVariable name="deflection" valueReference="10" causality="output" variability="continuous" description="surface deflection">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 9 --><ScalarVariable name="deflection_rate" valueReference="11" causality="output" variability="continuous" description="surface deflection rate">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 10 --><ScalarVariable name="rod_position" valueReference="12" causality="output" variability="continuous" description="rod position from the retracted end">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 11 --><ScalarVariable name="rod_velocity" valueReference="13" causality="output" variability="continuous" description="rod velocity, extending positive">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 12 --><ScalarVariable name="electrical_power" valueReference="21" causality="output" variability="continuous" description="electrical input power at the actuator's power source (or its stated electrical equivalent)">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 13 --><ScalarVariable name="energy_electrical" valueReference="22" causality="output" variability="continuous" description="cumulative electrical input of the actuator's own motor drive over forward power, what the source delivered (or its stated electrical equivalent; coils and the electronics' housekeeping are in energy_bus_drawn, not here); regenerated energy is not subtracted">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 14 --><ScalarVariable name="energy_hydraulic_input" valueReference="28" causality="output" variability="continuous" description="cumulative hydraulic energy delivered into the actuator's own circuit over forward power (pump output, or drawn from each supply line); what flows back is not subtracted">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 15 --><ScalarVariable name="energy_mechanical_output" valueReference="29" causality="output" variability="continuous" description="cumulative work done on the load">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 16 --><ScalarVariable name="energy_balance_residual" valueReference="27" causality="output" variability="continuous" description="input less outputs, losses and stored energy: the numerics' error">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 17 --><ScalarVariable name="stage_residual_electrical_to_shaft" valueReference="500" causality="output" variability="continuous" description="electrical input less shaft energy, drive losses and stored drive energy, a fraction of the electrical input (0 where the stage is closed by definition: the reduced drive, actuators without a drive)">
      <Real/>
    </ScalarVariable>
    <!-- index 18 --><ScalarVariable name="stage_residual_shaft_to_pump" valueReference="501" causality="output" variability="continuous" description="the drive's shaft energy less what the pump side took, a fraction of the shaft energy (0 without a pump)">
      <Real/>
    </ScalarVariable>
    <!-- index 19 --><ScalarVariable name="stage_residual_pump_to_cylinder" valueReference="502" causality="output" variability="continuous" description="hydraulic input less every valve, line and leakage loss, stored compression, the integration term and the cylinder's hydraulic input, a fraction of the hydraulic input">
      <Real/>
    </ScalarVariable>
    <!-- index 20 --><ScalarVariable name="stage_residual_cylinder_to_load" valueReference="503" causality="output" variability="continuous" description="cylinder hydraulic input less work on the load, friction, end stops, kinetic energy and the piston's integration term, a fraction of the cylinder input">
      <Real/>
    </ScalarVariable>
    <!-- index 21 --><ScalarVariable name="stage_residual_engine_shaft" valueReference="504" causality="output" variability="continuous" description="energy drawn at the engine shaft less the generator's and the central pump's losses, what the bus and the lines delivered and what came back, a fraction of the shaft energy">
      <Real/>
    </ScalarVariable>
    <!-- index 22 --><ScalarVariable name="engine_shaft_power" valueReference="510" causality="output" variability="continuous" description="power drawn from the engine's accessory-gearbox shaft: generator input for the 270 V bus loads (motor drive, coils, the electronics' housekeeping), the engine-driven pump's for the lines">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 23 --><ScalarVariable name="energy_engine_shaft" valueReference="511" causality="output" variability="continuous" description="cumulative energy drawn from the engine shaft (never decreasing: regenerated energy is not credited)">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 24 --><ScalarVariable name="energy_returned" valueReference="512" causality="output" variability="continuous" description="cumulative energy the actuator returned to its supply: regenerated bus energy (burnt in a braking resistor or taken back by the bus, as regeneration_taken_back divides it), flow pushed back into a pressure line">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 25 --><ScalarVariable name="heat_fluid" valueReference="513" causality="output" variability="continuous" description="cumulative heat into the hydraulic fluid: pump, valve, relief, leakage and friction losses, the central pump's and the reducing valve's">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 26 --><ScalarVariable name="heat_electronics" valueReference="514" causality="output" variability="continuous" description="cumulative heat into the electrical machines and electronics: motor and inverter losses, coils, the electronics' housekeeping, the generator, a braking resistor">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 27 --><ScalarVariable name="engine_shaft_peak_power" valueReference="515" causality="output" variability="continuous" description="largest engine-shaft power so far, averaged over 10 ms">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 28 --><ScalarVariable name="heat_fluid_peak_power" valueReference="516" causality="output" variability="continuous" description="largest heat flow into the fluid so far, averaged over 10 ms">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 29 --><ScalarVariable name="heat_electronics_peak_power" valueReference="517" causality="output" variability="continuous" description="largest heat flow into the electronics so far, averaged over 10 ms">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 30 --><ScalarVariable name="energy_bus_drawn" valueReference="518" causality="output" variability="continuous" description="cumulative energy the 270 V bus delivered to the actuator over forward power (what the generator makes for it)">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 31 --><ScalarVariable name="energy_pump_delivered" valueReference="519" causality="output" variability="continuous" description="cumulative hydraulic energy the engine-driven pump delivered into the pressure lines, priced at its own pressure (0 without one); energy_engine_shaft = energy_bus_drawn / generator_efficiency + pump standby + this / the pump's incremental efficiency">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 32 --><ScalarVariable name="energy_stored" valueReference="523" causality="output" variability="continuous" description="energy the actuator holds now, from its state: the fluid's compression ½·V·p²/β in every volume, the kinetic energy of rod, surface and rotors, the machine's magnetic energy, the friction bristles'. With the other energies it closes the first law: energy_engine_shaft = energy_mechanical_output + heat_fluid + heat_electronics + energy_taken_back + energy_to_reservoir + the change of this, to the numerics' error">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 33 --><ScalarVariable name="energy_to_reservoir" valueReference="524" causality="output" variability="continuous" description="cumulative net hydraulic energy handed to the pressurised reservoir: p·q into the return line less p·q the pump inlets draw from it">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 34 --><ScalarVariable name="energy_taken_back" valueReference="525" causality="output" variability="continuous" description="of energy_returned, what the bus took back for other loads (the regeneration_taken_back fraction of the regenerated bus energy; never credited to energy_engine_shaft); the braking resistor burns the rest (then it is in heat_electronics)">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 35 --><ScalarVariable name="installed_mass" valueReference="526" causality="output" variability="continuous" description="the actuator's mass as installed, from the parameters in force by the laws of resources/installation/parts.toml (drive, pump units, valves, manifold, cylinder, reservoir, fluid, electronics and, on the aircraft's lines, its share of the central system and its lines); 0 for ADMIRE's ideal actuator; `vsdeha sizing` prints the parts">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 36 --><ScalarVariable name="installed_volume" valueReference="527" causality="output" variability="continuous" description="the envelope volume of the installed parts, their bounding boxes and cylinders summed (the central system's share included)">
      <Real unit="m3" displayUnit="L"/>
    </ScalarVariable>
    <!-- index 37 --><ScalarVariable name="pump_outlet_pressure" valueReference="509" causality="output" variability="continuous" description="the engine-driven pump's outlet pressure (0 without one)">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- index 38 --><ScalarVariable name="lever_arm" valueReference="300" causality="parameter" variability="fixed" initial="exact" description="rod travel per radian of surface deflection">
      <Real unit="m/rad" min="0.001" max="1.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 39 --><ScalarVariable name="neutral_rod_position" valueReference="301" causality="parameter" variability="fixed" initial="exact" description="rod position at zero deflection">
      <Real unit="m" min="0.0" max="1.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 40 --><ScalarVariable name="deflection_min" valueReference="302" causality="parameter" variability="fixed" initial="exact" description="lower surface limit">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="-0.5235987755982988"/>
    </ScalarVariable>
    <!-- index 41 --><ScalarVariable name="deflection_max" valueReference="303" causality="parameter" variability="fixed" initial="exact" description="upper surface limit">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- index 42 --><ScalarVariable name="surface_inertia" valueReference="520" causality="parameter" variability="fixed" initial="exact" description="the surface's moment of inertia about its hinge line; the rod moves it as a mass of surface_inertia / lever_arm² besides the piston's (the ideal actuator, ADMIRE's lag, moves it without effort)">
      <Real unit="kg.m2" min="0.0" max="1000.0" start="2.0319012"/>
    </ScalarVariable>
    <!-- index 43 --><ScalarVariable name="pressure_a" valueReference="30" causality="output" variability="continuous" description="pressure of chamber A (extends the rod)">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- index 44 --><ScalarVariable name="pressure_b" valueReference="31" causality="output" variability="continuous" description="pressure of chamber B (retracts the rod)">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- index 45 --><ScalarVariable name="pressure_c" valueReference="32" causality="output" variability="continuous" description="pressure of chamber C (extends the rod)">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- index 46 --><ScalarVariable name="pressure_d" valueReference="33" causality="output" variability="continuous" description="pressure of chamber D (retracts the rod)">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- index 47 --><ScalarVariable name="pump_line_pressure" valueReference="34" causality="output" variability="continuous" description="pressure of the line the pump units deliver into">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- index 48 --><ScalarVariable name="pump_speed" valueReference="35" causality="output" variability="continuous" description="shaft speed of motor and pump">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 49 --><ScalarVariable name="pump_flow" valueReference="36" causality="output" variability="continuous" description="delivery of the three units">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- index 50 --><ScalarVariable name="velocity_level" valueReference="37" causality="output" variability="continuous" description="velocity of the selection in use, as the controller estimated it">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 51 --><ScalarVariable name="energy_cylinder_hydraulic" valueReference="38" causality="output" variability="continuous" description="cumulative hydraulic input of the cylinder (eq. 7.4)">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 52 --><ScalarVariable name="energy_shaft" valueReference="39" causality="output" variability="continuous" description="cumulative shaft energy (eq. 7.2)">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 53 --><ScalarVariable name="newton_retries" valueReference="100" causality="output" variability="discrete" description="hydraulic steps whose Newton solve did not converge at first and were retried in halves">
      <Integer/>
    </ScalarVariable>
    <!-- index 54 --><ScalarVariable name="active_units" valueReference="101" causality="output" variability="discrete" description="pump units delivering, bit mask (1: 2.5, 2: 4, 4: 6 cm3/rev); 0 while holding">
      <Integer/>
    </ScalarVariable>
    <!-- index 55 --><ScalarVariable name="chambers_on_pump" valueReference="102" causality="output" variability="discrete" description="chambers on the pump line, bit mask (1 A, 2 B, 4 C, 8 D), the others on the return; -1 while holding">
      <Integer/>
    </ScalarVariable>
    <!-- index 56 --><ScalarVariable name="valve_switches" valueReference="103" causality="output" variability="discrete" description="changes of the selection since the start">
      <Integer/>
    </ScalarVariable>
    <!-- index 57 --><ScalarVariable name="velocity_gain" valueReference="304" causality="parameter" variability="fixed" initial="exact" description="velocity demand per position error">
      <Real unit="1/s" min="0.1" max="500.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 58 --><ScalarVariable name="fixed_speed" valueReference="305" causality="parameter" variability="fixed" initial="exact" description="the motor's fixed speed">
      <Real unit="rad/s" displayUnit="rpm" min="1.0" max="400.0" start="122.0"/>
    </ScalarVariable>
    <!-- index 59 --><ScalarVariable name="hold_tolerance" valueReference="306" causality="parameter" variability="fixed" initial="exact" description="position error inside which the rod is held">
      <Real unit="m" min="1e-6" max="0.01" start="7.5e-6"/>
    </ScalarVariable>
    <!-- index 60 --><ScalarVariable name="piston_mass" valueReference="307" causality="parameter" variability="fixed" initial="exact" description="the piston and rod's own mass (the surface adds surface_inertia / lever_arm²)">
      <Real unit="kg" min="0.1" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 61 --><ScalarVariable name="internal_step" valueReference="308" causality="parameter" variability="fixed" initial="exact" description="internal step of the hydraulic solve">
      <Real unit="s" min="1e-5" max="0.001" start="0.0005"/>
    </ScalarVariable>
    <!-- index 62 --><ScalarVariable name="motor_model" valueReference="401" causality="parameter" variability="fixed" initial="exact" description="0: 2nd-order speed response with Annex B loss tables; 1: Krause dq induction machine with IFOC (the bench's); 2: the PMSM sized for the elevon under FOC on a SiC inverter; each coupled">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- index 63 --><ScalarVariable name="energy_gross_electrical" valueReference="40" causality="output" variability="continuous" description="electrical input over positive power only (eq. 7.1, gross)">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 64 --><ScalarVariable name="energy_gross_shaft" valueReference="41" causality="output" variability="continuous" description="shaft energy over positive power only (eq. 7.2, gross)">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 65 --><ScalarVariable name="energy_gross_pump_hydraulic" valueReference="42" causality="output" variability="continuous" description="pump hydraulic output over positive power only (eq. 7.3, gross)">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 66 --><ScalarVariable name="energy_gross_cylinder_hydraulic" valueReference="43" causality="output" variability="continuous" description="cylinder hydraulic input over positive power only (eq. 7.4, gross): an assistive load's return not subtracted">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 67 --><ScalarVariable name="energy_gross_cylinder_mechanical" valueReference="44" causality="output" variability="continuous" description="work on the load over positive power only (eq. 7.5, gross)">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 68 --><ScalarVariable name="motor_channels" valueReference="421" causality="parameter" variability="fixed" initial="exact" description="1: one winding set on one inverter; 2: a duplex, two winding sets each on its own inverter with half the torque (fault inverter_trip trips one)">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 69 --><ScalarVariable name="generator_efficiency" valueReference="390" causality="parameter" variability="fixed" initial="exact" description="efficiency of the generator that makes the 270 V bus from the engine shaft">
      <Real min="0.5" max="1.0" start="0.9"/>
    </ScalarVariable>
    <!-- index 70 --><ScalarVariable name="regeneration_taken_back" valueReference="394" causality="parameter" variability="fixed" initial="exact" description="of the energy the actuator regenerates into the bus, the fraction the bus takes back for other loads (reported as energy_taken_back, never credited); a braking resistor burns the rest">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 --><ScalarVariable name="housekeeping_power" valueReference="395" causality="parameter" variability="fixed" initial="exact" description="what the actuator's electronics (controller, sensors, gate drives) draw from the bus whenever powered">
      <Real unit="W" min="0.0" max="1000.0" start="12.0"/>
    </ScalarVariable>
    <!-- index 72 --><ScalarVariable name="numerics" valueReference="402" causality="parameter" variability="fixed" initial="exact" description="0: fast, a steady hold (valves resting, rod still, drive steady) advanced in one implicit step when anything changes or after 10 ms; 1: the reference, every internal step solved (valves at 50 us, the drive's RK4, the hydraulics at the internal step)">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 73 --><ScalarVariable name="motor_free_run_loss_scale" valueReference="316" causality="parameter" variability="fixed" initial="exact" description="scales the motor's free-run loss as its data file writes it: the PMSM's speed-dependent β and γ, the dq induction machine's friction and windage (the reduced model's loss tables are not scaled)">
      <Real min="0.1" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 74 --><ScalarVariable name="motor_rotor_inertia_scale" valueReference="317" causality="parameter" variability="fixed" initial="exact" description="scales the motor rotor's inertia as its data file writes it (the pump units' on the same shaft is not scaled)">
      <Real min="0.1" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 75 --><ScalarVariable name="unit_no_load_loss_scale" valueReference="318" causality="parameter" variability="fixed" initial="exact" description="scales the gear units' no-load losses (the viscous and Coulomb terms of their torque, eq. 4.10) as the units file writes them">
      <Real min="0.1" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 76 --><ScalarVariable name="release_tolerance" valueReference="312" causality="parameter" variability="fixed" initial="exact" description="a held rod is released once its error leaves this band (hysteresis); 0: the hold band itself">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.01" start="3e-5"/>
    </ScalarVariable>
    <!-- index 77 --><ScalarVariable name="hold_speed" valueReference="313" causality="parameter" variability="fixed" initial="exact" description="the motor's speed once a hold has lasted spin_down_after; 0: the fixed speed always">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" max="400.0" start="31.4"/>
    </ScalarVariable>
    <!-- index 78 --><ScalarVariable name="spin_down_after" valueReference="314" causality="parameter" variability="fixed" initial="exact" description="how long a hold lasts before the motor slows to hold_speed">
      <Real unit="s" min="0.0" max="3600.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 79 --><ScalarVariable name="degraded_release_tolerance" valueReference="315" causality="parameter" variability="fixed" initial="exact" description="the release band once a valve is flagged stuck; 0: the healthy one">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.01" start="0.0002"/>
    </ScalarVariable>
    <!-- index 80 --><ScalarVariable name="control_design" valueReference="403" causality="parameter" variability="fixed" initial="exact" description="0: the energy design (README, Control designed for energy); 1: the control it replaced, as it was (the other control parameters then do not apply)">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
