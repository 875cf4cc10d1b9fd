# Map builder: build_map (validation pass, UTM zone handling, extension of a
# map, index settings), its tests and the map-scale benchmark. Included by CMakeLists.txt
# after the modules: the descriptors come from the EDENet engine (cmake/edenet.cmake).
if(NOT TARGET edenet_model)
  message(STATUS "map builder: skipped (the edenet module is not built)")
  return()
endif()

# The parts of build_map that tests reach directly (flags, extension checks).
add_library(edenet_map_builder src/tools/build_map_args.cpp src/tools/map_extension.cpp)
target_link_libraries(edenet_map_builder edenet_offline_tool edenet_map)

add_executable(build_map src/tools/build_map.cpp)
target_link_libraries(build_map edenet_map_builder edenet_model)
install(TARGETS build_map RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Map scale: 1M synthetic entries (index build, write, load, k-NN, recall)
# and the real pipeline on a simulator bag. Plain timings: the phases run once each.
if(TARGET gpr_simulate)
  add_executable(bench_map EXCLUDE_FROM_ALL bench/bench_map.cpp)
  target_link_libraries(bench_map edenet_map)
  target_compile_definitions(bench_map PRIVATE
    EDENET_GPR_SIMULATE="$<TARGET_FILE:gpr_simulate>" EDENET_BUILD_MAP="$<TARGET_FILE:build_map>"
    EDENET_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(bench_map build_map gpr_simulate)
  add_dependencies(benchmarks bench_map)
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_map_builder
    test/map_builder/test_bag_validator.cpp
    test/map_builder/test_zone_crossing.cpp
    test/map_builder/test_map_extension.cpp)
  target_include_directories(test_map_builder PRIVATE src/tools)
  target_link_libraries(test_map_builder edenet_map_builder ${GeographicLib_LIBRARIES} ${GTEST_MAIN_LIBRARIES})

  # A map from a real simulator bag, checked against the ground truth and against an
  # independent GeographicLib projection of the bag's fixes: runs both tools.
  if(TARGET gpr_simulate)
    catkin_add_gtest(test_sim_map test/map_builder/test_sim_map.cpp)
    target_link_libraries(test_sim_map edenet_map edenet_ros ${GeographicLib_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
    target_compile_definitions(test_sim_map PRIVATE
      EDENET_GPR_SIMULATE="$<TARGET_FILE:gpr_simulate>" EDENET_BUILD_MAP="$<TARGET_FILE:build_map>"
      EDENET_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    add_dependencies(test_sim_map build_map gpr_simulate)
  endif()
  add_dependencies(tests build_map)  # test/python/test_build_map.py runs it
endif()
