# libcbm: geometry, layup topology and meshing (cbm::cbm). OpenCASCADE and CGAL stay private here,
# each in one small translation unit (bspline.cpp, core_mesh.cpp) to keep compile times down.
find_package(OpenCASCADE REQUIRED CONFIG)
# The OCC imported targets name libtbb.so (a -dev symlink that is not installed); the shared
# libraries themselves carry their runtime dependencies, so link them by file.
set(CBM_OCC_LIBS)
foreach(lib TKernel TKMath TKG2d TKG3d TKGeomBase TKGeomAlgo)
  find_library(CBM_OCC_${lib} NAMES ${lib} HINTS ${OpenCASCADE_LIBRARY_DIR} REQUIRED NO_CACHE)
  list(APPEND CBM_OCC_LIBS ${CBM_OCC_${lib}})
endforeach()
find_package(CGAL REQUIRED)

add_library(cbm_cbm
  src/version.cpp
  src/airfoil.cpp
  src/bspline.cpp
  src/geometry.cpp
  src/polyline.cpp
  src/yaml_util.cpp
  src/layup_yaml.cpp
  src/layering.cpp
  src/webs.cpp
  src/trim_mass.cpp
  src/trim_overlay.cpp
  src/core_mesh.cpp
  src/polygon_split.cpp
  src/mesh_assembly.cpp
  src/section_builder.cpp
  src/section_svg.cpp
  src/section_picture.cpp
  src/blade_common.cpp
  src/blade_reader.cpp
  src/pchip.cpp
  src/windio_reader.cpp
  src/windio_station.cpp
  src/plot_svg.cpp
  src/dymore_export.cpp
  src/strength_svg.cpp
  src/section_analysis.cpp
  src/blade_analysis.cpp
  src/blade_strength.cpp
)
add_library(cbm::cbm ALIAS cbm_cbm)
# The version has one source: project() in the top-level CMakeLists.txt.
set_source_files_properties(src/version.cpp PROPERTIES COMPILE_DEFINITIONS "CBM_VERSION=\"${PROJECT_VERSION}\"")
target_include_directories(cbm_cbm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_include_directories(cbm_cbm SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(cbm_cbm
  PUBLIC cbm::beam
  PRIVATE ${CBM_OCC_LIBS} CGAL::CGAL yaml-cpp fmt::fmt cbm_warnings)
