# The rotor layer (cbm::rotor): the only library that knows both libcbm and libdyn. Rotor files with
# every blade source (SONATA blades meshed and solved here, beam_properties.json, BeamDyn files,
# inline stations), the blade outputs of `cbm blade`, and the one-call analyses (modes, fan plot,
# hover, flight, strength over the revolution). cbm/cbm.hpp, the umbrella header, lives here.
add_library(cbm_rotor
  src/rotor_io.cpp
  src/rotor_blocks.cpp
  src/aero_io.cpp
  src/sonata_placement.cpp
  src/blade_axis.cpp
  src/beam_properties.cpp
  src/beamdyn_io.cpp
  src/blade_dyn.cpp
  src/blade_outputs.cpp
  src/rotor_analysis.cpp
  src/input_checks.cpp
  src/aero_outputs.cpp
  src/flight_strength.cpp
)
add_library(cbm::rotor ALIAS cbm_rotor)
target_include_directories(cbm_rotor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_link_libraries(cbm_rotor
  PUBLIC cbm::cbm cbm::dyn cbm::aero cbm::beam cbm::core
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json fmt::fmt cbm_warnings)
