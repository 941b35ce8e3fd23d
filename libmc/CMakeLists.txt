# libmc: Monte-Carlo uncertainty studies (cbm::mc, issue 12). SQLite and MPI stay private here.
add_library(cbm_mc
  src/study.cpp
  src/sampling.cpp
  src/sha256.cpp
  src/baseline.cpp
  src/design.cpp
  src/stages.cpp
  src/evaluate.cpp
  src/store.cpp
  src/statistics.cpp
  src/plots.cpp
  src/run.cpp
  src/run_mpi.cpp
)
add_library(cbm::mc ALIAS cbm_mc)
target_include_directories(cbm_mc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_link_libraries(cbm_mc
  PUBLIC cbm::rotor Eigen3::Eigen
  PRIVATE SQLite::SQLite3 yaml-cpp nlohmann_json::nlohmann_json fmt::fmt Threads::Threads ${CMAKE_DL_LIBS} cbm_warnings)
if(CBM_MC_WITH_MPI)
  target_link_libraries(cbm_mc PRIVATE MPI::MPI_CXX)
  target_compile_definitions(cbm_mc PRIVATE CBM_MC_WITH_MPI=1)
endif()
