# Fuzzing: libFuzzer harnesses for every parser glint has: the scene loader
# (scene), the NFF reader (nff), the command line (cli), the JSON reader of the report's manifest and
# the writer of summary.json (json), the report's thresholds file (thresholds)
# and the images `glint compare` and the report read (image).
#
# Every build: the regression drivers replay every input ever found to crash a
# harness (tests/fuzz/regress/<harness>/) through the same harness code, without
# libFuzzer (labels badinput + crashreplay, so they run in the release and asan
# suites).
#
# With -DGLINT_FUZZ=ON and clang: the harnesses themselves, linked against a
# glintlib (and an image bridge) instrumented for coverage
# (-fsanitize=fuzzer-no-link) and built with AddressSanitizer +
# UndefinedBehaviorSanitizer, and one ctest entry each (label `fuzz`) that fuzzes
# for GLINT_FUZZ_SECONDS, starting from the committed corpus
# (tests/fuzz/corpus/<harness>/) and the seeds, and fails on a crash, a
# sanitizer report, a leak or an input slower than GLINT_FUZZ_INPUT_TIMEOUT
# seconds. New crash inputs are written to <build>/fuzz/artifacts/; copy them
# into tests/fuzz/regress/<harness>/ to keep them. scripts/fuzz-campaign.sh runs
# every harness for hours and keeps what it finds.
#   CC=clang CXX=clang++ cmake -S . -B build/fuzz -DGLINT_FUZZ=ON
#   cmake --build build/fuzz --target fuzz_scene fuzz_cli fuzz_json fuzz_thresholds fuzz_image fuzz_nff
#   ctest --test-dir build/fuzz -L fuzz
set(GLINT_FUZZ_DIR ${CMAKE_CURRENT_LIST_DIR})
set(GLINT_FUZZ_HARNESSES scene cli json thresholds image nff)

# ---- regression replay (every compiler)
foreach(harness ${GLINT_FUZZ_HARNESSES})
  add_executable(fuzz_regress_${harness} ${GLINT_FUZZ_DIR}/fuzz_${harness}.c
    ${GLINT_FUZZ_DIR}/fuzz_main.c)
  target_link_libraries(fuzz_regress_${harness} PRIVATE glintlib)
  glint_target_flags(fuzz_regress_${harness})
  add_test(NAME fuzz_regress_${harness}
    COMMAND fuzz_regress_${harness} ${GLINT_FUZZ_DIR}/regress/${harness})
  set_tests_properties(fuzz_regress_${harness} PROPERTIES LABELS "badinput;crashreplay"
    TIMEOUT 300 ENVIRONMENT "GLINT_SOURCE_ROOT=${CMAKE_SOURCE_DIR}")
endforeach()

# ---- libFuzzer harnesses (clang only)
if(GLINT_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(WARNING "GLINT_FUZZ needs clang (CC=clang CXX=clang++); "
                    "the fuzz harnesses are not built with ${CMAKE_C_COMPILER_ID}.")
  else()
    # seconds of fuzzing per harness in `ctest -L fuzz` (five harnesses, one after
    # the other: two minutes in all), and per input
    set(GLINT_FUZZ_SECONDS 24 CACHE STRING "Seconds each fuzz harness runs under ctest")
    set(GLINT_FUZZ_INPUT_TIMEOUT 10 CACHE STRING "Seconds one fuzz input may take")
    set(GLINT_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
        -fno-omit-frame-pointer)
    # coverage instrumentation (and the sanitizers) for the library under test
    target_compile_options(glintlib PRIVATE -fsanitize=fuzzer-no-link ${GLINT_FUZZ_SANITIZERS})
    target_link_options(glintlib INTERFACE -fsanitize=address,undefined)
    # the OpenImageIO bridge too, so fuzz_image is guided by the bridge's branches
    # (it is loaded into the harness, whose sanitizer runtime it uses; that C
    # program has no C++ part of UBSan's runtime, so no vptr or function checks)
    target_compile_options(glint_image PRIVATE -fsanitize=fuzzer-no-link ${GLINT_FUZZ_SANITIZERS}
      -fno-sanitize=vptr,function)
    set(GLINT_FUZZ_SEEDS_scene ${CMAKE_SOURCE_DIR}/scenes ${CMAKE_SOURCE_DIR}/scenes/bad
        ${CMAKE_SOURCE_DIR}/scenes/hard)
    # the hand-made seeds of the others (tests/fuzz/seeds/H/): 25 command lines,
    # the manifest, the thresholds file, small images of each format
    foreach(h cli json thresholds image)
      set(GLINT_FUZZ_SEEDS_${h} ${GLINT_FUZZ_DIR}/seeds/${h})
    endforeach()
    set(GLINT_FUZZ_SEEDS_nff ${GLINT_FUZZ_DIR}/seeds/nff ${CMAKE_SOURCE_DIR}/scenes/spd)
    # the CLI prints usage text for most inputs: close its stdout/stderr
    # (libFuzzer keeps its own report and the sanitizers' on a duplicate)
    set(GLINT_FUZZ_EXTRA_scene "")
    # NFF inputs grow with their vertex lists: a few kB already holds a mesh
    set(GLINT_FUZZ_EXTRA_nff -max_len=16384)
    set(GLINT_FUZZ_EXTRA_cli -close_fd_mask=3)
    # an image file names its own size: a header of a few bytes can ask for
    # gigabytes (glint_image_read allocates for it before reading the pixels). An
    # allocation above 1 GiB fails (ENOMEM, which the harness accepts) instead of
    # counting as the harness running out of memory; 3 GiB of RSS leaves room
    # for two of them and OpenImageIO's own buffers.
    # OpenImageIO takes seconds over some corrupt files (a truncated 842-byte EXR
    # 5.7 s, a corrupt 599-byte PNG 5.1 s in Release; more under the sanitizers):
    # its decoding time, not a hang of glint's, so an image input may take 60 s
    # before it counts as slow (libFuzzer takes the last -timeout given)
    set(GLINT_FUZZ_EXTRA_image -rss_limit_mb=3072 -timeout=60)
    set(GLINT_FUZZ_ASAN_image :allocator_may_return_null=1:max_allocation_size_mb=1024)
    foreach(harness ${GLINT_FUZZ_HARNESSES})
      add_executable(fuzz_${harness} ${GLINT_FUZZ_DIR}/fuzz_${harness}.c)
      target_link_libraries(fuzz_${harness} PRIVATE glintlib)
      glint_target_flags(fuzz_${harness})
      target_compile_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer ${GLINT_FUZZ_SANITIZERS})
      target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer ${GLINT_FUZZ_SANITIZERS})
      set(corpus ${CMAKE_BINARY_DIR}/fuzz/corpus/${harness})
      set(artifacts ${CMAKE_BINARY_DIR}/fuzz/artifacts)
      file(MAKE_DIRECTORY ${corpus} ${artifacts})
      # seeds that exist (a directory that is not there would stop libFuzzer)
      set(seeds "")
      foreach(d ${GLINT_FUZZ_DIR}/corpus/${harness} ${GLINT_FUZZ_DIR}/regress/${harness}
                ${GLINT_FUZZ_SEEDS_${harness}})
        if(IS_DIRECTORY ${d})
          list(APPEND seeds ${d})
        endif()
      endforeach()
      add_test(NAME fuzz_${harness}
        COMMAND fuzz_${harness} -max_total_time=${GLINT_FUZZ_SECONDS}
                -timeout=${GLINT_FUZZ_INPUT_TIMEOUT} -rss_limit_mb=2048 -max_len=8192
                -print_final_stats=1 -artifact_prefix=${artifacts}/${harness}-
                ${GLINT_FUZZ_EXTRA_${harness}} ${corpus} ${seeds})
      set_tests_properties(fuzz_${harness} PROPERTIES LABELS "fuzz"
        TIMEOUT 600 ENVIRONMENT
        "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1${GLINT_FUZZ_ASAN_${harness}};UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;LSAN_OPTIONS=suppressions=${GLINT_FUZZ_DIR}/lsan.supp")
    endforeach()
  endif()
endif()
