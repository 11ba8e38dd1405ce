# Tests: GoogleTest units and filter tests, the command-line tool, the
# benchmarks' self-intersection checker, the Python wrapping, and the examples
# (Examples/): the C++ one built against the installed package, the Python one.
# The ParaView tree has its own (ParaView/).
if (DSR_BUILD_PARAVIEW_PLUGIN)
  add_subdirectory(ParaView)
  return ()
endif ()

find_package(GTest REQUIRED)
include(GoogleTest)

set(dsr_shared_data "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the shared test surfaces (tests over it are skipped when absent)")

set(test_sources
  Cxx/RemeshTestChecks.cxx
  Cxx/RemeshTestShapes.cxx
  Cxx/TestDiscreteSurfaceRemesher.cxx
  Cxx/TestRemeshAssembly.cxx
  Cxx/TestRemeshCornerInsertion.cxx
  Cxx/TestRemeshEdgeSet.cxx
  Cxx/TestRemeshFeatureDetection.cxx
  Cxx/TestRemeshHostLocator.cxx
  Cxx/TestRemeshHostPreparation.cxx
  Cxx/TestRemeshHostSurface.cxx
  Cxx/TestRemeshImprovement.cxx
  Cxx/TestRemeshLineSmoothing.cxx
  Cxx/TestRemeshLocalRemesher.cxx
  Cxx/TestRemeshMoveGuard.cxx
  Cxx/TestRemeshNarrowStrips.cxx
  Cxx/TestRemeshPatchRecovery.cxx
  Cxx/TestRemeshSelfIntersection.cxx
  Cxx/TestRemeshSizeFromGeometry.cxx
  Cxx/TestRemeshStretch.cxx
  Cxx/TestRemeshSurfaceRecovery.cxx
  Cxx/TestRemeshTriangleGrid.cxx
  Cxx/TestRemeshVisibility.cxx
  Cxx/TestSharedData.cxx
  Cxx/TestSurfaceFeatureRecovery.cxx)

add_executable(DiscreteSurfaceRemesherTests ${test_sources})
target_link_libraries(DiscreteSurfaceRemesherTests PRIVATE
  DiscreteSurfaceRemesher::Filters
  dsr_surface_io
  VTK::CommonComputationalGeometry
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::CommonTransforms
  VTK::FiltersCore
  VTK::FiltersGeneral
  VTK::FiltersSources
  VTK::IOGeometry
  VTK::IOLegacy
  VTK::IOPLY
  VTK::IOXML
  GTest::gtest_main)
target_compile_definitions(DiscreteSurfaceRemesherTests PRIVATE
  "DSR_DATA_DIR=\"${CMAKE_SOURCE_DIR}/Data\""
  "DSR_SHARED_DATA_DIR=\"${dsr_shared_data}\"")
vtk_module_autoinit(TARGETS DiscreteSurfaceRemesherTests
  MODULES VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML)
gtest_discover_tests(DiscreteSurfaceRemesherTests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "unit" FAIL_REGULAR_EXPRESSION "ERROR: ")

# The command-line tool: options, formats, bad files, the shared defects.
add_test(NAME SurfaceRemeshCLI
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/Tools/TestSurfaceRemeshCLI.py"
    --tool "$<TARGET_FILE:surface-remesh>"
    --data "${CMAKE_SOURCE_DIR}/Data"
    --shared-data "${dsr_shared_data}"
    --work "${CMAKE_CURRENT_BINARY_DIR}/cli")
set_tests_properties(SurfaceRemeshCLI PROPERTIES LABELS "tool" TIMEOUT 600)

# The benchmarks' self-intersection checker on small surfaces built by the script.
add_test(NAME CheckSelfIntersections
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/Bench/TestCheckSelfIntersections.py"
    --checker "$<TARGET_FILE:dsr-check-intersections>"
    --work "${CMAKE_CURRENT_BINARY_DIR}/check-intersections")
set_tests_properties(CheckSelfIntersections PROPERTIES
  LABELS "bench" TIMEOUT 120 FAIL_REGULAR_EXPRESSION "Traceback")

# The benchmarks' quality breakdown (small angles by how they touch lines).
add_test(NAME QualityBreakdown
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/Bench/TestQualityBreakdown.py"
    --script "${CMAKE_SOURCE_DIR}/bench/quality_breakdown.py"
    --work "${CMAKE_CURRENT_BINARY_DIR}/quality-breakdown")
set_tests_properties(QualityBreakdown PROPERTIES
  LABELS "bench" TIMEOUT 120 FAIL_REGULAR_EXPRESSION "Traceback")

if (dsr_python)
  add_test(NAME PythonFeatureRecovery
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestFeatureRecovery.py")
  set_tests_properties(PythonFeatureRecovery PROPERTIES
    LABELS "python"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${dsr_python_destination}"
    FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback")

  # Examples/Python: reader -> remesher -> writer on the bracket, then its file.
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/examples")
  set(dsr_python_example_output "${CMAKE_CURRENT_BINARY_DIR}/examples/python-bracket.vtp")
  add_test(NAME ExamplePython
    COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/Examples/Python/remesh_bracket.py"
      "${CMAKE_SOURCE_DIR}/Data/bracket.stl" "${dsr_python_example_output}")
  set_tests_properties(ExamplePython PROPERTIES
    LABELS "python;example"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${dsr_python_destination}"
    FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback"
    FIXTURES_SETUP example_python)
  add_test(NAME ExamplePythonOutput
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/Python/CheckRemeshedSurface.py"
      "${dsr_python_example_output}" --cells 4000 15000)
  set_tests_properties(ExamplePythonOutput PROPERTIES
    LABELS "python;example" FIXTURES_REQUIRED example_python)
endif ()

# Install into a scratch prefix, then build Examples/Cxx against it and run it.
set(dsr_test_prefix "${CMAKE_CURRENT_BINARY_DIR}/install-prefix")
add_test(NAME InstallPackage
  COMMAND "${CMAKE_COMMAND}" --install "${CMAKE_BINARY_DIR}" --prefix "${dsr_test_prefix}")
set_tests_properties(InstallPackage PROPERTIES FIXTURES_SETUP installed LABELS "install")
set(dsr_cxx_example_output "${CMAKE_CURRENT_BINARY_DIR}/examples/cxx-bracket.vtp")
add_test(NAME ExampleCxx
  COMMAND "${CMAKE_COMMAND}"
    -DSOURCE=${CMAKE_SOURCE_DIR}/Examples/Cxx
    -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/example-cxx
    -DPREFIX=${dsr_test_prefix}
    -DGENERATOR=${CMAKE_GENERATOR}
    -DINPUT=${CMAKE_SOURCE_DIR}/Data/bracket.stl
    -DOUTPUT=${dsr_cxx_example_output}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/BuildAndRunExample.cmake")
set_tests_properties(ExampleCxx PROPERTIES
  FIXTURES_REQUIRED installed FIXTURES_SETUP example_cxx LABELS "install;example"
  FAIL_REGULAR_EXPRESSION "ERROR: " TIMEOUT 300)
add_test(NAME ExampleCxxOutput
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/Python/CheckRemeshedSurface.py"
    "${dsr_cxx_example_output}" --cells 4000 15000)
set_tests_properties(ExampleCxxOutput PROPERTIES
  LABELS "install;example" FIXTURES_REQUIRED example_cxx)
