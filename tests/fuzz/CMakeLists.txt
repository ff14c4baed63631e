# Fuzz targets: each *Fuzz.cpp defines LLVMFuzzerTestOneInput and has a seed corpus in corpus/<target>/.
#  - With HARLEY_FUZZ (clang, .ci/fuzz): libFuzzer executables fuzz_<target>, run by .ci/fuzz and by hand
#    (README.md in this directory).
#  - In the normal test suite (any compiler): replay_<target> runs the function once on every seed and on
#    every regression input; these are the tests labelled "fuzz".
set(harley_fuzz_targets point_file PointFileFuzz.cpp grid_file GridFileFuzz.cpp pipeline PipelineFuzz.cpp
  solution_file SolutionFileFuzz.cpp su2_file Su2FileFuzz.cpp msh_file MshFileFuzz.cpp
  graph_file GraphFileFuzz.cpp number_format NumberFormatFuzz.cpp)
set(harley_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})

while(harley_fuzz_targets)
  list(POP_FRONT harley_fuzz_targets target source)
  if(HARLEY_FUZZ)
    add_executable(fuzz_${target} ${source})
    target_link_libraries(fuzz_${target} PRIVATE harley_core)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    # Faults already found and not yet fixed (crashes/README.md) are not reported again by the fuzzer.
    target_compile_definitions(fuzz_${target} PRIVATE HARLEY_FUZZ_SKIP_OPEN_ISSUES)
  else()
    add_executable(replay_${target} ${source} Replay.cpp)
    target_link_libraries(replay_${target} PRIVATE harley_core)
    add_test(NAME FuzzCorpus.${target} COMMAND replay_${target} ${harley_fuzz_dir}/corpus/${target})
    set_tests_properties(FuzzCorpus.${target} PROPERTIES LABELS fuzz TIMEOUT 600)
  endif()
endwhile()

# Regression tests: every input a fuzzer found that crashed or hung, named after the bug. Each is
# regressions/<target>/<Name>[.ext] and runs as FuzzRegression.<Name>.
if(NOT HARLEY_FUZZ)
  file(GLOB regressions CONFIGURE_DEPENDS ${harley_fuzz_dir}/regressions/*/*)
  foreach(input ${regressions})
    get_filename_component(name ${input} NAME_WE)
    get_filename_component(dir ${input} DIRECTORY)
    get_filename_component(target ${dir} NAME)
    add_test(NAME FuzzRegression.${name} COMMAND replay_${target} ${input})
    set_tests_properties(FuzzRegression.${name} PROPERTIES LABELS fuzz TIMEOUT 120)
  endforeach()
endif()

# Inputs that still crash code owned elsewhere, found by the fuzzers and described in crashes/README.md:
# registered as FuzzCrash.<Name> but disabled (ctest lists them as not run) until the fix lands; then the
# input moves to regressions/ and the test runs.
if(NOT HARLEY_FUZZ)
  file(GLOB open_crashes CONFIGURE_DEPENDS ${harley_fuzz_dir}/crashes/*/*)
  foreach(input ${open_crashes})
    get_filename_component(name ${input} NAME_WE)
    get_filename_component(dir ${input} DIRECTORY)
    get_filename_component(target ${dir} NAME)
    add_test(NAME FuzzCrash.${name} COMMAND replay_${target} ${input})
    set_tests_properties(FuzzCrash.${name} PROPERTIES LABELS fuzz TIMEOUT 600 DISABLED TRUE)
  endforeach()
endif()
