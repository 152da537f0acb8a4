# The Python package `ethoarena` (docs/python.md): the pybind11 extension ethoarena._core over
# core/five, core/friq and core/sst, and the pure-Python wrappers in python/ethoarena. Built into
# ${CMAKE_BINARY_DIR}/python (PYTHONPATH for tests and users of the build tree) and installed to
# Debian's layout under the prefix (lib/python3.X/dist-packages/ethoarena: on sys.path for /usr/local).
# The Debian packages pybind11-dev and python3-numpy are for /usr/bin/python3, so that is the
# interpreter unless -DPython3_EXECUTABLE says otherwise (a pyenv or venv python may lack numpy).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

# The extension is a shared object, so the static libraries it links need position-independent code.
set_target_properties(ethoarena_common ethoarena_five ethoarena_friq ethoarena_automaton ethoarena_sst
  ethoarena_physics
  PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(ETHOARENA_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
# NO_EXTRAS: no link-time optimisation (minutes of linking on the 2-core CI for nothing measurable).
pybind11_add_module(ethoarena_python MODULE NO_EXTRAS
  src/module.cpp src/five_bindings.cpp src/friq_bindings.cpp src/sst_bindings.cpp)
target_link_libraries(ethoarena_python PRIVATE ethoarena_five ethoarena_friq ethoarena_sst ethoarena_common)
set_target_properties(ethoarena_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${ETHOARENA_PYTHON_DIR}/ethoarena)

set(ETHOARENA_PYTHON_SOURCES __init__.py five.py friq.py sst.py)
foreach(f IN LISTS ETHOARENA_PYTHON_SOURCES)
  configure_file(ethoarena/${f} ${ETHOARENA_PYTHON_DIR}/ethoarena/${f} COPYONLY)
endforeach()

set(ETHOARENA_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages CACHE STRING
    "Where `cmake --install` puts the ethoarena Python package (relative to the prefix)")
install(TARGETS ethoarena_python LIBRARY DESTINATION ${ETHOARENA_PYTHON_INSTALL_DIR}/ethoarena
        COMPONENT python)
list(TRANSFORM ETHOARENA_PYTHON_SOURCES PREPEND ethoarena/)
install(FILES ${ETHOARENA_PYTHON_SOURCES} DESTINATION ${ETHOARENA_PYTHON_INSTALL_DIR}/ethoarena
        COMPONENT python)

if(ETHOARENA_TESTS)
  add_test(NAME python.ethoarena
           COMMAND ${Python3_EXECUTABLE} -m unittest -v test_ethoarena
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(python.ethoarena PROPERTIES
    LABELS "unit;python"
    TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${ETHOARENA_PYTHON_DIR};ETHOARENA_TEST_DATA_DIR=${CMAKE_SOURCE_DIR}/tests/data;ETHOARENA_SCENES=${CMAKE_SOURCE_DIR}/scenes;PYTHONDONTWRITEBYTECODE=1")
endif()
