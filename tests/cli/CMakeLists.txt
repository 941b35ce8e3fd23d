# Command-line tests: exit codes, one-line errors naming file and item, and the JSON written.
add_test(NAME cli.solve COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_solve.sh $<TARGET_FILE:cbm> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.solve PROPERTIES TIMEOUT 120)
add_test(NAME cli.grammar COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_grammar.sh $<TARGET_FILE:cbm> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.grammar PROPERTIES TIMEOUT 300)
# Strength (issue 11): cbm section --loads / --loads-file, cbm blade --loads.
add_test(NAME cli.strength COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_strength.sh $<TARGET_FILE:cbm> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.strength PROPERTIES TIMEOUT 300)
# Aeroelastic commands (issue 8): cbm hover, cbm flight, their overrides and bad input.
add_test(NAME cli.aero COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_aero.sh $<TARGET_FILE:cbm> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.aero PROPERTIES TIMEOUT 300)
# Manoeuvres (issue 17): cbm manoeuvre's outputs and bad input.
add_test(NAME cli.manoeuvre COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_manoeuvre.sh $<TARGET_FILE:cbm> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.manoeuvre PROPERTIES TIMEOUT 300)
# Airframe vibration (issue 19): cbm vibration on the SA349/2 examples, CSV and flight.json hub loads, bad input.
add_test(NAME cli.vibration COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_vibration.sh $<TARGET_FILE:cbm> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.vibration PROPERTIES TIMEOUT 300)
# Pitching airfoil (issue 17): cbm airfoil, its models, outputs and bad input.
add_test(NAME cli.airfoil COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_airfoil.sh $<TARGET_FILE:cbm> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.airfoil PROPERTIES TIMEOUT 120)
# Vortex-wake inflow (issue 18): cbm hover / flight with inflow: vortex_wake, wake.json, bad wake keys.
add_test(NAME cli.wake COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_wake.sh $<TARGET_FILE:cbm> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.wake PROPERTIES TIMEOUT 300)
# Hostile inputs (issue 20): a table of inputs, the exit each must give and the words of its message.
add_test(NAME cli.hostile_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs.sh $<TARGET_FILE:cbm> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.hostile_inputs PROPERTIES TIMEOUT 300)
# Outputs that say what they are (issue 20): units, models used, airloads, CSV files, progress lines.
add_test(NAME cli.outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_outputs.sh $<TARGET_FILE:cbm> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.outputs PROPERTIES TIMEOUT 300)
# The scripts check that stderr holds exactly the warnings and the error of a run; progress lines of a
# run slowed down (sanitizers, a loaded machine) must not join them. cli.outputs sets its own value.
set_property(TEST cli.solve cli.grammar cli.strength cli.aero cli.vibration cli.airfoil cli.hostile_inputs cli.outputs cli.wake
             APPEND PROPERTY ENVIRONMENT "CBM_PROGRESS_AFTER_S=1e9")
