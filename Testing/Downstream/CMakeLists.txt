# A project outside the tree that uses the installed package.
cmake_minimum_required(VERSION 3.16)
project(DownstreamUse LANGUAGES CXX)
find_package(DiscreteSurfaceRemesher REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersSources)
add_executable(downstream main.cxx)
target_link_libraries(downstream PRIVATE DiscreteSurfaceRemesher::Filters VTK::FiltersSources)
vtk_module_autoinit(TARGETS downstream MODULES DiscreteSurfaceRemesher::Filters VTK::FiltersSources)
