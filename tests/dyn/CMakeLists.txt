# libdyn tests (issue 4).
add_executable(test_dyn
  test_cantilever.cpp
  test_rotating.cpp
  test_coupling.cpp
  test_fanplot.cpp
  test_steady.cpp
  test_swept.cpp
  test_aero_flapping.cpp
  test_aero_loads.cpp
  test_aero_trim.cpp
  test_aero_hover.cpp
  test_aero_periodic.cpp
  test_aero_gravity.cpp
  test_aero_wake.cpp
  test_manoeuvre.cpp
  test_dissimilar.cpp
  test_nonstructural.cpp
  test_mode_kind.cpp
  test_mode_capacity.cpp
  test_airframe_response.cpp
  test_airframe_input.cpp
  test_airframe_coupling.cpp
)
target_link_libraries(test_dyn PRIVATE cbm::dyn GTest::gtest_main nlohmann_json::nlohmann_json cbm_warnings)
target_compile_definitions(test_dyn PRIVATE CBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_dyn DISCOVERY_TIMEOUT 60)
