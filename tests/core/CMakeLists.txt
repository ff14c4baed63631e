# One test executable per *Test.cpp file in this directory, labelled "core" (but StressTest, below).
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
list(REMOVE_ITEM test_sources ${CMAKE_CURRENT_SOURCE_DIR}/StressTest.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  harley_add_test(${name} core ${source})
endforeach()
# Cases 1-3 over every curve and cloud the project has and generated hard shapes (issue 10): label "stress".
harley_add_test(StressTest stress ${CMAKE_CURRENT_SOURCE_DIR}/StressTest.cpp)
if(TARGET PredicatesTest)
  target_link_libraries(PredicatesTest PRIVATE ${GMPXX_LIBRARY} ${GMP_LIBRARY})
endif()
if(TARGET CgalOracleTest)
  target_link_libraries(CgalOracleTest PRIVATE CGAL::CGAL)
endif()
# Adaptation on the exact Euler fields of app/harley-field (oblique shock, Ringleb, supersonic vortex).
if(TARGET AdaptationFieldsTest)
  target_link_libraries(AdaptationFieldsTest PRIVATE harley_fields)
endif()
