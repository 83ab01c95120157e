# cs::ugrid: unstructured CFD grids read and located with VTK (optional: CS_WITH_VTK). VTK
# stays inside this folder; programs reach it as a flow::VectorField.
add_library(cs_ugrid unstructured_field.cpp cell_volume.cpp surface_file.cpp vtk_xml_counts.cpp vtk_legacy_cells.cpp)
add_library(cs::ugrid ALIAS cs_ugrid)
target_include_directories(cs_ugrid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cs_ugrid PUBLIC cs::flow cs::io PRIVATE
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy VTK::FiltersCore Boost::headers)
target_compile_definitions(cs_ugrid PUBLIC CS_HAVE_UGRID=1)
cs_set_warnings(cs_ugrid)
