# The `harley` command-line program: the manual's flags and screen output over the engine.
add_executable(harley main.cpp CommandLine.cpp CaseRunner.cpp)
target_link_libraries(harley PRIVATE harley_core)
target_compile_definitions(harley PRIVATE HARLEY_VERSION="${PROJECT_VERSION}")
