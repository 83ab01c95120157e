# The Cycle Shading plugin for ParaView 5.11 (docs/paraview.md): a representation that
# shades with our GLSL (cs::render_glsl) through its own mapper, and a filter that gives
# lines unit tangents. Built with ParaView's own CMake functions into
# ${CMAKE_BINARY_DIR}/paraview-plugins/CycleShading/CycleShading.so; load it with
# PV_PLUGIN_PATH (every process: client, pvbatch, each pvserver rank) or LoadPlugin.
# A plugin is a shared module ParaView loads (the rest of the project is static).
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)  # ParaView's functions default their destinations from it
paraview_plugin_scan(
  PLUGIN_FILES ${CMAKE_CURRENT_SOURCE_DIR}/plugin/paraview.plugin
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS ${plugins}
  RUNTIME_DESTINATION paraview-plugins
  LIBRARY_DESTINATION paraview-plugins
  LIBRARY_SUBDIRECTORY "")
