# libaero: rotor aerodynamics without structure (cbm::aero): airfoil tables and models, unsteady airfoil
# models and the pitching-airfoil driver, inflow models, the vortex wake, the blade element of a moving
# section, hub-load transforms. Never depends on libbeam or libdyn.
add_library(cbm_aero
  src/airfoil.cpp
  src/airfoil_builtin.cpp
  src/airfoil_c81.cpp
  src/inflow.cpp
  src/inflow_peters_he.cpp
  src/blade_element.cpp
  src/hub_loads.cpp
  src/rotor_aero.cpp
  # vortex wake (issue 18): cbm/aero/vortex_wake.hpp
  src/wake_kernel.cpp
  src/wake_spec.cpp
  src/wake_loading.cpp
  src/wake_geometry.cpp
  src/wake_segments.cpp
  src/wake_induced.cpp
  src/wake_relaxation.cpp
  src/vortex_wake.cpp
  src/wake_output.cpp
  # unsteady airfoil aerodynamics (issue 17): cbm/aero/unsteady.hpp
  src/unsteady_constants.cpp
  src/unsteady_constants_io.cpp
  src/unsteady_static.cpp
  src/unsteady_attached.cpp
  src/unsteady_separation.cpp
  src/unsteady_airfoil.cpp
  src/unsteady_periodic.cpp
  # the pitching-airfoil driver of `cbm airfoil` (FORMATS.md section 11): cbm/aero/airfoil_run.hpp
  src/airfoil_run.cpp
  src/airfoil_run_output.cpp
)
add_library(cbm::aero ALIAS cbm_aero)
target_include_directories(cbm_aero PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_link_libraries(cbm_aero PUBLIC cbm::core Eigen3::Eigen PRIVATE fmt::fmt nlohmann_json::nlohmann_json cbm_warnings)
# The Biot-Savart sum is the wake's cost: sqrt without the errno path lets it run as a vector loop.
set_source_files_properties(src/wake_kernel.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
