# Reading and writing surfaces by extension, shared by the tool, the
# benchmarks and the tests.
find_package(ZLIB REQUIRED)
add_library(dsr_surface_io STATIC SurfaceRemeshIO.cxx SurfaceRemeshReport.cxx)
set_target_properties(dsr_surface_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(dsr_surface_io PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dsr_surface_io
  PUBLIC
    VTK::CommonCore
    VTK::CommonDataModel
  PRIVATE
    VTK::CommonExecutionModel
    VTK::IOGeometry
    VTK::IOLegacy
    VTK::IOPLY
    VTK::IOXML
    ZLIB::ZLIB)
vtk_module_autoinit(TARGETS dsr_surface_io MODULES VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML)

# The command-line tool: reads a surface, runs the filters, writes the result.
add_executable(surface-remesh SurfaceRemeshMain.cxx)
target_link_libraries(surface-remesh PRIVATE
  DiscreteSurfaceRemesher::Filters
  dsr_surface_io
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::CommonSystem)
install(TARGETS surface-remesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
