# One test executable per *Test.cpp file in this directory, labelled "io".
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  harley_add_test(${name} io ${source})
endforeach()
# ModuleFormatsTest compares harley's registries of stand-ins (app/common/ModuleFormats) with the studio's.
if(TARGET ModuleFormatsTest)
  target_sources(ModuleFormatsTest PRIVATE ${PROJECT_SOURCE_DIR}/app/common/ModuleFormats.cpp
                                           ${PROJECT_SOURCE_DIR}/app/common/FormatModuleLoader.cpp)
  target_include_directories(ModuleFormatsTest PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/ui)
  # The installed layout's folder, which no test here loads from (app/harley/CMakeLists.txt sets harley's).
  target_compile_definitions(ModuleFormatsTest PRIVATE HARLEY_MODULE_DIR_FROM_BIN="../lib/harley")
  target_link_libraries(ModuleFormatsTest PRIVATE ${CMAKE_DL_LIBS})
  if(TARGET harley_vtk)
    target_link_libraries(ModuleFormatsTest PRIVATE harley_vtk)
    target_compile_definitions(ModuleFormatsTest PRIVATE HARLEY_WITH_VTK=1)
  endif()
endif()
