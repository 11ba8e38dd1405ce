set(classes
  vtkDiscreteSurfaceRemesher
  vtkSurfaceFeatureRecovery)

set(private_classes
  vtkRemeshAdvancingFront
  vtkRemeshAssembly
  vtkRemeshBackgroundSize
  vtkRemeshCornerInsertion
  vtkRemeshFeatureDetection
  vtkRemeshFeatureStages
  vtkRemeshFidelity
  vtkRemeshHostPreparation
  vtkRemeshHostLocator
  vtkRemeshHostSurface
  vtkRemeshImprovement
  vtkRemeshLineDiscretization
  vtkRemeshLinePruning
  vtkRemeshLineSmoothing
  vtkRemeshLocalRemesher
  vtkRemeshMoveGuard
  vtkRemeshNarrowStrips
  vtkRemeshPatchMeshing
  vtkRemeshPatchRecovery
  vtkRemeshSelfIntersection
  vtkRemeshShortLines
  vtkRemeshSizeFromGeometry
  vtkRemeshSizingField
  vtkRemeshStretch
  vtkRemeshSurfaceOutput
  vtkRemeshSurfaceRecovery
  vtkRemeshSurfaceTurns
  vtkRemeshTriangleGrid
  vtkRemeshVisibility)

set(private_headers
  vtkRemeshEdgeSet.h
  vtkRemeshTypes.h
  vtkRemeshUnionFind.h
  vtkRemeshVector.h)

vtk_module_add_module(DiscreteSurfaceRemesher::Filters
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS ${private_headers})
