# The `cbm` executable: one file per subcommand, registered in main.cpp.
add_executable(cbm main.cpp print_matrices.cpp cmd_solve.cpp cmd_fanplot.cpp cmd_modes.cpp rotor_options.cpp progress.cpp cmd_section.cpp cmd_blade.cpp cmd_aero.cpp)
target_link_libraries(cbm PRIVATE cbm::rotor fmt::fmt nlohmann_json::nlohmann_json cbm_warnings)
# `cbm mc` (issue 12): Monte-Carlo studies through libmc.
target_sources(cbm PRIVATE cmd_mc.cpp)
target_link_libraries(cbm PRIVATE cbm::mc)
# `cbm vibration` (issue 19): airframe forced response, libdyn's airframe.hpp.
target_sources(cbm PRIVATE cmd_vibration.cpp)
# `cbm airfoil` (issue 17): the pitching airfoil of libaero (cbm/aero/airfoil_run.hpp).
target_sources(cbm PRIVATE cmd_airfoil.cpp)
# `cbm manoeuvre` (issue 17): the time march through a manoeuvre (cbm/dyn/manoeuvre.hpp).
target_sources(cbm PRIVATE cmd_manoeuvre.cpp)
