# UH-60A-like articulated rotor for the dynamics (FORMATS.md section 6, issue 4): the composite blade
# of layups/uh60a_blade.yaml (sections at 0.25R, 0.40R, 0.82R, 0.93R, 1.0R, meshed by libcbm and
# solved by libbeam when the rotor file is read) on an articulated hub, 4 blades, R = 8.18 m,
# coincident flap and lag hinges at 0.381 m (e = 0.0466R, the UH-60A elastomeric bearing), 258 rpm
# (Omega = 27.02 rad/s). In-vacuo modes; VALIDATION.md part C gives the plausibility bands.
#
# Inboard of 0.25R the blade is not a layup but the root end (cuff and spar root), so its properties
# are given here as `inboard_stations` (VABS order, about the pitch axis, r = r/R like the SONATA
# positions; libdyn maps both onto the structural blade from the hinge, 0.381 m, to the tip). They are
# the UH-60A's published properties there (NASA CR-166155 as transcribed by SONATA: mass, flap and
# chord EI (the DYMORE deck's conversion), GJ, torsional inertia about the c.g. and c.g. offset, as
# steps), written by scripts/uh60a_published_blade.py --inboard; its header lists what the tables do
# not give and is assumed (EA and shear stiffness synthetic as in the DYMORE deck, the 25/75 split of
# the polar inertia, centres on the pitch axis). Until issue 17 an assumed titanium tube stood here
# (GJ 1.3e6 and 6.5e5 N m^2 against the published 2.9e5 and 1.4e5): 4.5 times the published torsional
# stiffness of the root end, the main reason torsion 1 sat at 5.14/rev.
#
# Pitch link: 84676 N m/rad (1090 ft lb/deg), the UH-60A-like control-system stiffness quoted in
# FORMATS.md (its original source was not found), in series with nothing else (the swashplate and
# servo flexibility are in it). No hinge springs (elastomeric bearing stiffness neglected) and no lag
# damper: part C frequencies are undamped in-vacuo values.
#
# Non-structural mass (the `nonstructural_mass` block at the end): the layups are structure only
# (7.3-8.2 kg/m), a UH-60A blade weighs 118.8 kg, 10.3 kg/m mid-span and 13-17.8 kg/m outboard, with
# its balance and tip weights (Davis, NASA CR-166155, 1981, Tables 13/22; blade mass 118.8 kg, flap
# inertia 2053 kg m^2). The block is that published mass per length minus the modelled structure,
# segment by segment outboard of 0.25R, at the chordwise position that puts the mass centre where the
# published blade has it, with the torsional inertia about its own centre that makes the section's
# polar inertia the published one (published about the c.g. plus m e^2, minus the layup's M44 and the
# mass's own offset; zero where the layup already has more) (scripts/uh60a_nonstructural_mass.py
# writes it; sources in its header). Over the tip cap the layup outweighs the published blade and
# nothing is taken away there.
#
# Results at 258 rpm (`cbm modes layups/uh60a_rotor.yaml`, 40 elements, with Coriolis) against
# VALIDATION.md part C, checked by tests/chain/test_uh60a_chain.cpp, and the blade of the published
# tables (examples/rotors/uh60a_published.yaml, scripts/uh60a_published_blade.py):
#               structure  this file  published tables  part C      (issue 17 start: assumed root, no J)
#   lag 1         0.277      0.267         0.268         0.27           0.267
#   flap 1        1.037      1.035         1.035         1.04           1.035
#   flap 2        2.706      2.851         2.817         2.8            2.851
#   lag 2         5.209      4.601         4.759         4.6-4.7        4.694
#   torsion 1     5.465      4.656         4.602         4.3-4.6        5.141
#   flap 3        4.899      5.209         4.997         5.1-5.2        5.310
#   Names by the dominant motion (kinetic energy); lag 2 and torsion 1 couple here (lag 2 0.72 lag,
#   0.23 torsion). Nothing is tuned to a band: the two changes of issue 17 replace an assumption by
#   the published root end (torsion 5.14 -> 4.99 from the torsional inertia alone, -> 4.66 with the
#   published root) and add the published torsional inertia.
# Modes are linearised about the nonlinear (deflected-blade) steady state; `--steady linear` (about
# the undeformed blade, tension from equilibrium) gives the same values to three digits here.
#
# Aerodynamics (FORMATS.md section 7; `cbm hover`, `cbm flight`), for the forward-flight case of the
# SONATA/DYMORE composite UH-60A study (C8513-like: mu 0.149, CW/sigma 0.0792, 258 rpm, 1.13 kg/m^3).
#  - Chord 0.53 m, the layups' (UH-60A 0.527 m; the trim tab, 0.5706 m over 0.718-0.82R, is left out),
#    aerodynamic twist of layups/uh60a_blade.yaml, reference axis at the quarter chord, lifting surface
#    from 0.143R (GenHel, NASA CR-166309: e' = 3.83 ft). Straight blade: the 20 deg tip sweep outboard
#    of 0.929R is not modelled.
#  - Airfoils: no citable SC1095 / SC1094 R8 tables in text form were found (Bousman, NASA
#    TP-2003-212265, tabulates them in figures only), so the built-in NACA 0012 is used, an
#    assumption: its lift slope (6.18/rad at M 0) is that of SC1095 (6.1/rad, GenHel's table), its
#    cl_max is higher (1.50 against 1.25 at M 0.3), its drag-divergence Mach lower (0.75 against
#    about 0.78), its cm0 zero (SC1095 slightly nose down).
#  - Air 1.13 kg/m^3 (the study's) and 336.4 m/s (ISA at the altitude of that density, assumed).
#  - Unsteady aerodynamics: Leishman-Beddoes with the built-in NACA 0012's constants (assumed for
#    SC1095, as its tables); gravity on (the blade weight: steady droop and the 1/rev of the tilted
#    shaft). `unsteady: quasi_steady` and no `gravity` give the quasi-steady, weightless answer.
#  - Inflow: Peters-He with 4 harmonics (the study ran DYMORE's finite-state inflow; its harmonics
#    are not published: assumed).
#  - Flight: propulsive trim (controls and shaft angle) for the weight of CW/sigma 0.0792:
#    W = 0.0792 sigma rho pi R^2 (Omega R)^2 = 75 805 N (sigma = 0.0825), fuselage drag area 2.3 m^2
#    (assumed, the UH-60A's equivalent flat plate is quoted near 2.3-2.5 m^2). No lag damper (the
#    UH-60A's hydraulic damper is nonlinear and its geometry unpublished: left out, assumed).
#  - Hover: a collective sweep; `cbm hover layups/uh60a_rotor.yaml --ct 0.006534` is the C8513
#    weight coefficient at the same rpm and density.
name: uh60a_rotor
blades: 4
radius: 8.18                 # [m] rotation axis to tip
hub_radius: 0.381            # [m] the structural blade starts at the hinges
precone: 0.0                 # [deg]
blade:
  sonata: uh60a_blade.yaml   # sections 0.25R..1.0R, twist in the section matrices (libcbm)
  inboard_stations:   # generated by scripts/uh60a_published_blade.py --inboard (NASA CR-166155, r = r/R)
    - {r: 0.046577, stiffness: [[1.29552e+09, 0, 0, 0, 0, 0], [0, 6.47759e+07, 0, 0, 0, 0], [0, 0, 6.47759e+07, 0, 0, 0], [0, 0, 0, 287000, 0, 0], [0, 0, 0, 0, 253793, 0], [0, 0, 0, 0, 0, 255862]],
       mass: [[47.92, 0, 0, 0, 0, -0], [0, 47.92, 0, 0, 0, 0], [0, 0, 47.92, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [-0, 0, 0, 0, 0, 0]]}
    - {r: 0.047115, stiffness: [[1.29552e+09, 0, 0, 0, 0, 0], [0, 6.47759e+07, 0, 0, 0, 0], [0, 0, 6.47759e+07, 0, 0, 0], [0, 0, 0, 287000, 0, 0], [0, 0, 0, 0, 253793, 0], [0, 0, 0, 0, 0, 255862]],
       mass: [[47.92, 0, 0, 0, 0, -0], [0, 47.92, 0, 0, 0, 0], [0, 0, 47.92, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [-0, 0, 0, 0, 0, 0]]}
    - {r: 0.047139, stiffness: [[1.29552e+09, 0, 0, 0, 0, 0], [0, 6.47759e+07, 0, 0, 0, 0], [0, 0, 6.47759e+07, 0, 0, 0], [0, 0, 0, 287000, 0, 0], [0, 0, 0, 0, 253793, 0], [0, 0, 0, 0, 0, 255862]],
       mass: [[47.92, 0, 0, 0, 0, -0], [0, 47.92, 0, 0, 0, 0], [0, 0, 47.92, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [-0, 0, 0, 0, 0, 0]]}
    - {r: 0.072335, stiffness: [[1.29552e+09, 0, 0, 0, 0, 0], [0, 6.47759e+07, 0, 0, 0, 0], [0, 0, 6.47759e+07, 0, 0, 0], [0, 0, 0, 287000, 0, 0], [0, 0, 0, 0, 253793, 0], [0, 0, 0, 0, 0, 255862]],
       mass: [[47.92, 0, 0, 0, 0, -0], [0, 47.92, 0, 0, 0, 0], [0, 0, 47.92, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [-0, 0, 0, 0, 0, 0]]}
    - {r: 0.072359, stiffness: [[1.29552e+09, 0, 0, 0, 0, 0], [0, 6.47759e+07, 0, 0, 0, 0], [0, 0, 6.47759e+07, 0, 0, 0], [0, 0, 0, 287000, 0, 0], [0, 0, 0, 0, 253793, 0], [0, 0, 0, 0, 0, 255862]],
       mass: [[47.92, 0, 0, 0, 0, -0], [0, 47.92, 0, 0, 0, 0], [0, 0, 47.92, 0, 0, 0], [0, 0, 0, 0.02128, 0, 0], [0, 0, 0, 0, 0.00532, 0], [-0, 0, 0, 0, 0, 0.01596]]}
    - {r: 0.081027, stiffness: [[1.29552e+09, 0, 0, 0, 0, 0], [0, 6.47759e+07, 0, 0, 0, 0], [0, 0, 6.47759e+07, 0, 0, 0], [0, 0, 0, 287000, 0, 0], [0, 0, 0, 0, 253793, 0], [0, 0, 0, 0, 0, 255862]],
       mass: [[47.92, 0, 0, 0, 0, -0], [0, 47.92, 0, 0, 0, 0], [0, 0, 47.92, 0, 0, 0], [0, 0, 0, 0.02128, 0, 0], [0, 0, 0, 0, 0.00532, 0], [-0, 0, 0, 0, 0, 0.01596]]}
    - {r: 0.081051, stiffness: [[1.29552e+09, 0, 0, 0, 0, 0], [0, 6.47759e+07, 0, 0, 0, 0], [0, 0, 6.47759e+07, 0, 0, 0], [0, 0, 0, 287000, 0, 0], [0, 0, 0, 0, 253793, 0], [0, 0, 0, 0, 0, 255862]],
       mass: [[47.92, 0, 0, 0, 0, -0], [0, 47.92, 0, 0, 0, 0], [0, 0, 47.92, 0, 0, 0], [0, 0, 0, 0.03657, 0, 0], [0, 0, 0, 0, 0.0091425, 0], [-0, 0, 0, 0, 0, 0.0274275]]}
    - {r: 0.093142, stiffness: [[1.29552e+09, 0, 0, 0, 0, 0], [0, 6.47759e+07, 0, 0, 0, 0], [0, 0, 6.47759e+07, 0, 0, 0], [0, 0, 0, 287000, 0, 0], [0, 0, 0, 0, 253793, 0], [0, 0, 0, 0, 0, 255862]],
       mass: [[47.92, 0, 0, 0, 0, -0], [0, 47.92, 0, 0, 0, 0], [0, 0, 47.92, 0, 0, 0], [0, 0, 0, 0.03657, 0, 0], [0, 0, 0, 0, 0.0091425, 0], [-0, 0, 0, 0, 0, 0.0274275]]}
    - {r: 0.093166, stiffness: [[1.29552e+09, 0, 0, 0, 0, 0], [0, 6.47759e+07, 0, 0, 0, 0], [0, 0, 6.47759e+07, 0, 0, 0], [0, 0, 0, 287000, 0, 0], [0, 0, 0, 0, 253793, 0], [0, 0, 0, 0, 0, 255862]],
       mass: [[47.92, 0, 0, 0, 0, -0], [0, 47.92, 0, 0, 0, 0], [0, 0, 47.92, 0, 0, 0], [0, 0, 0, 0.08185, 0, 0], [0, 0, 0, 0, 0.0204625, 0], [-0, 0, 0, 0, 0, 0.0613875]]}
    - {r: 0.100905, stiffness: [[1.29552e+09, 0, 0, 0, 0, 0], [0, 6.47759e+07, 0, 0, 0, 0], [0, 0, 6.47759e+07, 0, 0, 0], [0, 0, 0, 287000, 0, 0], [0, 0, 0, 0, 253793, 0], [0, 0, 0, 0, 0, 255862]],
       mass: [[47.92, 0, 0, 0, 0, -0], [0, 47.92, 0, 0, 0, 0], [0, 0, 47.92, 0, 0, 0], [0, 0, 0, 0.08185, 0, 0], [0, 0, 0, 0, 0.0204625, 0], [-0, 0, 0, 0, 0, 0.0613875]]}
    - {r: 0.100929, stiffness: [[8.12672e+08, 0, 0, 0, 0, 0], [0, 4.06336e+07, 0, 0, 0, 0], [0, 0, 4.06336e+07, 0, 0, 0], [0, 0, 0, 287000, 0, 0], [0, 0, 0, 0, 268966, 0], [0, 0, 0, 0, 0, 1.08897e+06]],
       mass: [[30.06, 0, 0, 0, 0, -0], [0, 30.06, 0, 0, 0, 0], [0, 0, 30.06, 0, 0, 0], [0, 0, 0, 0.08185, 0, 0], [0, 0, 0, 0, 0.0204625, 0], [-0, 0, 0, 0, 0, 0.0613875]]}
    - {r: 0.113924, stiffness: [[8.12672e+08, 0, 0, 0, 0, 0], [0, 4.06336e+07, 0, 0, 0, 0], [0, 0, 4.06336e+07, 0, 0, 0], [0, 0, 0, 287000, 0, 0], [0, 0, 0, 0, 268966, 0], [0, 0, 0, 0, 0, 1.08897e+06]],
       mass: [[30.06, 0, 0, 0, 0, -0], [0, 30.06, 0, 0, 0, 0], [0, 0, 30.06, 0, 0, 0], [0, 0, 0, 0.08185, 0, 0], [0, 0, 0, 0, 0.0204625, 0], [-0, 0, 0, 0, 0, 0.0613875]]}
    - {r: 0.113949, stiffness: [[8.12672e+08, 0, 0, 0, 0, 0], [0, 4.06336e+07, 0, 0, 0, 0], [0, 0, 4.06336e+07, 0, 0, 0], [0, 0, 0, 142900, 0, 0], [0, 0, 0, 0, 268966, 0], [0, 0, 0, 0, 0, 1.08897e+06]],
       mass: [[30.06, 0, 0, 0, 0, -0], [0, 30.06, 0, 0, 0, 0], [0, 0, 30.06, 0, 0, 0], [0, 0, 0, 0.08185, 0, 0], [0, 0, 0, 0, 0.0204625, 0], [-0, 0, 0, 0, 0, 0.0613875]]}
    - {r: 0.128105, stiffness: [[8.12672e+08, 0, 0, 0, 0, 0], [0, 4.06336e+07, 0, 0, 0, 0], [0, 0, 4.06336e+07, 0, 0, 0], [0, 0, 0, 142900, 0, 0], [0, 0, 0, 0, 268966, 0], [0, 0, 0, 0, 0, 1.08897e+06]],
       mass: [[30.06, 0, 0, 0, 0, -0], [0, 30.06, 0, 0, 0, 0], [0, 0, 30.06, 0, 0, 0], [0, 0, 0, 0.08185, 0, 0], [0, 0, 0, 0, 0.0204625, 0], [-0, 0, 0, 0, 0, 0.0613875]]}
    - {r: 0.128130, stiffness: [[8.12672e+08, 0, 0, 0, 0, 0], [0, 4.06336e+07, 0, 0, 0, 0], [0, 0, 4.06336e+07, 0, 0, 0], [0, 0, 0, 142900, 0, 0], [0, 0, 0, 0, 268966, 0], [0, 0, 0, 0, 0, 1.08897e+06]],
       mass: [[30.06, 0, 0, 0, 0, -0], [0, 30.06, 0, 0, 0, 0], [0, 0, 30.06, 0, 0, 0], [0, 0, 0, 0.08185, 0, 0], [0, 0, 0, 0, 0.0204625, 0], [-0, 0, 0, 0, 0, 0.0613875]]}
    - {r: 0.142298, stiffness: [[8.12672e+08, 0, 0, 0, 0, 0], [0, 4.06336e+07, 0, 0, 0, 0], [0, 0, 4.06336e+07, 0, 0, 0], [0, 0, 0, 142900, 0, 0], [0, 0, 0, 0, 268966, 0], [0, 0, 0, 0, 0, 1.08897e+06]],
       mass: [[30.06, 0, 0, 0, 0, -0], [0, 30.06, 0, 0, 0, 0], [0, 0, 30.06, 0, 0, 0], [0, 0, 0, 0.08185, 0, 0], [0, 0, 0, 0, 0.0204625, 0], [-0, 0, 0, 0, 0, 0.0613875]]}
    - {r: 0.142323, stiffness: [[8.12672e+08, 0, 0, 0, 0, 0], [0, 4.06336e+07, 0, 0, 0, 0], [0, 0, 4.06336e+07, 0, 0, 0], [0, 0, 0, 142900, 0, 0], [0, 0, 0, 0, 268966, 0], [0, 0, 0, 0, 0, 1.08897e+06]],
       mass: [[30.06, 0, 0, 0, 0, -0], [0, 30.06, 0, 0, 0, 0], [0, 0, 30.06, 0, 0, 0], [0, 0, 0, 0.1066, 0, 0], [0, 0, 0, 0, 0.02665, 0], [-0, 0, 0, 0, 0, 0.07995]]}
    - {r: 0.155244, stiffness: [[8.12672e+08, 0, 0, 0, 0, 0], [0, 4.06336e+07, 0, 0, 0, 0], [0, 0, 4.06336e+07, 0, 0, 0], [0, 0, 0, 142900, 0, 0], [0, 0, 0, 0, 268966, 0], [0, 0, 0, 0, 0, 1.08897e+06]],
       mass: [[30.06, 0, 0, 0, 0, -0], [0, 30.06, 0, 0, 0, 0], [0, 0, 30.06, 0, 0, 0], [0, 0, 0, 0.1066, 0, 0], [0, 0, 0, 0, 0.02665, 0], [-0, 0, 0, 0, 0, 0.07995]]}
    - {r: 0.155269, stiffness: [[2.79542e+08, 0, 0, 0, 0, 0], [0, 1.39771e+07, 0, 0, 0, 0], [0, 0, 1.39771e+07, 0, 0, 0], [0, 0, 0, 142900, 0, 0], [0, 0, 0, 0, 79241.4, 0], [0, 0, 0, 0, 0, 1.34621e+06]],
       mass: [[10.34, 0, 0, 0, 0, -0], [0, 10.34, 0, 0, 0, 0], [0, 0, 10.34, 0, 0, 0], [0, 0, 0, 0.1066, 0, 0], [0, 0, 0, 0, 0.02665, 0], [-0, 0, 0, 0, 0, 0.07995]]}
    - {r: 0.181284, stiffness: [[2.79542e+08, 0, 0, 0, 0, 0], [0, 1.39771e+07, 0, 0, 0, 0], [0, 0, 1.39771e+07, 0, 0, 0], [0, 0, 0, 142900, 0, 0], [0, 0, 0, 0, 79241.4, 0], [0, 0, 0, 0, 0, 1.34621e+06]],
       mass: [[10.34, 0, 0, 0, 0, -0], [0, 10.34, 0, 0, 0, 0], [0, 0, 10.34, 0, 0, 0], [0, 0, 0, 0.1066, 0, 0], [0, 0, 0, 0, 0.02665, 0], [-0, 0, 0, 0, 0, 0.07995]]}
    - {r: 0.181308, stiffness: [[2.79542e+08, 0, 0, 0, 0, 0], [0, 1.39771e+07, 0, 0, 0, 0], [0, 0, 1.39771e+07, 0, 0, 0], [0, 0, 0, 74280, 0, 0], [0, 0, 0, 0, 79241.4, 0], [0, 0, 0, 0, 0, 1.34621e+06]],
       mass: [[10.34, 0, 0, 0, 0, -0], [0, 10.34, 0, 0, 0, 0], [0, 0, 10.34, 0, 0, 0], [0, 0, 0, 0.1066, 0, 0], [0, 0, 0, 0, 0.02665, 0], [-0, 0, 0, 0, 0, 0.07995]]}
    - {r: 0.194120, stiffness: [[2.79542e+08, 0, 0, 0, 0, 0], [0, 1.39771e+07, 0, 0, 0, 0], [0, 0, 1.39771e+07, 0, 0, 0], [0, 0, 0, 74280, 0, 0], [0, 0, 0, 0, 79241.4, 0], [0, 0, 0, 0, 0, 1.34621e+06]],
       mass: [[10.34, 0, 0, 0, 0, -0], [0, 10.34, 0, 0, 0, 0], [0, 0, 10.34, 0, 0, 0], [0, 0, 0, 0.1066, 0, 0], [0, 0, 0, 0, 0.02665, 0], [-0, 0, 0, 0, 0, 0.07995]]}
    - {r: 0.194144, stiffness: [[2.79542e+08, 0, 0, 0, 0, 0], [0, 1.39771e+07, 0, 0, 0, 0], [0, 0, 1.39771e+07, 0, 0, 0], [0, 0, 0, 74280, 0, 0], [0, 0, 0, 0, 79241.4, 0], [0, 0, 0, 0, 0, 1.34621e+06]],
       mass: [[10.34, 0, 0, 0, 0, 0.0571802], [0, 10.34, 0, 0, 0, 0], [0, 0, 10.34, -0.0571802, 0, 0], [0, 0, -0.0571802, 0.106916, 0, 0], [0, 0, 0, 0, 0.02665, 0], [0.0571802, 0, 0, 0, 0, 0.0802662]]}
    - {r: 0.232873, stiffness: [[2.79542e+08, 0, 0, 0, 0, 0], [0, 1.39771e+07, 0, 0, 0, 0], [0, 0, 1.39771e+07, 0, 0, 0], [0, 0, 0, 74280, 0, 0], [0, 0, 0, 0, 79241.4, 0], [0, 0, 0, 0, 0, 1.34621e+06]],
       mass: [[10.34, 0, 0, 0, 0, 0.0571802], [0, 10.34, 0, 0, 0, 0], [0, 0, 10.34, -0.0571802, 0, 0], [0, 0, -0.0571802, 0.106916, 0, 0], [0, 0, 0, 0, 0.02665, 0], [0.0571802, 0, 0, 0, 0, 0.0802662]]}
    - {r: 0.232897, stiffness: [[2.77649e+08, 0, 0, 0, 0, 0], [0, 1.38825e+07, 0, 0, 0, 0], [0, 0, 1.38825e+07, 0, 0, 0], [0, 0, 0, 74280, 0, 0], [0, 0, 0, 0, 63724.1, 0], [0, 0, 0, 0, 0, 2.39724e+06]],
       mass: [[10.27, 0, 0, 0, 0, 0.0567931], [0, 10.27, 0, 0, 0, 0], [0, 0, 10.27, -0.0567931, 0, 0], [0, 0, -0.0567931, 0.141614, 0, 0], [0, 0, 0, 0, 0.035325, 0], [0.0567931, 0, 0, 0, 0, 0.106289]]}
    - {r: 0.248643, stiffness: [[2.77649e+08, 0, 0, 0, 0, 0], [0, 1.38825e+07, 0, 0, 0, 0], [0, 0, 1.38825e+07, 0, 0, 0], [0, 0, 0, 74280, 0, 0], [0, 0, 0, 0, 63724.1, 0], [0, 0, 0, 0, 0, 2.39724e+06]],
       mass: [[10.27, 0, 0, 0, 0, 0.0567931], [0, 10.27, 0, 0, 0, 0], [0, 0, 10.27, -0.0567931, 0, 0], [0, 0, -0.0567931, 0.141614, 0, 0], [0, 0, 0, 0, 0.035325, 0], [0.0567931, 0, 0, 0, 0, 0.106289]]}
    - {r: 0.248667, stiffness: [[2.77649e+08, 0, 0, 0, 0, 0], [0, 1.38825e+07, 0, 0, 0, 0], [0, 0, 1.38825e+07, 0, 0, 0], [0, 0, 0, 69760, 0, 0], [0, 0, 0, 0, 63724.1, 0], [0, 0, 0, 0, 0, 2.39724e+06]],
       mass: [[10.27, 0, 0, 0, 0, 0.0567931], [0, 10.27, 0, 0, 0, 0], [0, 0, 10.27, -0.0567931, 0, 0], [0, 0, -0.0567931, 0.141614, 0, 0], [0, 0, 0, 0, 0.035325, 0], [0.0567931, 0, 0, 0, 0, 0.106289]]}
root:
  type: articulated
  articulated: {flap_hinge: 0.381, lag_hinge: 0.381, flap_spring: 0, lag_spring: 0,
                pitch_link_stiffness: 84676.0, lag_damper: 0}   # [m], [N m/rad] (1090 ft lb/deg)
speed: {rpm: 258.0}          # nominal, Omega = 27.02 rad/s
# Six modes: the part C set, up to ~6/rev, which covers the 3, 4 and 5/rev ((N-1, N, N+1)/rev for
# N = 4 blades) that reach the hub; with 8 the plot runs to 14/rev and the region that matters is
# squeezed into the bottom third.
fanplot: {from: 0.2, to: 1.2, steps: 21, modes: 6}   # fractions of nominal speed

aero:
  chord: {r: [0.0, 1.0], m: [0.53, 0.53]}                       # [m]
  twist: {r: [0.0, 0.25, 0.40, 0.82, 0.93, 1.0], deg: [10.0, 6.0, 3.6, -3.1, -4.9, -6.0]}   # uh60a_blade.yaml
  pitch_axis: 0.25
  root_cutout: 0.143
  airfoils:
    - {r: 0.0, builtin: naca0012}     # for SC1095 / SC1094 R8 (assumed, see above)
  tip_loss: prandtl
  compressibility: true
  unsteady: leishman_beddoes          # the built-in NACA 0012's cited constants (docs/unsteady_aero.md)
air: {density: 1.13, speed_of_sound: 336.4}
gravity: 9.80665
inflow: {model: peters_he, harmonics: 4}
hover:
  collective_deg: {from: 0.0, to: 12.0, steps: 13}
flight:
  mu: 0.149
  shaft_deg: -4.0                     # start of the propulsive trim (the shaft angle is trimmed)
  trim: {type: propulsive, weight_N: 75805.0, drag_area_m2: 2.3}
# A pull-up of the shape of the UH-60A's C11029 (load factor to 2.1 g over about 1.5 s, nose-up pitch
# rate, collective and aft cyclic up, then back), from the C8513-like trim above: histories assumed
# (the counter's measured time histories are not tabulated in a source found here), the shape and
# the 2.1 g peak are the counter's; C11029 itself is flown at mu 0.34. The control histories start
# and end at this file's trim.
manoeuvre:
  duration_s: 3.0
  t_s:               [0.0, 0.5, 1.5, 3.0]
  pitch_rate_deg_s:  [0.0, 6.0, 8.0, 0.0]
  load_factor:       [1.0, 1.8, 2.1, 1.0]
  theta0_deg:        [9.23, 11.0, 12.0, 9.23]
  theta1c_deg:       [2.04, 2.04, 1.9, 2.04]
  theta1s_deg:       [-2.30, -4.0, -5.0, -2.30]

nonstructural_mass:   # generated by scripts/uh60a_nonstructural_mass.py (CR-166155 minus the modelled structure)
  # inboard of r/R 0.25: the inboard_stations are the published tables (scripts/uh60a_published_blade.py)
  - {r: 0.04670, kg: 0.210, x2: 0.0000}   # root hardware at the hinge
  - {r: 0.04698, kg: 3.480, x2: 0.0000}   # root hardware at the hinge
  - {r: [0.2500, 0.2851], kg_per_m: 2.201, x2: 0.0094}   # published 10.27 kg/m, c.g. -20.9 mm, I_pitch_axis 0.1458 kg m (structure + offset 0.1561)
  - {r: [0.2851, 0.3373], kg_per_m: 2.371, x2: 0.0215}   # published 10.20 kg/m, c.g. -20.9 mm, I_pitch_axis 0.1457 kg m (structure + offset 0.1539)
  - {r: [0.3373, 0.4938], kg_per_m: 2.999, x2: 0.0331}   # published 10.34 kg/m, c.g. -20.9 mm, I_pitch_axis 0.1458 kg m (structure + offset 0.1500)
  - {r: [0.4938, 0.5481], kg_per_m: 3.262, x2: 0.0404, torsional_inertia_kg_m: 0.0050}   # published 10.62 kg/m, c.g. -16.9 mm, I_pitch_axis 0.1574 kg m
  - {r: [0.5481, 0.6024], kg_per_m: 3.043, x2: 0.0438, torsional_inertia_kg_m: 0.0042}   # published 10.41 kg/m, c.g. -16.9 mm, I_pitch_axis 0.1574 kg m
  - {r: [0.6024, 0.6567], kg_per_m: 3.174, x2: 0.0574}   # published 10.55 kg/m, c.g. -11.9 mm, I_pitch_axis 0.1559 kg m (structure + offset 0.1580)
  - {r: [0.6567, 0.7110], kg_per_m: 4.266, x2: 0.0233, torsional_inertia_kg_m: 0.0193}   # published 11.65 kg/m, c.g. -17.7 mm, I_pitch_axis 0.1694 kg m
  - {r: [0.7110, 0.7604], kg_per_m: 5.777, x2: 0.0122, torsional_inertia_kg_m: 0.0579}   # published 13.17 kg/m, c.g. -17.7 mm, I_pitch_axis 0.2067 kg m
  - {r: [0.7604, 0.8098], kg_per_m: 5.700, x2: 0.0708, torsional_inertia_kg_m: 0.0175}   # published 13.10 kg/m, c.g. +7.7 mm, I_pitch_axis 0.1943 kg m
  - {r: [0.8098, 0.8592], kg_per_m: 5.524, x2: 0.0714, torsional_inertia_kg_m: 0.0167}   # published 13.03 kg/m, c.g. +7.9 mm, I_pitch_axis 0.1943 kg m
  - {r: [0.8592, 0.8995], kg_per_m: 8.454, x2: 0.0458}   # published 16.27 kg/m, c.g. +7.9 mm, I_pitch_axis 0.1586 kg m (structure + offset 0.1708)
  - {r: [0.8995, 0.9397], kg_per_m: 9.696, x2: 0.1213, torsional_inertia_kg_m: 0.0150}   # published 17.79 kg/m, c.g. +53.3 mm, I_pitch_axis 0.3139 kg m
  - {r: [0.9397, 0.9637], kg_per_m: 8.840, x2: 0.1293}   # published 16.75 kg/m, c.g. +53.3 mm, I_pitch_axis 0.2821 kg m (structure + offset 0.3016)
  - {r: [0.9637, 0.9876], kg_per_m: 4.923, x2: -0.1488}   # published 12.55 kg/m, c.g. -80.8 mm, I_pitch_axis 0.2511 kg m (structure + offset 0.2594)
  # r/R 0.9876..1.0000: structure 7.41 kg/m >= published 3.99 kg/m: none
# published blade 119.10 kg, non-structural 30.81 kg, non-structural torsional inertia 0.0548 kg m^2
