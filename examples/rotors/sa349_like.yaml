# An SA349/2-like rotor on the SAMCEF airframe model, for `cbm flight --coupled` (the rotor-fuselage
# feedback of NASA TM 102794). What is from the sources: 3 blades, R = 5.25 m, solidity 0.0637
# (chord 0.350 m), 387 rpm, shaft -4 deg (TM 102794 Table 1), the flight condition V3106 (Table 2:
# mu 0.37, CT/sigma 0.066, 342 m: ISA density 1.185 kg/m^3, speed of sound 339 m/s) and the airframe
# (examples/airframes/sa349_samcef.yaml, Table 5, 235 kg of rotor in its modes).
# What is ASSUMED (the Grande Vitesse blade's properties are not in the TM): a uniform blade of
# 9 kg/m (three blades 136 kg of the 235 kg rotor mass; the rest is the hub), EI_flap 1.2e5, EI_lag
# 2.5e6, GJ 8e4 N m^2, the mass centre on the axis; a flap hinge at 0.2 m with the lag stiff (the
# Gazelle's hub is rigid in plane), pitch link 5e4 N m/rad; -8 deg linear twist; the built-in
# NACA 0012 in place of the OA209 sections. The answers show what the coupling does, not the
# SA349/2's measured loads.
name: sa349_like
blades: 3
radius: 5.25                 # [m]
hub_radius: 0.2              # [m]
blade:
  stations:
    - {r: 0.0, stiffness: [[3e+08, 0, 0, 0, 0, 0], [0, 4e+07, 0, 0, 0, 0], [0, 0, 4e+07, 0, 0, 0], [0, 0, 0, 80000, 0, 0], [0, 0, 0, 0, 120000, 0], [0, 0, 0, 0, 0, 2.5e+06]], mass: [[9.0, 0, 0, 0, 0, 0], [0, 9.0, 0, 0, 0, 0], [0, 0, 9.0, 0, 0, 0], [0, 0, 0, 0.09, 0, 0], [0, 0, 0, 0, 0.005, 0], [0, 0, 0, 0, 0, 0.085]]}
    - {r: 1.0, stiffness: [[3e+08, 0, 0, 0, 0, 0], [0, 4e+07, 0, 0, 0, 0], [0, 0, 4e+07, 0, 0, 0], [0, 0, 0, 80000, 0, 0], [0, 0, 0, 0, 120000, 0], [0, 0, 0, 0, 0, 2.5e+06]], mass: [[9.0, 0, 0, 0, 0, 0], [0, 9.0, 0, 0, 0, 0], [0, 0, 9.0, 0, 0, 0], [0, 0, 0, 0.09, 0, 0], [0, 0, 0, 0, 0.005, 0], [0, 0, 0, 0, 0, 0.085]]}
root:
  type: articulated
  articulated: {flap_hinge: 0.2, lag_hinge: 0.2, flap_spring: 0, lag_spring: 2e6, pitch_link_stiffness: 5e4, lag_damper: 0}
speed: {rpm: 387.0}
fanplot: {from: 0.2, to: 1.2, steps: 11, modes: 8}
aero:
  chord: {r: [0.0, 1.0], m: [0.35, 0.35]}
  twist: {r: [0.0, 1.0], deg: [4.0, -4.0]}
  root_cutout: 0.2
  airfoils:
    - {r: 0.0, builtin: naca0012}
air: {density: 1.185, speed_of_sound: 339.0}
inflow: {model: pitt_peters}
gravity: 9.81
flight:
  mu: 0.37
  shaft_deg: -4.0
  trim: {type: wind_tunnel, ct: 0.0042}
airframe: ../airframes/sa349_samcef.yaml
