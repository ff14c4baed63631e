# The `harley` command-line program: the manual's flags and screen output over the engine.
add_executable(harley main.cpp CommandLine.cpp CaseRunner.cpp DomainCase.cpp AdaptCase.cpp PartitionCase.cpp
  ../common/SolutionByExtension.cpp ../common/LargeBlockPool.cpp LargeBlockNew.cpp
  GraphCase.cpp Questions.cpp Output.cpp SizeOptions.cpp LayerOptions.cpp)
target_link_libraries(harley PRIVATE harley_core ${CMAKE_DL_LIBS})
target_include_directories(harley PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_SOURCE_DIR}/ui)
target_compile_definitions(harley PRIVATE HARLEY_VERSION="${PROJECT_VERSION}")
# The CGNS and VTK formats come from modules harley loads when a run uses them (app/format-modules,
# common/FormatModuleLoader.h): harley links neither library, so a run without them starts in a few
# milliseconds instead of some thirty. HARLEY_WITH_VTK: the build has the VTK formats (.vtu, .pvtu, .vtk).
target_sources(harley PRIVATE ../common/FormatModuleLoader.cpp ../common/ModuleFormats.cpp ModulePreload.cpp)
file(RELATIVE_PATH HARLEY_MODULE_DIR_FROM_BIN /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR}/harley)
target_compile_definitions(harley PRIVATE HARLEY_FORMAT_MODULES=1
                                          HARLEY_MODULE_DIR_FROM_BIN="${HARLEY_MODULE_DIR_FROM_BIN}")
add_dependencies(harley harley-formats-cgns)
if(TARGET harley_vtk)
  target_compile_definitions(harley PRIVATE HARLEY_WITH_VTK=1)
  add_dependencies(harley harley-formats-vtk)
endif()
install(TARGETS harley RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
