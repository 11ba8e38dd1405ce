# Benchmarks (programs that print figures; never run as tests).
add_executable(dsr-bench-features BenchFeatureRecovery.cxx)
target_link_libraries(dsr-bench-features PRIVATE
  DiscreteSurfaceRemesher::Filters
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOGeometry
  VTK::IOLegacy
  VTK::IOPLY
  VTK::IOXML)
vtk_module_autoinit(TARGETS dsr-bench-features
  MODULES VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML)
