# SA349/2 airframe modal model (SAMCEF), NASA TM 102794 (Heffernan, Precetti & Johnson, "Vibration Analysis of the SA349/2 Helicopter", 1991),
# Table 5: frequencies, generalised masses, linear and rotation mode shapes at the hub and the pilot
# seat (F-frame). Rotor mass in the modes at the hub: appendix A. hub_to_airframe: the TM's Eq. 7 (R_sf)
# with the shaft angle of Table 1 (-4 deg). Baseline damping 3 % critical (section 3.3).
name: sa349_samcef
hub_to_airframe: [[-0.9975640503, 0, 0.06975647374], [0, 1, 0], [-0.06975647374, 0, -0.9975640503]]
rotor_mass_kg: 235.0
damping: 0.03
modes:
  - {freq_hz: 0, gen_mass_kg: 1907.7, hub: [1, 0, 0, 0, 0, 0], points: {pilot_seat: [1, 0, 0]}}
  - {freq_hz: 0, gen_mass_kg: 851.8, hub: [0.1912, 0, 0.6378, 0, -0.1293, 0], points: {pilot_seat: [-0.0725, 0, 0.8258]}}
  - {freq_hz: 0, gen_mass_kg: 316.4, hub: [0.0006, -0.8965, 0.0031, -0.5131, -0.0006, -0.0621], points: {pilot_seat: [0.0419, 0.0594, -0.3475]}}
  - {freq_hz: 0, gen_mass_kg: 738.6, hub: [-0.0009, -0.2061, -0.0014, 0.2402, 0.0003, -0.0979], points: {pilot_seat: [0.0667, -0.8382, 0.1628]}}
  - {freq_hz: 0, gen_mass_kg: 69.7, hub: [0.0006, 0.0469, -0.0005, 0.0665, 0.0001, 0.1556], points: {pilot_seat: [-0.1057, 0.1374, 0.0449]}}
  - {freq_hz: 0, gen_mass_kg: 89.7, hub: [-0.2173, 0.0023, 0.0649, 0.0016, 0.147, 0.0006], points: {pilot_seat: [0.082, 0, -0.1478]}}
  - {freq_hz: 5.31, gen_mass_kg: 59, hub: [0.002, 0.1441, -0.0016, 0.0919, 0.0004, 0], points: {pilot_seat: [0.001, 0.0161, 0.0424]}}
  - {freq_hz: 7.46, gen_mass_kg: 186.5, hub: [-0.2595, 0.3814, 0.018, 1.2655, 0.4798, 0], points: {pilot_seat: [0.1143, -0.124, -0.489]}}
  - {freq_hz: 8.04, gen_mass_kg: 86, hub: [0.084, 0.1253, -0.063, 0.5093, -0.0048, 0], points: {pilot_seat: [-0.02, 0.0058, 0.0685]}}
  - {freq_hz: 9.46, gen_mass_kg: 98.9, hub: [-0.1132, 0.0027, 0.0091, 0.3266, 0.2055, 0], points: {pilot_seat: [-0.1329, 0.2271, -0.0034]}}
  - {freq_hz: 9.57, gen_mass_kg: 182, hub: [-0.5375, -0.0822, -0.1173, 0.3096, 0.6662, 0], points: {pilot_seat: [0.1663, -0.0298, 0.3995]}}
  - {freq_hz: 11.46, gen_mass_kg: 64.4, hub: [-0.175, -0.0315, 0.0566, -0.0964, 0.296, 0], points: {pilot_seat: [0.0019, 0.0039, 0.0132]}}
  - {freq_hz: 14.97, gen_mass_kg: 330.7, hub: [-0.2306, -0.1077, -0.1213, 0.2044, 1.2094, 0], points: {pilot_seat: [-0.1028, 0.0677, 0.5308]}}
  - {freq_hz: 16.86, gen_mass_kg: 226.1, hub: [-0.1143, -0.0521, -0.0832, -0.7979, 0.4651, 0], points: {pilot_seat: [-0.1269, -0.1165, -0.5603]}}
  - {freq_hz: 18.61, gen_mass_kg: 407.9, hub: [-0.051, 0.0435, -0.107, 0.1517, -0.2688, 0], points: {pilot_seat: [0.0652, 0.0518, 0.5436]}}
  - {freq_hz: 20.03, gen_mass_kg: 85.8, hub: [0.012, 0.0035, 0.0083, 0.2887, -0.0661, 0], points: {pilot_seat: [0.0299, 0.0613, -0.0025]}}
  - {freq_hz: 20.61, gen_mass_kg: 148.9, hub: [-0.0268, 0.0059, -0.004, -0.3598, 0.0679, 0], points: {pilot_seat: [-0.0343, -0.0596, -0.0729]}}
  - {freq_hz: 20.76, gen_mass_kg: 189.6, hub: [-0.0032, -0.0001, 0.0279, 0.1418, -0.0216, 0], points: {pilot_seat: [0.0237, 0.0223, -0.0301]}}
  - {freq_hz: 21.9, gen_mass_kg: 335.1, hub: [-0.0372, -0.0049, 0.6683, -0.0212, 0.0432, 0], points: {pilot_seat: [0.0666, -0.022, -0.2649]}}
  - {freq_hz: 25.06, gen_mass_kg: 75.6, hub: [-0.03, 0.0035, 0.0248, -0.0929, 0.044, 0], points: {pilot_seat: [-0.0339, 0.0491, -0.0948]}}
