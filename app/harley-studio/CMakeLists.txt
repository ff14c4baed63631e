# harley-studio: the desktop application (Qt6 + VTK) over the engine.
add_executable(harley-studio main.cpp BatchRun.cpp InteractiveSession.cpp Usage.cpp)
set_target_properties(harley-studio PROPERTIES AUTOMOC ON)
target_link_libraries(harley-studio PRIVATE harley_ui)
target_include_directories(harley-studio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
vtk_module_autoinit(TARGETS harley-studio MODULES ${VTK_LIBRARIES})
install(TARGETS harley-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
