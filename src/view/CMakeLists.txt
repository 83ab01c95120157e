# cs::view: the viewer's parts that need no window, tested without one: the turntable camera
# (orbit_camera) and its drags (drag_gesture), where the view goes beside the panels
# (view_layout), the "copy render command" line (render_command_line), the worker-thread
# scene loader, the file dialog's listing and the analysis maps' readout.
add_library(cs_view orbit_camera.cpp drag_gesture.cpp view_layout.cpp render_command_line.cpp scene_loader.cpp
            directory_listing.cpp analysis_readout.cpp)
add_library(cs::view ALIAS cs_view)
target_include_directories(cs_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(cs_view PUBLIC cs::scene Threads::Threads)
cs_set_warnings(cs_view)
