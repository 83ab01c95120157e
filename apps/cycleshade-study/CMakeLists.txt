# cycleshade-study: the user study (GLFW window, Dear ImGui text, the gl backend).
add_executable(cycleshade-study main.cpp study_window.cpp)
target_include_directories(cycleshade-study PRIVATE ${PROJECT_SOURCE_DIR}/src/render)
target_link_libraries(cycleshade-study PRIVATE cs::study cs::render cs::cli imgui::imgui glfw PkgConfig::WINDOW_EPOXY CLI11::CLI11)
cs_set_warnings(cycleshade-study)
cs_light_optimisation(cycleshade-study -O1)
