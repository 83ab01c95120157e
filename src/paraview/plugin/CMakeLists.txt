# The plugin, and its one module (vtk.module): the representation and the filter are
# wrapped for ParaView's server manager (CycleShading.xml); the mapper is internal.
paraview_add_plugin(CycleShading
  VERSION "${PROJECT_VERSION}"
  MODULES CycleShading::CycleShadingRepresentations
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/module/vtk.module"
  # The help pages for the GUI's help browser need Qt's help tools (qttools5-dev); the
  # properties' tooltips come from the XML without them.
  XML_DOCUMENTATION OFF)
