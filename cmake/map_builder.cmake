# Map builder: build_map (validation pass, UTM zone handling, extension of a map, index
# settings; its parts in the offline layer), its tests and the map-scale benchmark.
add_executable(build_map src/tools/build_map.cpp)
target_link_libraries(build_map edenet_offline)
install(TARGETS build_map RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Scale: 1M synthetic entries (index build, write, load, k-NN, recall) and the real
# pipeline on a simulator bag. Plain timings: the phases run once each.
add_executable(bench_map EXCLUDE_FROM_ALL bench/bench_map.cpp bench/sha256_handwritten.cpp)
target_link_libraries(bench_map edenet_map)
target_compile_definitions(bench_map PRIVATE
  EDENET_GPR_SIMULATE="$<TARGET_FILE:gpr_simulate>" EDENET_BUILD_MAP="$<TARGET_FILE:build_map>"
  EDENET_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(bench_map build_map gpr_simulate)
add_dependencies(benchmarks bench_map)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_map_builder
    test/map_builder/test_bag_validator.cpp
    test/map_builder/test_zone_crossing.cpp
    test/map_builder/test_map_extension.cpp
    test/map_builder/test_reverse_pass.cpp)
  target_link_libraries(test_map_builder edenet_offline ${GeographicLib_LIBRARIES} ${GTEST_MAIN_LIBRARIES})

  # A map from a real simulator bag, checked against the ground truth and against an
  # independent GeographicLib projection of the bag's fixes: runs both tools.
  catkin_add_gtest(test_sim_map test/map_builder/test_sim_map.cpp)
  target_link_libraries(test_sim_map edenet_offline ${GeographicLib_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_sim_map PRIVATE
    EDENET_GPR_SIMULATE="$<TARGET_FILE:gpr_simulate>" EDENET_BUILD_MAP="$<TARGET_FILE:build_map>"
    EDENET_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_sim_map build_map gpr_simulate)
  add_dependencies(tests build_map)  # test/python/test_build_map.py runs it
endif()
