set(classes
  vtkSurfaceFeatureRecovery)

set(private_classes
  vtkRemeshFeatureDetection
  vtkRemeshHostPreparation
  vtkRemeshHostSurface
  vtkRemeshPatchRecovery
  vtkRemeshSurfaceOutput)

set(private_headers
  vtkRemeshTypes.h)

vtk_module_add_module(DiscreteSurfaceRemesher::Filters
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS ${private_headers})
