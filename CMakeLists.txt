cmake_minimum_required(VERSION 3.25)
project(cycleshade VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The Python module (python/) is a shared object that links the static libraries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CS_BUILD_TESTS "Build the test suite" ON)
option(CS_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(CS_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
# With CS_SANITIZE under clang (the sanitizer build in CI): everything is instrumented for
# coverage, and the fuzz targets are also libFuzzer programs, which CTest runs for a bounded
# time (fuzz/CMakeLists.txt) and scripts/fuzz for long campaigns.
option(CS_LIBFUZZER "Build libFuzzer programs (clang, with CS_SANITIZE)" OFF)
option(CS_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
# CI turns this on (scripts/build): a dependency that scripts/install-deps installs but
# CMake does not find fails the configure, instead of leaving out the code and its tests.
option(CS_REQUIRE_ALL "Fail when an optional dependency is not found" OFF)
# Says that `what` is off because a dependency is missing; an error with CS_REQUIRE_ALL.
function(cs_optional_missing what)
  if(CS_REQUIRE_ALL)
    message(FATAL_ERROR "${what} (CS_REQUIRE_ALL is on: run scripts/install-deps)")
  endif()
  message(STATUS "${what}")
endfunction()

if(CS_BUILD_TESTS)
  enable_testing()  # before any folder adds tests (python/ does)
endif()

# LLVM's lld (Debian's lld, which scripts/install-deps installs) links in about an eighth of
# GNU ld's time (cycleshade: 0.38 against 2.96 s; a minute of CI a build, over about a
# hundred programs); the system's linker where it is missing.
include(CheckLinkerFlag)
check_linker_flag(CXX "-fuse-ld=lld" CS_HAVE_LLD)
if(CS_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Warnings)
include(Sanitizers)

find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math (the study), Boost.Algorithm's strings
# NRRD through teem, the format's reference library. Debian's TeemConfig.cmake exports a
# target pointing into its build tree, so the library is found directly.
find_library(TEEM_LIBRARY teem REQUIRED)
find_path(TEEM_INCLUDE_DIR teem/nrrd.h REQUIRED)
add_library(teem::teem UNKNOWN IMPORTED)
set_target_properties(teem::teem PROPERTIES IMPORTED_LOCATION ${TEEM_LIBRARY} INTERFACE_INCLUDE_DIRECTORIES ${TEEM_INCLUDE_DIR})
# NIfTI through libnifti2 (it reads NIfTI-1 and -2); its CMake config names tools Debian
# does not ship, so the library is found directly too.
find_library(NIFTI_LIBRARY nifti2 REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
add_library(nifti::nifti UNKNOWN IMPORTED)
set_target_properties(nifti::nifti PROPERTIES IMPORTED_LOCATION ${NIFTI_LIBRARY} INTERFACE_INCLUDE_DIRECTORIES ${NIFTI_INCLUDE_DIR}
  INTERFACE_LINK_LIBRARIES ${ZNZ_LIBRARY})

# CAD files through Open CASCADE (scripts/install-deps installs it; builds go on without).
option(CS_WITH_OCCT "Read STEP, IGES and BREP through Open CASCADE" ON)
if(CS_WITH_OCCT)
  find_package(OpenCASCADE QUIET)
  if(NOT OpenCASCADE_FOUND)
    cs_optional_missing("Open CASCADE not found: CAD import is off (scripts/install-deps installs it)")
    set(CS_WITH_OCCT OFF)
  endif()
endif()

# ParaView (Debian 12's paraview-dev, python3-paraview): the Cycle Shading plugin
# (src/paraview), and the VTK that cs::ugrid uses. Debian 12's libvtk9-dev cannot sit
# beside python3-paraview (their Python modules conflict), and paraview-dev's CMake files
# need python3-paraview, so with ParaView installed its VTK serves both (docs/paraview.md).
option(CS_WITH_PARAVIEW "Build the Cycle Shading plugin for ParaView (src/paraview)" ON)
option(CS_WITH_VTK "Read unstructured grids (.vtu) through VTK" ON)
# Debian's python3 (its numpy, pytest and ParaView modules), not another one first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
option(CS_WITH_PYTHON "Build the Python module cycleshade (python/)" ON)
if(CS_WITH_PARAVIEW OR CS_WITH_VTK)
  enable_language(C)  # ParaView's CMake files look for MPI's C interface
  # and name Python3::Module (python3-dev) in VTK's Python target without finding it.
  find_package(Python3 QUIET COMPONENTS Interpreter Development.Module)
  find_package(ParaView 5.11 QUIET COMPONENTS RemotingViews)
endif()
# CI requires it (scripts/build), so that a missing package fails the build, not the plugin's
# tests quietly; then CMake says what it missed.
option(CS_REQUIRE_PARAVIEW "Fail when ParaView's development files are not found" OFF)
if((CS_REQUIRE_PARAVIEW OR CS_REQUIRE_ALL) AND NOT ParaView_FOUND)
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)
endif()
if(CS_WITH_PARAVIEW AND NOT ParaView_FOUND)
  message(STATUS "ParaView not found: no ParaView plugin (scripts/install-deps installs paraview-dev)")
  set(CS_WITH_PARAVIEW OFF)
endif()
if(CS_WITH_PARAVIEW AND CS_SANITIZE)
  # It loads into ParaView's programs, which are not built with the sanitizers' runtime.
  message(STATUS "CS_SANITIZE: no ParaView plugin")
  set(CS_WITH_PARAVIEW OFF)
endif()

# Unstructured grids and the stream tracer comparison through VTK: ParaView's (above) or
# Debian's libvtk9-dev; builds go on without.
if(CS_WITH_VTK)
  find_package(VTK QUIET COMPONENTS CommonCore CommonDataModel IOXML IOLegacy FiltersCore FiltersFlowPaths FiltersVerdict
               OPTIONAL_COMPONENTS RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2 IOImage)
  if(NOT VTK_FOUND)
    cs_optional_missing("VTK not found: unstructured grids are off (scripts/install-deps installs ParaView's)")
    set(CS_WITH_VTK OFF)
  else()
    message(STATUS "VTK ${VTK_VERSION} from ${VTK_DIR}")
  endif()
endif()

add_subdirectory(src/core)
add_subdirectory(src/geom)
add_subdirectory(src/flow)
add_subdirectory(src/io)
add_subdirectory(src/render)
add_subdirectory(src/study)
if(CS_WITH_OCCT)
  add_subdirectory(src/cad)
endif()
if(CS_WITH_VTK)
  add_subdirectory(src/ugrid)
endif()
# Dear ImGui for the windows, and its font for the pictures' labels, legends and the study
# report's plots (cs::report, which the scene library draws the annotations with).
include(DearImGui)
add_subdirectory(src/report)
add_subdirectory(src/scene)
add_subdirectory(src/view)
if(CS_WITH_PARAVIEW)
  add_subdirectory(src/paraview)
endif()
add_subdirectory(apps/cycleshade)
if(CS_WITH_PYTHON AND CS_SANITIZE)
  # A shared object built with the sanitizers cannot load into Debian's python3.
  message(STATUS "CS_SANITIZE: no Python module")
  set(CS_WITH_PYTHON OFF)
endif()
if(CS_WITH_PYTHON)
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  add_subdirectory(python)
endif()
if(CS_WITH_GLFW)
  add_subdirectory(apps/cycleshade-view)
  add_subdirectory(apps/cycleshade-study)
endif()
if(CS_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(CS_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
