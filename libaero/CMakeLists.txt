# libaero: rotor aerodynamics without structure (cbm::aero): airfoil tables and models, inflow models,
# the vortex wake, the blade element of a moving section, hub-load transforms. Never depends on libbeam
# or libdyn.
add_library(cbm_aero
  src/airfoil.cpp
  src/airfoil_builtin.cpp
  src/airfoil_c81.cpp
  src/inflow.cpp
  src/inflow_peters_he.cpp
  src/blade_element.cpp
  src/hub_loads.cpp
  src/rotor_aero.cpp
  src/wake_kernel.cpp
  src/wake_spec.cpp
  src/wake_loading.cpp
  src/wake_geometry.cpp
  src/wake_segments.cpp
  src/wake_induced.cpp
  src/wake_relaxation.cpp
  src/vortex_wake.cpp
  src/wake_output.cpp
)
add_library(cbm::aero ALIAS cbm_aero)
target_include_directories(cbm_aero PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_link_libraries(cbm_aero PUBLIC cbm::core Eigen3::Eigen PRIVATE fmt::fmt nlohmann_json::nlohmann_json cbm_warnings)
# The Biot-Savart sum is the wake's cost: sqrt without the errno path lets it run as a vector loop.
set_source_files_properties(src/wake_kernel.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
