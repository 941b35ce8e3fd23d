# Benchmarks: run on demand (`make bench`), never as timed tests. Each prints problem size and times.
add_custom_target(benchmarks)

add_executable(bench_section_solver bench_section_solver.cpp)
target_link_libraries(bench_section_solver PRIVATE cbm::beam cbm_warnings)
add_dependencies(benchmarks bench_section_solver)

# libcbm benchmarks (issue 3) below, inside if(CBM_WITH_CBM).
if(CBM_WITH_CBM)
  add_executable(bench_cbm_section bench_cbm_section.cpp)
  target_link_libraries(bench_cbm_section PRIVATE cbm::cbm cbm_warnings)
  target_compile_definitions(bench_cbm_section PRIVATE CBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(benchmarks bench_cbm_section)
  add_executable(bench_windio bench_windio.cpp)
  target_link_libraries(bench_windio PRIVATE cbm::cbm cbm_warnings)
  target_compile_definitions(bench_windio PRIVATE CBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(benchmarks bench_windio)
endif()

# libdyn benchmarks (issue 4) below.
if(CBM_WITH_DYN)
  add_executable(bench_dyn_fanplot bench_dyn_fanplot.cpp)
  target_link_libraries(bench_dyn_fanplot PRIVATE cbm::dyn cbm_warnings)
  add_dependencies(benchmarks bench_dyn_fanplot)
endif()

# The whole UH-60A chain (issue 4): SONATA sections through libcbm's blade analysis, then the fan plot.
if(CBM_WITH_CBM AND CBM_WITH_DYN)
  add_executable(bench_chain_uh60a bench_chain_uh60a.cpp)
  target_link_libraries(bench_chain_uh60a PRIVATE cbm::rotor fmt::fmt cbm_warnings)
  target_compile_definitions(bench_chain_uh60a PRIVATE CBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(benchmarks bench_chain_uh60a)
endif()

# `cbm solve` as a whole process (issue 9): the tube of bench_section_solver through the CLI binary.
if(TARGET cbm)
  add_executable(bench_solve_process bench_solve_process.cpp)
  target_link_libraries(bench_solve_process PRIVATE cbm::beam cbm_warnings)
  target_compile_definitions(bench_solve_process PRIVATE CBM_EXE="$<TARGET_FILE:cbm>")
  add_dependencies(bench_solve_process cbm)
  add_dependencies(benchmarks bench_solve_process)
endif()

# Strength (issue 11): recovery and all criteria on the UH-60A 0.40R section for 100 load cases.
if(CBM_WITH_CBM)
  add_executable(bench_strength bench_strength.cpp)
  target_link_libraries(bench_strength PRIVATE cbm::cbm cbm_warnings)
  target_compile_definitions(bench_strength PRIVATE CBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(benchmarks bench_strength)
endif()

# Monte-Carlo studies (issue 12): cost of one sample by phase and the threaded throughput.
if(CBM_WITH_CBM AND CBM_WITH_DYN)
  add_executable(bench_mc bench_mc.cpp)
  target_link_libraries(bench_mc PRIVATE cbm::mc cbm_warnings)
  target_compile_definitions(bench_mc PRIVATE CBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(benchmarks bench_mc)
endif()

# Aeroelastic UH-60A (issue 8): trimmed forward flight, hover sweep, whole `cbm flight`.
if(CBM_WITH_CBM AND CBM_WITH_DYN)
  add_executable(bench_aero_uh60a bench_aero_uh60a.cpp)
  target_link_libraries(bench_aero_uh60a PRIVATE cbm::rotor fmt::fmt cbm_warnings)
  target_compile_definitions(bench_aero_uh60a PRIVATE CBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CBM_EXE="$<TARGET_FILE:cbm>")
  add_dependencies(bench_aero_uh60a cbm)
  add_dependencies(benchmarks bench_aero_uh60a)
endif()

# Vortex wake (issue 18): time and memory against wake size, UH-60A-like hover and forward flight.
add_executable(bench_wake bench_wake.cpp)
target_link_libraries(bench_wake PRIVATE cbm::aero cbm_warnings)
target_include_directories(bench_wake PRIVATE ${CMAKE_SOURCE_DIR}/tests/aero)  # the tests' minimal lifting line
add_dependencies(benchmarks bench_wake)
# Airframe vibration (issue 19): `cbm vibration` on the 20-mode SA349/2 SAMCEF airframe, phases and process.
if(CBM_WITH_CBM AND CBM_WITH_DYN)
  add_executable(bench_vibration bench_vibration.cpp)
  target_link_libraries(bench_vibration PRIVATE cbm::dyn cbm_warnings)
  target_compile_definitions(bench_vibration PRIVATE CBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CBM_EXE="$<TARGET_FILE:cbm>")
  add_dependencies(bench_vibration cbm)
  add_dependencies(benchmarks bench_vibration)
endif()
# Unsteady airfoil models (issue 17): step() cost per model and airfoil, a rotor revolution's worth,
# the periodic response of a station, and `cbm airfoil`.
add_executable(bench_airfoil bench_airfoil.cpp)
target_link_libraries(bench_airfoil PRIVATE cbm::aero cbm_warnings)
target_compile_definitions(bench_airfoil PRIVATE CBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(TARGET cbm)
  target_compile_definitions(bench_airfoil PRIVATE CBM_EXE="$<TARGET_FILE:cbm>")
  add_dependencies(bench_airfoil cbm)
endif()
add_dependencies(benchmarks bench_airfoil)
# Vortex wake in the rotor analysis (issue 18 section 4): UH-60A hover, sweep and trimmed flight with the wake.
if(CBM_WITH_CBM AND CBM_WITH_DYN)
  add_executable(bench_wake_rotor bench_wake_rotor.cpp)
  target_link_libraries(bench_wake_rotor PRIVATE cbm::rotor cbm_warnings)
  target_compile_definitions(bench_wake_rotor PRIVATE CBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(benchmarks bench_wake_rotor)
endif()
