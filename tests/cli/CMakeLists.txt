# One test executable per *Test.cpp file in this directory, labelled "cli".
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  harley_add_test(${name} cli ${source})
endforeach()
