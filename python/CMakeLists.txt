# The Python module `cbm` (FORMATS.md section 9), built into <build>/python/ (`make python`).
# Debian's interpreter (/usr/bin/python3, with python3-dev, python3-numpy, pybind11-dev) unless
# CBM_PYTHON names another one: a python3 earlier on PATH (pyenv, conda) is not picked up.
set(Python_EXECUTABLE ${CBM_PYTHON})
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation (a serial LTRANS step in every build, for nothing: the
# module's own code is thin bindings, the work is in the static libraries, which are not LTO-built).
pybind11_add_module(cbm_python MODULE NO_EXTRAS src/module.cpp src/py_section.cpp src/py_rotor.cpp src/py_airframe.cpp src/py_aero.cpp)
set_target_properties(cbm_python PROPERTIES OUTPUT_NAME cbm LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(cbm_python PRIVATE cbm::rotor fmt::fmt cbm_warnings)

if(CBM_BUILD_TESTS)
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CBM_EXE=$<TARGET_FILE:cbm>;CBM_SOURCE_DIR=${CMAKE_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
