# cs::report: pictures for reports, drawn on the CPU into RGB images (canvas.h): the study
# report's box plots, the legends of maps, coloured lines and edges (legend.h), the CAD
# edges' numbers. Labels are in Dear ImGui's built-in font, rasterised by its font atlas
# (no window, no GL).
add_library(cs_report canvas.cpp box_plot.cpp legend.cpp analysis_legend.cpp edge_labels.cpp)
add_library(cs::report ALIAS cs_report)
target_include_directories(cs_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cs_report PUBLIC cs::study PRIVATE imgui::imgui)
cs_set_warnings(cs_report)
