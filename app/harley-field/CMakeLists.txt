# Exact 2-D Euler fields (the library the tests use as oracles) and `harley-field`, which samples them on a
# grid to write the solution files of Case 4.
add_library(harley_fields STATIC ExactFields.cpp)
target_link_libraries(harley_fields PUBLIC harley_core)
target_include_directories(harley_fields PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(harley-field main.cpp)
target_link_libraries(harley-field PRIVATE harley_fields)
install(TARGETS harley-field RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
