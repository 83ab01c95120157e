# cycleshade-view: the interactive viewer (GLFW window, Dear ImGui panels, the gl backend).
find_package(glfw3 REQUIRED)
find_package(Threads REQUIRED)
find_library(IMGUI_LIBRARY imgui REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)  # Debian's imgui leaves stb_truetype and stb_rect_pack to libstb
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
add_library(imgui::imgui UNKNOWN IMPORTED)
set_target_properties(imgui::imgui PROPERTIES IMPORTED_LOCATION ${IMGUI_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${IMGUI_INCLUDE_DIR} INTERFACE_LINK_LIBRARIES "${STB_LIBRARY};glfw;dl")

# What the tests check without a window: the camera, the render command line, the loader
# and the file dialog's listing.
add_library(cs_view STATIC orbit_camera.cpp render_command_line.cpp scene_loader.cpp file_browser.cpp)
target_include_directories(cs_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cs_view PUBLIC cs::cli imgui::imgui Threads::Threads)
cs_set_warnings(cs_view)

find_package(PkgConfig REQUIRED)
pkg_check_modules(VIEW_EPOXY REQUIRED IMPORTED_TARGET epoxy)
add_executable(cycleshade-view main.cpp viewer.cpp)
# The gl backend's window context and renderer (src/render/gl, not public to other programs).
target_include_directories(cycleshade-view PRIVATE ${PROJECT_SOURCE_DIR}/src/render)
target_link_libraries(cycleshade-view PRIVATE cs_view imgui::imgui glfw PkgConfig::VIEW_EPOXY)
cs_set_warnings(cycleshade-view)
