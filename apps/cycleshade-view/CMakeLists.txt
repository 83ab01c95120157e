# cycleshade-view: the interactive viewer (GLFW window, Dear ImGui panels, the gl backend);
# its windowless parts are cs::view (src/view).
# (imgui::imgui and PkgConfig::WINDOW_EPOXY: cmake/DearImGui.cmake)
add_executable(cycleshade-view main.cpp viewer.cpp file_browser.cpp)
# The gl backend's window context and renderer (src/render/gl, not public to other programs).
target_include_directories(cycleshade-view PRIVATE ${PROJECT_SOURCE_DIR}/src/render)
target_link_libraries(cycleshade-view PRIVATE cs::view cs::cli cs::report imgui::imgui glfw PkgConfig::WINDOW_EPOXY)
cs_set_warnings(cycleshade-view)
cs_light_optimisation(cycleshade-view -O1)
