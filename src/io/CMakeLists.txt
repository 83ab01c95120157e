# cs::io: files in and out. Image writers take plain buffers, so io needs no renderer.
add_library(cs_io
  atomic_write.cpp
  png_image.cpp
  npy_image.cpp
  exr_image.cpp
  preset_json.cpp
  camera_json.cpp
  text_file.cpp
  mesh_import.cpp
  binary_stl.cpp
  bench_report.cpp
  line_export.cpp
  points_csv.cpp
  grid_data.cpp
  vtk_legacy_grid.cpp
  vti_reader.cpp
  nrrd_reader.cpp
  field_file.cpp
  volume_file.cpp
  transfer_function_file.cpp
  ply_check.cpp
  one_line.cpp
  read_policy.cpp
  isolated_read.cpp
  mesh_header_check.cpp)
add_library(cs::io ALIAS cs_io)
target_include_directories(cs_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cs_io PUBLIC cs::core cs::geom cs::flow Boost::headers
  PRIVATE PNG::PNG OpenEXR::OpenEXR nlohmann_json::nlohmann_json assimp::assimp pugixml::pugixml ZLIB::ZLIB teem::teem nifti::nifti)
cs_set_warnings(cs_io)
