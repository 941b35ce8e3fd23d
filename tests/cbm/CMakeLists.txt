# libcbm tests (issue 3).
add_executable(test_cbm
  test_airfoil.cpp
  test_geometry.cpp
  test_layup_reader.cpp
  test_mesh_box.cpp
  test_helpers.cpp
  test_cus_box_layup.cpp
  test_segments.cpp
  test_airfoil_section.cpp
  test_random_layups.cpp
  test_blade.cpp
  test_options.cpp
  test_strength_layup.cpp
  test_outer_shapes.cpp
  test_te_filler.cpp
  test_reader_checks.cpp
  test_resolution_warning.cpp
  test_windio.cpp
  test_te_family.cpp
)
target_link_libraries(test_cbm PRIVATE cbm::cbm GTest::gtest_main cbm_warnings)
target_compile_definitions(test_cbm PRIVATE CBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The PCHIP interpolant is private to libcbm (libcbm/src/pchip.hpp); its test reaches it here.
target_include_directories(test_cbm PRIVATE ${CMAKE_SOURCE_DIR}/libcbm/src)
gtest_discover_tests(test_cbm DISCOVERY_TIMEOUT 60)

# Command-line tests of `cbm section` and `cbm blade` (the executable exists when libdyn is built too).
if(TARGET cbm)
  add_test(NAME cli.section COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_section.sh $<TARGET_FILE:cbm> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli.section PROPERTIES TIMEOUT 180)
  set_property(TEST cli.section APPEND PROPERTY ENVIRONMENT "CBM_PROGRESS_AFTER_S=1e9")  # stderr: warnings and errors only
endif()
