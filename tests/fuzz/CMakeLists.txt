# The short fuzz run of tests/fuzz/README.md: a fixed seed, at most 400 inputs and 45 s of wall
# time (fewer inputs under the sanitizers, where the executables are slower and the per-run
# limit is 5 x 20 s), every outcome classified against the contract of docs/interface.md; any
# violation fails the test.
find_program(GEO_FUZZ_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(GEO_FUZZ_PYTHON NAMES python3)
if(GEO_FUZZ_PYTHON AND TARGET elementtest AND TARGET particles AND TARGET report)
  add_test(NAME fuzz_short_run
           COMMAND ${GEO_FUZZ_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_inputs.py
                   --bin $<TARGET_FILE_DIR:elementtest> --count 400 --budget 45 --seed 2024
                   --timeout 20 --fail-on-violation)
  set_tests_properties(fuzz_short_run PROPERTIES TIMEOUT 300)
endif()
