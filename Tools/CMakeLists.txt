# The command-line tool: reads a surface, runs the filters, writes the result.
find_package(ZLIB REQUIRED)
add_executable(surface-remesh
  SurfaceRemeshMain.cxx
  SurfaceRemeshIO.cxx
  SurfaceRemeshReport.cxx)
target_link_libraries(surface-remesh PRIVATE
  DiscreteSurfaceRemesher::Filters
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::CommonMisc
  VTK::CommonSystem
  VTK::IOGeometry
  VTK::IOLegacy
  VTK::IOPLY
  VTK::IOXML
  ZLIB::ZLIB)
vtk_module_autoinit(TARGETS surface-remesh MODULES VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML)
install(TARGETS surface-remesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
