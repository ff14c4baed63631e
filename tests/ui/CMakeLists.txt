# GUI tests: QtTest executables, one per *Test.cpp, run under xvfb-run so they need no display, labelled "ui".
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
find_program(XVFB_RUN xvfb-run REQUIRED)
# The studio tests' shared helpers (tests/support): a settings folder of their own, their main, the
# workflow tests' fixtures.
add_library(harley_studio_test_support STATIC ${PROJECT_SOURCE_DIR}/tests/support/IsolatedSettings.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/StudioFixtures.cpp)
target_link_libraries(harley_studio_test_support PUBLIC harley_ui harley_test_support Qt6::Test)
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE harley_studio_test_support)
  target_compile_definitions(${name} PRIVATE HARLEY_EXE="$<TARGET_FILE:harley>"
                                             HARLEY_STUDIO_EXE="$<TARGET_FILE:harley-studio>"
                                             HARLEY_PROJECT_VERSION="${PROJECT_VERSION}")
  add_dependencies(${name} harley harley-studio)
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
  add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:${name}>)
  # Each program makes a settings folder of its own (support/StudioTestMain.h); under CTest, one that does
  # not still writes to the build tree rather than the user's ~/.config and ~/.local.
  set(settings ${CMAKE_CURRENT_BINARY_DIR}/settings/${name})
  set_tests_properties(${name} PROPERTIES LABELS ui TIMEOUT 300 ENVIRONMENT
    "QT_QPA_PLATFORM=xcb;XDG_CONFIG_HOME=${settings}/config;XDG_DATA_HOME=${settings}/data;XDG_CACHE_HOME=${settings}/cache")
endforeach()
# The session's glue (layout, autosave, its File menu action) lives in the application too.
foreach(name SessionTest OperationSettingsTest)
  if(TARGET ${name})
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/app/harley-studio/InteractiveSession.cpp)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/app/harley-studio)
  endif()
endforeach()
# The batch mode lives in the application; the tests that call it compile it in.
foreach(name BatchRunTest BatchFlagsTest SolutionStudioTest PartitionStudioTest ViewTest SolverStudioTest)
  if(TARGET ${name})
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/app/harley-studio/BatchRun.cpp)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/app/harley-studio)
  endif()
endforeach()
