# Google Benchmark micro-benchmarks of core (never run by CI's tests; see docs/benchmarks.md).
find_package(benchmark REQUIRED)
add_executable(core_benchmark core_benchmark.cpp)
target_link_libraries(core_benchmark PRIVATE cs::core benchmark::benchmark_main)
cs_set_warnings(core_benchmark)

# The mesh curvature estimator's time and error on tori (docs/benchmarks.md).
add_executable(mesh_curvature_benchmark mesh_curvature_benchmark.cpp)
target_link_libraries(mesh_curvature_benchmark PRIVATE cs::geom benchmark::benchmark_main)
cs_set_warnings(mesh_curvature_benchmark)

add_executable(mesh_load_benchmark mesh_load_benchmark.cpp)
target_link_libraries(mesh_load_benchmark PRIVATE cs::io assimp::assimp benchmark::benchmark_main)
cs_set_warnings(mesh_load_benchmark)

if(TARGET cs::ugrid)
  # Our streamlines next to VTK's vtkStreamTracer (docs/benchmarks.md).
  add_executable(flow_vs_vtk_benchmark flow_vs_vtk_benchmark.cpp)
  target_link_libraries(flow_vs_vtk_benchmark PRIVATE cs::flow benchmark::benchmark_main TBB::tbb
    VTK::CommonCore VTK::CommonDataModel VTK::FiltersFlowPaths)
  cs_set_warnings(flow_vs_vtk_benchmark)
endif()

if(TARGET cs::ugrid AND TARGET VTK::RenderingVolumeOpenGL2 AND TARGET VTK::IOImage)
  # Volumes on our gl backend next to VTK's GPU volume mapper (docs/benchmarks.md).
  add_executable(volume_vs_vtk_benchmark volume_vs_vtk_benchmark.cpp)
  target_link_libraries(volume_vs_vtk_benchmark PRIVATE cs::render cs::io benchmark::benchmark_main VTK::IOImage
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2)
  vtk_module_autoinit(TARGETS volume_vs_vtk_benchmark MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
  cs_set_warnings(volume_vs_vtk_benchmark)
endif()

if(TARGET cs::render AND CS_WITH_GL)
  # One frame of cycleshade-view on the paper's car (docs/benchmarks.md).
  add_executable(viewer_frame_benchmark viewer_frame_benchmark.cpp)
  target_include_directories(viewer_frame_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/src/render)
  target_link_libraries(viewer_frame_benchmark PRIVATE cs::render cs::geom cs::core benchmark::benchmark_main)
  cs_set_warnings(viewer_frame_benchmark)
endif()
