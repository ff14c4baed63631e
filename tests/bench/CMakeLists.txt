# Benchmarks: built with the tests, run by hand (see docs/performance.md); they are not CTest tests.
