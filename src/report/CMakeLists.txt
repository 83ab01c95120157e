# cs::report: pictures for reports, drawn on the CPU into RGB images: the study report's box
# plots. Labels are in Dear ImGui's built-in font, rasterised by its font atlas (no window,
# no GL); the legends and keys of the surface analyses belong here too.
add_library(cs_report box_plot.cpp)
add_library(cs::report ALIAS cs_report)
target_include_directories(cs_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cs_report PUBLIC cs::study PRIVATE imgui::imgui)
cs_set_warnings(cs_report)
