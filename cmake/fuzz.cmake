# Fuzz targets (test/fuzz): one function per untrusted input (files, config, sweeps).
# - Every build with tests: the corpus replay gtest (test_fuzz_corpus), run by make test,
#   and the seed-corpus writer.
# - EDENET_FUZZ=ON with clang (make fuzz, build-fuzz/): one libFuzzer binary per target,
#   everything instrumented for coverage with ASan + UBSan.

set(EDENET_FUZZ_SOURCES test/fuzz/fuzz_support.cpp test/fuzz/fuzz_files.cpp test/fuzz/fuzz_sweep.cpp
                        test/fuzz/fuzz_readers.cpp)
set(EDENET_FUZZ_LIBS edenet_io edenet_map edenet_model edenet_localize)

if(EDENET_FUZZ)
  add_custom_target(fuzzers)
  add_library(edenet_fuzz_targets STATIC ${EDENET_FUZZ_SOURCES})
  target_link_libraries(edenet_fuzz_targets ${EDENET_FUZZ_LIBS})
  foreach(target weights map yaml sweep dt1 dzt mala cmu npy ipr)
    string(SUBSTRING ${target} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${target} 1 -1 rest)
    add_executable(fuzz_${target} EXCLUDE_FROM_ALL test/fuzz/libfuzzer_entry.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE EDENET_FUZZ_ENTRY=edenet_fuzz::fuzz${first}${rest})
    target_link_libraries(fuzz_${target} edenet_fuzz_targets -fsanitize=fuzzer)
    add_dependencies(fuzzers fuzz_${target})
  endforeach()
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_fuzz_corpus test/fuzz/test_fuzz_corpus.cpp ${EDENET_FUZZ_SOURCES})
  target_link_libraries(test_fuzz_corpus ${EDENET_FUZZ_LIBS} ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_fuzz_corpus PRIVATE EDENET_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/test/fuzz/corpus")
  add_executable(fuzz_make_seed_corpus EXCLUDE_FROM_ALL test/fuzz/make_seed_corpus.cpp)
  target_link_libraries(fuzz_make_seed_corpus edenet_io edenet_map edenet_model)
  target_compile_definitions(fuzz_make_seed_corpus PRIVATE EDENET_REPO_ROOT="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
