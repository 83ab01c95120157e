# Google Benchmark micro-benchmarks of core (never run by CI's tests; see docs/benchmarks.md).
find_package(benchmark REQUIRED)
add_executable(core_benchmark core_benchmark.cpp)
target_link_libraries(core_benchmark PRIVATE cs::core benchmark::benchmark_main)
cs_set_warnings(core_benchmark)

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
