# SA349/2 airframe modal model (S02), NASA TM 102794 (Heffernan, Precetti & Johnson, "Vibration Analysis of the SA349/2 Helicopter", 1991),
# Table 4: frequencies, generalised masses, linear and rotation mode shapes at the hub and the pilot
# seat (F-frame). Rotor mass in the modes at the hub: appendix A. hub_to_airframe: the TM's Eq. 7 (R_sf)
# with the shaft angle of Table 1 (-4 deg). Baseline damping 3 % critical (section 3.3).
name: sa349_s02
hub_to_airframe: [[-0.9975640503, 0, 0.06975647374], [0, 1, 0], [-0.06975647374, 0, -0.9975640503]]
rotor_mass_kg: 219.71
damping: 0.03
modes:
  - {freq_hz: 0, gen_mass_kg: 206.8, hub: [0.0089, 0.14895, -0.00217, 0.26, -0.01, 0.16], points: {pilot_seat: [-0.09232, -0.15469, 0.14644]}}
  - {freq_hz: 0, gen_mass_kg: 178.6, hub: [-0.1322, 0.04801, 0.2429, 0.03, 0.13, 0], points: {pilot_seat: [0.13503, -0.02599, 0.0703]}}
  - {freq_hz: 0, gen_mass_kg: 337.1, hub: [-0.07712, -0.91187, 0.01066, -0.47, 0.04, -0.01], points: {pilot_seat: [-0.00131, 0.03784, -0.28357]}}
  - {freq_hz: 0, gen_mass_kg: 260.1, hub: [-0.32005, 0.06936, -0.21753, 0.05, 0.21, -0.01], points: {pilot_seat: [0.10327, -0.03618, -0.49487]}}
  - {freq_hz: 0, gen_mass_kg: 151.5, hub: [-0.04212, 0.14975, 0.00549, 0.01, 0.01, 0.2], points: {pilot_seat: [-0.11155, 0.40751, -0.00982]}}
  - {freq_hz: 0, gen_mass_kg: 1622.8, hub: [0.98681, -0.09828, -0.1664, -0.05, -0.05, 0.06], points: {pilot_seat: [0.84683, 0.11092, -0.12089]}}
  - {freq_hz: 4.97, gen_mass_kg: 235.5, hub: [-0.00132, -0.35295, 0.00167, -0.34, 0, 0.03], points: {pilot_seat: [-0.016, -0.00661, -0.03565]}}
  - {freq_hz: 7.96, gen_mass_kg: 85.4, hub: [-0.14217, 0.01589, 0.05841, 0.02, 0.15, -0.01], points: {pilot_seat: [0.02515, -0.01509, -0.23152]}}
  - {freq_hz: 9.79, gen_mass_kg: 185.1, hub: [0.54224, 0.02696, 0.12235, 0.06, -0.66, 0], points: {pilot_seat: [-0.152, -0.01098, -0.35544]}}
  - {freq_hz: 9.99, gen_mass_kg: 63.8, hub: [0.01819, -0.18382, 0.00471, -0.43, -0.02, 0.08], points: {pilot_seat: [-0.08541, 0.18196, -0.15547]}}
  - {freq_hz: 11.22, gen_mass_kg: 276.6, hub: [-0.44147, 0.01097, 0.11474, 0.05, 0.6, 0.02], points: {pilot_seat: [0.04, 0.03344, -0.04834]}}
  - {freq_hz: 11.39, gen_mass_kg: 413.3, hub: [0.01331, 0.51006, -0.02507, 1.88, -0.02, 0.22], points: {pilot_seat: [-0.11787, 0.22746, -0.54042]}}
  - {freq_hz: 17.59, gen_mass_kg: 445.4, hub: [-0.20366, -0.11493, 0.01274, -1.04, 0.49, 0.09], points: {pilot_seat: [-0.06691, -0.12607, -0.39674]}}
  - {freq_hz: 17.76, gen_mass_kg: 502.7, hub: [0.20151, -0.10922, -0.04708, -1.07, -0.47, 0.11], points: {pilot_seat: [-0.08599, -0.17019, -1]}}
  - {freq_hz: 20.92, gen_mass_kg: 275.5, hub: [-0.16733, -0.00298, -0.55483, 0.01, 0.6, 0.03], points: {pilot_seat: [-0.11187, 0.04341, 0.38343]}}
