# One test executable per *Test.cpp file in this directory, labelled "cli". They run the real `harley`
# program, whose path they get at compile time.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  harley_add_test(${name} cli ${source})
  target_compile_definitions(${name} PRIVATE HARLEY_EXE="$<TARGET_FILE:harley>")
  add_dependencies(${name} harley)
endforeach()
