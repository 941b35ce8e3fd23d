# libaero tests: airfoil tables and models, inflow models, unsteady airfoil models, the vortex wake (each
# alone, no structure).
add_executable(test_aero
  test_airfoil.cpp
  test_inflow.cpp
  test_unsteady_attached.cpp
  test_unsteady_stall.cpp
  test_unsteady_constants.cpp
  test_unsteady_figures.cpp
  test_wake_kernel.cpp
  test_wake_hover.cpp
  test_wake_flight.cpp
  test_wake_input.cpp
  test_wake_invariants.cpp
)
target_link_libraries(test_aero PRIVATE cbm::aero GTest::gtest_main nlohmann_json::nlohmann_json cbm_warnings)
target_compile_definitions(test_aero PRIVATE CBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_aero DISCOVERY_TIMEOUT 60)
