# examples/windio/small_blade.yaml with the trailing-edge reinforcements te_ss and te_ps 4 mm thick at the
# root instead of 10 mm: the 10 mm plies ending at the blunt trailing-edge corner of the root station do not
# mesh at the default resolution (docs/windio.md, "Left undone"). Used by tests/rotor/test_windio_rotor.cpp,
# which tests the rotor file's blade.windio key, not the layup engine.
# A small blade in the shape of a windIO ontology file (IEAWindTask37/windIO v1 keys, as the
# IEA-15-240-RWT file uses them), written for this project's tests: NACA 00xx sections with blunt
# trailing edges, a shell, spar caps placed by a plane normal to the chord, trailing-edge
# reinforcements fixed to the trailing edge, fillers fixed to their neighbours and one sandwich web.
# Not a real blade: its numbers are round values of the same order as the IEA-15 blade's.
name: small windio blade, for tests
components:
    blade:
        outer_shape_bem:
            airfoil_position: {grid: [0.0, 1.0], labels: [thick, thin]}
            chord: {grid: [0.0, 1.0], values: [3.0, 1.5]}
            twist: {grid: [0.0, 1.0], values: [0.2, 0.0]}
            pitch_axis: {grid: [0.0, 1.0], values: [0.35, 0.3]}
            reference_axis:
                x: {grid: [0.0, 1.0], values: [0.0, 0.0]}
                y: {grid: [0.0, 1.0], values: [0.0, 0.0]}
                z: {grid: [0.0, 1.0], values: [0.0, 40.0]}
        internal_structure_2d_fem:
            reference_axis: {x: {grid: [0.0, 1.0], values: [0.0, 0.0]}, y: {grid: [0.0, 1.0], values: [0.0, 0.0]}, z: {grid: [0.0, 1.0], values: [0.0, 40.0]}}
            webs:
               -  name: web0
                  rotation: {fixed: twist}
                  offset_y_pa: {grid: [0.0, 1.0], values: [0.1, 0.05]}
            layers:
               -  name: gelcoat
                  material: gelcoat
                  thickness: {grid: [0.0, 1.0], values: [0.001, 0.001]}
               -  name: skin
                  material: triax
                  thickness: {grid: [0.0, 0.5, 1.0], values: [0.01, 0.004, 0.002]}
                  fiber_orientation: {grid: [0.0, 1.0], values: [0.0, 0.0]}
               -  name: cap_ss
                  material: carbon
                  side: suction
                  rotation: {fixed: twist}
                  offset_y_pa: {grid: [0.0, 1.0], values: [0.0, 0.0]}
                  width: {grid: [0.0, 1.0], values: [0.6, 0.3]}
                  thickness: {grid: [0.0, 0.3, 1.0], values: [0.01, 0.04, 0.005]}
               -  name: cap_ps
                  material: carbon
                  side: pressure
                  rotation: {fixed: twist}
                  offset_y_pa: {grid: [0.0, 1.0], values: [0.0, 0.0]}
                  width: {grid: [0.0, 1.0], values: [0.6, 0.3]}
                  thickness: {grid: [0.0, 0.3, 1.0], values: [0.01, 0.04, 0.005]}
               -  name: te_ss
                  material: glass_uni
                  side: suction
                  start_nd_arc: {fixed: TE}
                  width: {grid: [0.0, 1.0], values: [0.3, 0.1]}
                  thickness: {grid: [0.0, 1.0], values: [0.004, 0.003]}
               -  name: te_ps
                  material: glass_uni
                  side: pressure
                  end_nd_arc: {fixed: TE}
                  width: {grid: [0.0, 1.0], values: [0.3, 0.1]}
                  thickness: {grid: [0.0, 1.0], values: [0.004, 0.003]}
               -  name: filler_ss
                  material: foam
                  start_nd_arc: {fixed: te_ss}
                  end_nd_arc: {fixed: cap_ss}
                  thickness: {grid: [0.0, 1.0], values: [0.02, 0.005]}
               -  name: filler_ps
                  material: foam
                  start_nd_arc: {fixed: cap_ps}
                  end_nd_arc: {fixed: te_ps}
                  thickness: {grid: [0.0, 1.0], values: [0.02, 0.005]}
               -  name: zero_thickness
                  material: carbon
                  thickness: {grid: [0.0, 1.0], values: [0.0, 0.0]}
               -  name: web0_skin_le
                  material: biax
                  web: web0
                  thickness: {grid: [0.0, 1.0], values: [0.002, 0.001]}
               -  name: web0_foam
                  material: foam
                  web: web0
                  n_plies: {grid: [0.0, 1.0], values: [4, 2]}
               -  name: web0_skin_te
                  material: biax
                  web: web0
                  thickness: {grid: [0.0, 1.0], values: [0.002, 0.001]}
        elastic_properties_mb:
            six_x_six:
                stiff_matrix: {grid: [0.0, 0.5, 1.0], values: []}
    hub: {diameter: 3.0, cone_angle: 0.05, drag_coefficient: 0.5}
airfoils:
   -  name: thick
      coordinates: {x: [1, 0.998379, 0.993525, 0.985471, 0.974268, 0.95999, 0.942728, 0.922595, 0.899721, 0.874255, 0.846362, 0.816223, 0.784032, 0.75, 0.714346, 0.677302, 0.639109, 0.600013, 0.560268, 0.520133, 0.479867, 0.439732, 0.399987, 0.360891, 0.322698, 0.285654, 0.25, 0.215968, 0.183777, 0.153638, 0.125745, 0.100279, 0.077405, 0.057272, 0.0400103, 0.0257318, 0.0145291, 0.00647487, 0.00162135, 0, 0.00162135, 0.00647487, 0.0145291, 0.0257318, 0.0400103, 0.057272, 0.077405, 0.100279, 0.125745, 0.153638, 0.183777, 0.215968, 0.25, 0.285654, 0.322698, 0.360891, 0.399987, 0.439732, 0.479867, 0.520133, 0.560268, 0.600013, 0.639109, 0.677302, 0.714346, 0.75, 0.784032, 0.816223, 0.846362, 0.874255, 0.899721, 0.922595, 0.942728, 0.95999, 0.974268, 0.985471, 0.993525, 0.998379, 1], y: [0.01, 0.0105571, 0.0122178, 0.0149515, 0.0187085, 0.0234223, 0.029012, 0.0353857, 0.0424427, 0.0500769, 0.0581779, 0.0666331, 0.0753277, 0.0841452, 0.0929659, 0.101667, 0.11012, 0.118192, 0.125743, 0.132628, 0.138701, 0.143812, 0.147816, 0.150576, 0.151967, 0.151884, 0.150244, 0.146991, 0.142104, 0.13559, 0.12749, 0.117874, 0.106837, 0.0944957, 0.0809762, 0.0664101, 0.0509245, 0.0346344, 0.0176357, 0, -0.0176357, -0.0346344, -0.0509245, -0.0664101, -0.0809762, -0.0944957, -0.106837, -0.117874, -0.12749, -0.13559, -0.142104, -0.146991, -0.150244, -0.151884, -0.151967, -0.150576, -0.147816, -0.143812, -0.138701, -0.132628, -0.125743, -0.118192, -0.11012, -0.101667, -0.0929659, -0.0841452, -0.0753277, -0.0666331, -0.0581779, -0.0500769, -0.0424427, -0.0353857, -0.029012, -0.0234223, -0.0187085, -0.0149515, -0.0122178, -0.0105571, -0.01]}
      relative_thickness: 0.30
      polars: []
   -  name: thin
      coordinates: {x: [1, 0.998379, 0.993525, 0.985471, 0.974268, 0.95999, 0.942728, 0.922595, 0.899721, 0.874255, 0.846362, 0.816223, 0.784032, 0.75, 0.714346, 0.677302, 0.639109, 0.600013, 0.560268, 0.520133, 0.479867, 0.439732, 0.399987, 0.360891, 0.322698, 0.285654, 0.25, 0.215968, 0.183777, 0.153638, 0.125745, 0.100279, 0.077405, 0.057272, 0.0400103, 0.0257318, 0.0145291, 0.00647487, 0.00162135, 0, 0.00162135, 0.00647487, 0.0145291, 0.0257318, 0.0400103, 0.057272, 0.077405, 0.100279, 0.125745, 0.153638, 0.183777, 0.215968, 0.25, 0.285654, 0.322698, 0.360891, 0.399987, 0.439732, 0.479867, 0.520133, 0.560268, 0.600013, 0.639109, 0.677302, 0.714346, 0.75, 0.784032, 0.816223, 0.846362, 0.874255, 0.899721, 0.922595, 0.942728, 0.95999, 0.974268, 0.985471, 0.993525, 0.998379, 1], y: [0.005, 0.00539318, 0.00656541, 0.00849513, 0.0111474, 0.0144756, 0.0184229, 0.0229248, 0.0279105, 0.0333053, 0.0390318, 0.0450107, 0.0511613, 0.0574016, 0.0636475, 0.0698122, 0.0758058, 0.0815341, 0.0868993, 0.0917996, 0.096131, 0.099789, 0.102671, 0.104682, 0.105732, 0.105748, 0.10467, 0.102462, 0.0991052, 0.0946056, 0.0889912, 0.0823109, 0.0746312, 0.0660324, 0.0566033, 0.0464356, 0.0356181, 0.0242311, 0.0123418, 0, -0.0123418, -0.0242311, -0.0356181, -0.0464356, -0.0566033, -0.0660324, -0.0746312, -0.0823109, -0.0889912, -0.0946056, -0.0991052, -0.102462, -0.10467, -0.105748, -0.105732, -0.104682, -0.102671, -0.099789, -0.096131, -0.0917996, -0.0868993, -0.0815341, -0.0758058, -0.0698122, -0.0636475, -0.0574016, -0.0511613, -0.0450107, -0.0390318, -0.0333053, -0.0279105, -0.0229248, -0.0184229, -0.0144756, -0.0111474, -0.00849513, -0.00656541, -0.00539318, -0.005]}
      relative_thickness: 0.21
materials:
   -  {name: gelcoat, orth: 0, rho: 1235.0, E: 3.44e9, nu: 0.3}
   -  {name: triax, orth: 1, rho: 1940.0, E: [28.7e9, 16.6e9, 16.7e9], G: [8.4e9, 3.49e9, 3.49e9], nu: [0.5, 0.0, 0.17]}
   -  {name: carbon, orth: 1, rho: 1220.0, E: [114.5e9, 8.39e9, 8.39e9], G: [5.99e9, 5.99e9, 5.99e9], nu: [0.27, 0.27, 0.27]}
   -  {name: glass_uni, orth: 1, rho: 1940.0, E: [44.6e9, 17.0e9, 16.7e9], G: [3.27e9, 3.48e9, 3.5e9], nu: [0.262, 0.35, 0.264]}
   -  {name: biax, orth: 1, rho: 1940.0, E: [11.1e9, 11.1e9, 16.7e9], G: [13.53e9, 3.49e9, 3.49e9], nu: [0.5, 0.0, 0.066]}
   -  {name: foam, orth: 0, rho: 130.0, E: 129.2e6, nu: 0.32, ply_t: 0.01}
