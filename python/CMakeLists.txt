# The Python module `cycleshade` (pybind11 from Debian): _cycleshade, a shared object over
# cs::scene and cs::render, and the package around it, laid out in build/python/ so that
# `PYTHONPATH=build/python python3` imports it (scripts/python does that).
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  cs_optional_missing("pybind11 not found: no Python module (scripts/install-deps installs pybind11-dev)")
  return()
endif()
pybind11_add_module(_cycleshade NO_EXTRAS
  src/module.cpp
  src/watch.cpp
  src/keywords.cpp
  src/arrays.cpp
  src/frame.cpp
  src/scenes.cpp
  src/rendering.cpp
  src/shading.cpp
  src/flow.cpp
  src/cad.cpp)
target_link_libraries(_cycleshade PRIVATE cs::scene cs::render cs::io cs::report)
# pybind11's headers, parsed once for the module's files instead of once each (CI's time).
target_precompile_headers(_cycleshade PRIVATE <pybind11/pybind11.h> <pybind11/stl.h> <pybind11/numpy.h>)
set(package_dir ${CMAKE_BINARY_DIR}/python/cycleshade)
set_target_properties(_cycleshade PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
cs_set_warnings(_cycleshade)
add_custom_command(OUTPUT ${package_dir}/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/cycleshade/__init__.py ${package_dir}/__init__.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cycleshade/__init__.py)
add_custom_target(python_package ALL DEPENDS ${package_dir}/__init__.py _cycleshade)

# pytest (python3-pytest), one CTest test a file so that they run in parallel.
if(CS_BUILD_TESTS)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(file ${python_tests})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME python/${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    set_tests_properties(python/${name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CS_CYCLESHADE_EXE=$<TARGET_FILE:cycleshade>;CS_TEST_OUTPUT_DIR=${CMAKE_BINARY_DIR}/test-output/python")
  endforeach()
  # The notebook-style example, whole (docs/python.md).
  add_test(NAME python/example COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/notebook.py
           ${CMAKE_BINARY_DIR}/test-output/python/example)
  set_tests_properties(python/example PROPERTIES LABELS python ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endif()
