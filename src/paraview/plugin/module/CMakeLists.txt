# The plugin's module: vtkCycleShadingRepresentation and vtkLineTangents are wrapped for
# ParaView's server manager (CycleShading.xml); the mapper is internal. Our shading comes
# from cs::render_glsl (the GLSL and the parameter packing the gl backend uses) and the
# tangents from cs::geom, both static and position independent.
vtk_module_add_module(CycleShading::CycleShadingRepresentations
  CLASSES vtkCycleShadingRepresentation vtkLineTangents
  PRIVATE_CLASSES vtkCycleShadingMapper)
vtk_module_link(CycleShading::CycleShadingRepresentations PRIVATE cs::render_glsl cs::geom)
cs_set_warnings(CycleShadingRepresentations)
# VTK's declaration macros (vtkTypeMacro) end in a semicolon of their own.
target_compile_options(CycleShadingRepresentations PRIVATE -Wno-pedantic)
paraview_add_server_manager_xmls(XMLS CycleShading.xml)
