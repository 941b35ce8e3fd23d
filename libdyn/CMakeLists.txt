# libdyn: rotating-beam dynamics and the aeroelastic coupling (cbm::dyn). Depends on libbeam's types
# and libaero's models; Spectra private here. Knows beam properties, not files of blades.
add_library(cbm_dyn
  src/blade_model.cpp
  src/rotor_model.cpp
  src/beam_mesh.cpp
  src/beam_system.cpp
  src/eigen_solver.cpp
  src/steady_assembly.cpp
  src/steady_state.cpp
  src/mode_kind.cpp
  src/fanplot.cpp
  src/fanplot_io.cpp
  src/svg_plot.cpp
  src/modes_io.cpp
  src/aeroelastic/aero_json.cpp
  src/aeroelastic/aero_svg.cpp
  src/aeroelastic/airframe_coupling.cpp
  src/aeroelastic/analysis.cpp
  src/aeroelastic/blade_aero.cpp
  src/aeroelastic/blade_loads.cpp
  src/aeroelastic/manoeuvre.cpp
  src/aeroelastic/modal_model.cpp
  src/aeroelastic/periodic.cpp
  src/aeroelastic/time_march.cpp
  src/aeroelastic/unsteady_sections.cpp
  src/aeroelastic/wake_inflow.cpp
  # Airframe forced response (`cbm vibration`): FORMATS.md section 12, NASA TM 102794.
  src/airframe/airframe_model.cpp
  src/airframe/airframe_loads.cpp
  src/airframe/airframe_response.cpp
  src/airframe/airframe_changes.cpp
  src/airframe/airframe_io.cpp
  src/airframe/airframe_svg.cpp
)
add_library(cbm::dyn ALIAS cbm_dyn)
target_include_directories(cbm_dyn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
find_path(SPECTRA_INCLUDE_DIR Spectra/SymEigsSolver.h REQUIRED)
target_include_directories(cbm_dyn SYSTEM PRIVATE ${SPECTRA_INCLUDE_DIR})
target_link_libraries(cbm_dyn
  PUBLIC cbm::beam cbm::aero cbm::core Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt cbm_warnings)
