# Exact 2-D Euler fields (the library the tests use as oracles) and `harley-field`, which samples them on a
# grid to write the solution files of Case 4 and measures a solver's density error against them.
add_library(harley_fields STATIC ExactFields.cpp DensityError.cpp)
target_link_libraries(harley_fields PUBLIC harley_core)
target_include_directories(harley_fields PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(harley-field main.cpp ../common/SolutionByExtension.cpp)
target_link_libraries(harley-field PRIVATE harley_fields)
target_include_directories(harley-field PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
if(TARGET harley_vtk)
  # --l1-error reads a .vtu or .vtk solution (foamToVTK's) through VTK, as harley -is does.
  target_link_libraries(harley-field PRIVATE harley_vtk)
  target_compile_definitions(harley-field PRIVATE HARLEY_WITH_VTK=1)
  vtk_module_autoinit(TARGETS harley-field MODULES ${VTK_LIBRARIES})
endif()
install(TARGETS harley-field RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
