include(GoogleTest)

# cs_test(NAME LABEL SOURCES... LIBS ...): one GoogleTest executable, its cases registered
# with CTest under LABEL (unit: CPU only; integration: runs the cycleshade program).
function(cs_test name label)
  # LOCK: a resource the tests take one at a time (ctest's RESOURCE_LOCK); TIMEOUT: seconds
  # each case may take (ctest's own default, 1500, where not given).
  cmake_parse_arguments(T "" "LOCK;TIMEOUT" "LIBS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    CS_CYCLESHADE_EXE="$<TARGET_FILE:cycleshade>"
    CS_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
    CS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  cs_set_warnings(${name})
  # The tests' own code needs little optimisation: -O1 (-O0 under the sanitizers) compiles it
  # in a third to two thirds of the time and keeps CI within its time; the libraries and
  # programs under test keep the build type's optimisation.
  if(CS_SANITIZE)
    target_compile_options(${name} PRIVATE -O0)
  else()
    target_compile_options(${name} PRIVATE -O1)
  endif()
  # GoogleTest's header is two thirds of a test file's compile time: it is precompiled once,
  # with the first test (core_test), and reused by the others (same flags and definitions).
  if(name STREQUAL "core_test")
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <algorithm> <cmath> <filesystem> <string> <vector>)
  else()
    target_precompile_headers(${name} REUSE_FROM core_test)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # With the header in front, GCC 12 warns falsely inside libstdc++'s string copy in some
    # tests ("exceeds maximum object size", "pointer overflow", "reading N bytes from a region
    # of size 16": GCC bugs 105329, 105651).
    target_compile_options(${name} PRIVATE -Wno-stringop-overflow -Wno-stringop-overread -Wno-array-bounds)
  endif()

  set(properties LABELS ${label})
  if(T_ENVIRONMENT)
    list(APPEND properties ENVIRONMENT "${T_ENVIRONMENT}")
  endif()
  if(T_LOCK)
    # Tests sharing a lock run one after another: started first (a high COST), that chain
    # runs beside the others instead of alone after them (minutes of CI on 2 cores).
    list(APPEND properties RESOURCE_LOCK ${T_LOCK} COST 1000)
  endif()
  if(T_TIMEOUT)
    list(APPEND properties TIMEOUT ${T_TIMEOUT})
  endif()
  gtest_discover_tests(${name} PROPERTIES ${properties} DISCOVERY_TIMEOUT 60)
endfunction()

file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-output)

cs_test(core_test unit
  core/profile_test.cpp
  core/mapping_function_test.cpp
  core/mapping_table_test.cpp
  core/reflection_test.cpp
  core/reflection_lines_test.cpp
  core/hatching_test.cpp
  core/illumination_test.cpp
  core/shading_model_test.cpp
  core/presets_test.cpp
  core/colour_map_test.cpp
  core/curvature_test.cpp
  core/analysis_test.cpp
  LIBS cs::core)

cs_test(geom_test unit
  geom/camera_test.cpp
  geom/view_fit_test.cpp
  geom/analytic_surfaces_test.cpp
  geom/builtin_scenes_test.cpp
  geom/triangle_mesh_test.cpp
  geom/smooth_normals_test.cpp
  geom/volume_test.cpp
  geom/curvature_test.cpp
  LIBS cs::geom)

cs_test(flow_test unit
  flow/integrate_test.cpp
  flow/resolution_kink_test.cpp
  flow/surface_flow_test.cpp
  LIBS cs::flow cs::core)

cs_test(io_test unit
  io/image_writers_test.cpp
  io/preset_json_test.cpp
  io/camera_json_test.cpp
  io/mesh_import_test.cpp
  io/binary_stl_test.cpp
  io/vtk_field_test.cpp
  io/grid_readers_test.cpp
  io/volume_file_test.cpp
  io/hostile_grids_test.cpp
  io/transfer_function_file_test.cpp
  io/ply_check_test.cpp
  io/isolated_read_test.cpp
  io/read_policy_test.cpp
  LIBS cs::io assimp::assimp ZLIB::ZLIB nifti::nifti)

cs_test(study_test unit
  study/study_config_test.cpp
  study/trial_plan_test.cpp
  study/results_log_test.cpp
  study/study_session_test.cpp
  study/trackball_test.cpp
  study/anova_test.cpp
  study/study_analysis_test.cpp
  LIBS cs::study)

cs_test(report_test unit report/analysis_legend_test.cpp report/legend_test.cpp report/edge_labels_test.cpp LIBS cs::report)

cs_test(render_test unit
  render/cpu_renderer_test.cpp
  render/locked_patterns_test.cpp
  render/mapping_plot_test.cpp
  render/antialiasing_test.cpp
  render/curve_pass_test.cpp
  render/volume_render_test.cpp
  render/surface_analysis_test.cpp
  render/transparent_background_test.cpp
  render/sample_offsets_test.cpp
  LIBS cs::render)

if(CS_WITH_GL)
  # Mesa's llvmpipe keeps allocations to process exit that LeakSanitizer reports (in the
  # driver, not here): leak checks are off for the GL tests; address checks stay on.
  cs_test(render_gltest gltest render/gl_parity_gltest.cpp render/surface_analysis_gltest.cpp render/gpu_layout_gltest.cpp
          render/program_variants_gltest.cpp render/render_to_texture_gltest.cpp render/scene_buffers_gltest.cpp
          LIBS cs::render
          ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
if(CS_WITH_GLFW)
  # Without a display (as in CI) the windowed context must fail in one clear line.
  cs_test(glfw_context_test unit render/glfw_context_test.cpp LIBS cs::render)
  target_include_directories(glfw_context_test PRIVATE ${PROJECT_SOURCE_DIR}/src/render)
endif()

if(TARGET cs::cad)
  # The parts are made with Open CASCADE in the test itself; the module under test only
  # sees the files they are written to.
  cs_test(cad_test unit cad/cad_model_test.cpp cad/edge_report_test.cpp cad/exact_normals_render_test.cpp cad/exact_curvature_test.cpp cad/shape_transfer_test.cpp cad/test_parts.cpp
          LIBS cs::cad cs::render TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKMesh
          TKXSBase TKSTEP TKXCAF TKCDF TKLCAF TKCAF TKXDESTEP)
  target_include_directories(cad_test SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_include_directories(cad_test PRIVATE ${PROJECT_SOURCE_DIR}/src/cad)  # shape_transfer.h, private to src/cad
endif()

# cs::scene: the loader, the format registry, and the option table (through the CLI's
# registration of it, cs::cli); the programs' TerminalReporter.
cs_test(scene_test unit
  scene/formats_test.cpp
  scene/hostile_corpus_load_test.cpp
  scene/load_scene_test.cpp
  scene/option_table_test.cpp
  scene/option_ranges_test.cpp
  scene/terminal_reporter_test.cpp
  scene/up_axis_test.cpp
  LIBS cs::scene cs::cli)

cs_test(cli_test integration
  integration/cli_aov_test.cpp
  integration/cli_errors_test.cpp
  integration/cli_flow_test.cpp
  integration/cli_legend_test.cpp
  integration/cli_volume_test.cpp
  integration/cli_run.cpp
  LIBS cs::io cs::core)
target_compile_definitions(cli_test PRIVATE CS_HAVE_GL=$<BOOL:${CS_WITH_GL}>)
if(TARGET cs::cad)
  cs_test(cli_cad_test integration integration/cli_cad_test.cpp integration/cli_continuity_test.cpp
          integration/cli_run.cpp cad/test_parts.cpp
          LIBS cs::io cs::cad nlohmann_json::nlohmann_json)
  target_include_directories(cli_cad_test SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  add_dependencies(cli_cad_test cycleshade)
endif()
add_dependencies(cli_test cycleshade)

# The hostile corpus (tests/data/make-bad-inputs) through render, continuity and streamlines:
# each case a second or less (the zip bomb five), about a minute a test on 2 cores; the
# timeout catches a reader that hangs.
cs_test(hostile_corpus_test integration integration/hostile_corpus_test.cpp integration/cli_run.cpp TIMEOUT 600
  LIBS cs::core)
add_dependencies(hostile_corpus_test cycleshade)

if(TARGET cs::ugrid)
  # VTK's vtkCellSizeFilter: the reference for our cell volumes.
  cs_test(ugrid_test unit
    ugrid/vtk_interop_test.cpp
    ugrid/vtk_xml_counts_test.cpp
    ugrid/vtk_legacy_cells_test.cpp
    LIBS cs::ugrid cs::io VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy VTK::FiltersVerdict)
  # The .vtp export read back by VTK's reader.
  cs_test(line_export_test unit io/line_export_test.cpp LIBS cs::io cs::flow VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
endif()

cs_test(study_cli_test integration study/study_analyze_cli_test.cpp LIBS cs::study cs::io)
add_dependencies(study_cli_test cycleshade)

# ParaView (pvpython, mpirun pvbatch) under Xvfb with our shader-replacement presets, and
# with the Cycle Shading plugin where it is built.
cs_test(paraview_test integration paraview/paraview_test.cpp LIBS cs::io LOCK xvfb)
add_dependencies(paraview_test cycleshade paraview_presets)
if(TARGET CycleShading)
  target_compile_definitions(paraview_test PRIVATE CS_PARAVIEW_PLUGIN_DIR="${CMAKE_BINARY_DIR}/paraview-plugins/CycleShading")
  add_dependencies(paraview_test CycleShading)
endif()

if(TARGET cycleshade-study)
  # The study program under Xvfb, scripted.
  # Window tests take turns: each starts an Xvfb of its own, and the viewer's drags are
  # timed as a hand makes them, which a second window program on 2 cores can upset.
  cs_test(study_window_test integration study/study_xvfb_test.cpp LIBS cs::study cs::io LOCK xvfb)
  target_compile_definitions(study_window_test PRIVATE CS_STUDY_EXE="$<TARGET_FILE:cycleshade-study>")
  add_dependencies(study_window_test cycleshade-study cycleshade)
endif()

# The viewer's windowless parts (cs::view).
cs_test(view_test unit view/orbit_camera_test.cpp view/drag_gesture_test.cpp view/render_command_line_test.cpp view/viewer_parts_test.cpp
        LIBS cs::view)
if(TARGET cycleshade-view)
  # The real viewer under Xvfb with xdotool's input events.
  cs_test(viewer_test integration view/viewer_xvfb_test.cpp LIBS cs::io LOCK xvfb)
  target_compile_definitions(viewer_test PRIVATE CS_VIEWER_EXE="$<TARGET_FILE:cycleshade-view>")
  add_dependencies(viewer_test cycleshade-view cycleshade)
endif()

# The README's commands, run as written (from a folder laid out as a checkout).
add_test(NAME ReadmeCommands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/readme_commands.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(ReadmeCommands PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 1200)
