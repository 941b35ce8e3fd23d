# libcore tests: the shared utilities (Fourier series, strict YAML, the SVG writer) alone.
add_executable(test_core
  test_fourier.cpp
  test_strict_yaml.cpp
  test_svg.cpp
)
target_link_libraries(test_core PRIVATE cbm::core GTest::gtest_main cbm_warnings)
target_compile_definitions(test_core PRIVATE CBM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)
