# harley-studio: the desktop application (Qt6 + VTK) over the engine.
add_executable(harley-studio main.cpp BatchRun.cpp)
set_target_properties(harley-studio PROPERTIES AUTOMOC ON)
target_link_libraries(harley-studio PRIVATE harley_ui)
vtk_module_autoinit(TARGETS harley-studio MODULES ${VTK_LIBRARIES})
