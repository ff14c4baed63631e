# harley's format modules (common/FormatModule.h, docs/dev/architecture.md "Format modules"): the formats
# whose libraries cost a run tens of milliseconds to load (VTK's 28 shared libraries; libcgns, HDF5 and
# theirs), as shared objects harley opens with dlopen when a run reads or writes such a file. They are put
# beside harley in the build tree and installed in ${CMAKE_INSTALL_LIBDIR}/harley, where
# common/FormatModuleLoader finds them from the executable's path.
#
# Only the entry point is exported: the engine's and VTK's code in a module (static libraries, linked in)
# stays the module's own (--exclude-libs), whatever harley itself defines. A shared library the module's
# code never calls is not loaded with it (--as-needed: harley_vtk's users link CGNS, its formats do not).
# The sanitizer build's flags are global (add_compile_options, add_link_options), so a module is
# instrumented as harley is, and uses the ASan runtime harley brings.
function(harley_add_format_module target source)
  add_library(${target} MODULE ${source})
  set_target_properties(${target} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                                             LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app/harley)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/ui)
  target_link_options(${target} PRIVATE -Wl,--exclude-libs,ALL -Wl,--as-needed)
  install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/harley)
endfunction()

harley_add_format_module(harley-formats-cgns CgnsFormatModule.cpp)
target_link_libraries(harley-formats-cgns PRIVATE harley_cgns)
if(TARGET harley_vtk)
  harley_add_format_module(harley-formats-vtk VtkFormatsModule.cpp)
  target_link_libraries(harley-formats-vtk PRIVATE harley_vtk)
  vtk_module_autoinit(TARGETS harley-formats-vtk MODULES ${VTK_LIBRARIES})
endif()
