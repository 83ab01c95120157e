# cs::cad: STEP, IGES and BREP through Open CASCADE (optional: CS_WITH_OCCT). Open CASCADE
# stays inside this folder; it implements geom::ExactNormals for the renderers.
add_library(cs_cad
  cad_reader.cpp
  shape_transfer.cpp
  surface_normals.cpp
  tessellation.cpp
  continuity.cpp
  face_shapes.cpp)
add_library(cs::cad ALIAS cs_cad)
target_include_directories(cs_cad PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(cs_cad SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(cs_cad PUBLIC cs::geom cs::io PRIVATE
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKMesh
  TKXSBase TKSTEP TKIGES TKXCAF TKCDF TKLCAF TKCAF TKXDESTEP TKXDEIGES)
target_compile_definitions(cs_cad PUBLIC CS_HAVE_CAD=1)
cs_set_warnings(cs_cad)
