# benchmarks register here (not part of ctest)
