# Benchmarks (programs that print figures; never run as tests).
add_executable(dsr-bench-features BenchFeatureRecovery.cxx)
target_link_libraries(dsr-bench-features PRIVATE
  DiscreteSurfaceRemesher::Filters
  dsr_surface_io
  VTK::CommonCore
  VTK::CommonDataModel)

# Self-intersection check of a surface (a measurement used by remesh_sweep.py;
# its test is Testing/Bench/TestCheckSelfIntersections.py).
add_executable(dsr-check-intersections CheckSelfIntersections.cxx)
target_link_libraries(dsr-check-intersections PRIVATE
  DiscreteSurfaceRemesher::Filters
  dsr_surface_io
  VTK::CommonCore
  VTK::CommonDataModel)
