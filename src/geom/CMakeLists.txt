# cs::geom: cameras, rays, analytic surfaces, triangle meshes and the built-in scenes.
add_library(cs_geom
  camera.cpp
  view_fit.cpp
  sphere.cpp
  torus.cpp
  height_field.cpp
  study_sphere.cpp
  triangle_mesh.cpp
  vertex_welder.cpp
  builtin_scenes.cpp
  standard_view.cpp
  benchmark_scenes.cpp
  smooth_normals.cpp
  polyline_tangents.cpp
  scalar_volume.cpp
  iso_surface.cpp
  brick_mask.cpp
  transfer_function.cpp
  mesh_curvature.cpp)
add_library(cs::geom ALIAS cs_geom)
target_include_directories(cs_geom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# CGAL (header-only here) fits the jets of mesh_curvature.cpp, with Eigen's SVD.
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(cs_geom PUBLIC cs::core PRIVATE CGAL::CGAL Eigen3::Eigen TBB::tbb)
set_target_properties(cs_geom PROPERTIES POSITION_INDEPENDENT_CODE ON)  # the ParaView plugin links it
cs_set_warnings(cs_geom)
