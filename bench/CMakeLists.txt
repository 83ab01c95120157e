# Google Benchmark micro-benchmarks of core (never run by CI's tests; see docs/benchmarks.md).
find_package(benchmark REQUIRED)

# A benchmark program whose record's context names its commit, CPU and command line
# (bench_context.h, from the build_info.h that cs::scene generates; the program's main calls
# cs::bench::run).
function(cs_bench_program name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE cs::scene benchmark::benchmark)
  target_include_directories(${name} PRIVATE $<TARGET_PROPERTY:cs_scene,BINARY_DIR>/generated)
  cs_set_warnings(${name})
endfunction()

cs_bench_program(core_benchmark)

# The mesh curvature estimator's time and error on tori (docs/benchmarks.md).
cs_bench_program(mesh_curvature_benchmark)

if(TARGET cs::ugrid)
  # Our streamlines next to VTK's vtkStreamTracer (docs/benchmarks.md).
  cs_bench_program(flow_vs_vtk_benchmark)
  target_link_libraries(flow_vs_vtk_benchmark PRIVATE cs::flow TBB::tbb
    VTK::CommonCore VTK::CommonDataModel VTK::FiltersFlowPaths)
endif()

if(TARGET cs::ugrid AND TARGET VTK::RenderingVolumeOpenGL2 AND TARGET VTK::IOImage)
  # Volumes on our gl backend next to VTK's GPU volume mapper (docs/benchmarks.md).
  cs_bench_program(volume_vs_vtk_benchmark)
  target_link_libraries(volume_vs_vtk_benchmark PRIVATE cs::render cs::io VTK::IOImage
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2)
  vtk_module_autoinit(TARGETS volume_vs_vtk_benchmark MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
endif()

if(TARGET cs::render AND CS_WITH_GL AND TARGET VTK::RenderingOpenGL2)
  # Meshes on our gl backend next to VTK's vtkPolyDataMapper (docs/benchmarks.md).
  cs_bench_program(mesh_vs_vtk_benchmark)
  target_link_libraries(mesh_vs_vtk_benchmark PRIVATE cs::render cs::io
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2 VTK::IOImage)
  vtk_module_autoinit(TARGETS mesh_vs_vtk_benchmark MODULES VTK::RenderingOpenGL2)
endif()

if(TARGET cs::render AND CS_WITH_GL)
  # One frame of cycleshade-view on the paper's car (docs/benchmarks.md).
  cs_bench_program(viewer_frame_benchmark)
  target_include_directories(viewer_frame_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/src/render)
  target_link_libraries(viewer_frame_benchmark PRIVATE cs::render cs::geom cs::core)
endif()


if(TARGET cs::cad)
  # CAD parts: tessellation and an 800x600 cpu frame, as `cycleshade render PART` (docs/benchmarks.md).
  cs_bench_program(cad_parts_benchmark)
  target_link_libraries(cad_parts_benchmark PRIVATE cs::cad)
endif()

# Field lines: tracing as `cycleshade streamlines`, drawing as `render --field` (docs/benchmarks.md).
cs_bench_program(field_lines_benchmark)
target_compile_definitions(field_lines_benchmark PRIVATE CS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # ../shared/data

# Loading a big STL and its peak RSS, on its own and in a render on each backend (docs/benchmarks.md).
cs_bench_program(mesh_load_benchmark)
target_link_libraries(mesh_load_benchmark PRIVATE cs::io assimp::assimp)

# What reading a mesh in a child process costs, against reading it in process (docs/benchmarks.md).
cs_bench_program(isolation_benchmark)
target_link_libraries(isolation_benchmark PRIVATE cs::io)
