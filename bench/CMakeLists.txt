# Benchmarks (programs that print figures; never run as tests).
add_executable(dsr-bench-features BenchFeatureRecovery.cxx)
target_link_libraries(dsr-bench-features PRIVATE
  DiscreteSurfaceRemesher::Filters
  dsr_surface_io
  VTK::CommonCore
  VTK::CommonDataModel)
