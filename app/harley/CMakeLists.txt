# The `harley` command-line program: the manual's flags and screen output over the engine.
add_executable(harley main.cpp CommandLine.cpp CaseRunner.cpp DomainCase.cpp AdaptCase.cpp PartitionCase.cpp
  ../common/SolutionByExtension.cpp ../common/LargeBlockPool.cpp LargeBlockNew.cpp
  GraphCase.cpp Questions.cpp Output.cpp SizeOptions.cpp LayerOptions.cpp)
target_link_libraries(harley PRIVATE harley_core)
target_include_directories(harley PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(harley PRIVATE HARLEY_VERSION="${PROJECT_VERSION}")
if(TARGET harley_vtk)
  # An output name ending in .vtu is written through VTK's XML writer.
  target_link_libraries(harley PRIVATE harley_vtk)
  target_compile_definitions(harley PRIVATE HARLEY_WITH_VTK=1)
  vtk_module_autoinit(TARGETS harley MODULES ${VTK_LIBRARIES})
endif()
install(TARGETS harley RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
