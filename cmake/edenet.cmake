# EDENet module: the ROS-free inference engine (Eigen + STL), its weights-file reader,
# the edenet_forward tool, gtests and the benchmark. Included by CMakeLists.txt after the
# core targets and catkin_package().

add_library(edenet_model
  src/model/weights_file.cpp
  src/model/gabor.cpp
  src/model/edenet.cpp
  src/model/edenet_layers.cpp
  src/model/dec_curves.cpp
  src/model/place_describer.cpp
  src/model/file_forward.cpp)
target_link_libraries(edenet_model PUBLIC edenet_core PRIVATE nlohmann_json::nlohmann_json)

add_executable(edenet_forward src/tools/edenet_forward.cpp)
target_link_libraries(edenet_forward edenet_offline)  # the model, and the tools' one command-line helper

install(TARGETS edenet_model ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
                             LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS edenet_forward RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(benchmark_FOUND)
  add_executable(bench_edenet EXCLUDE_FROM_ALL bench/bench_edenet.cpp)
  target_link_libraries(bench_edenet edenet_model benchmark::benchmark)
  add_dependencies(benchmarks bench_edenet)
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_edenet_model
    test/model/test_gabor.cpp
    test/model/test_weights_file.cpp
    test/model/test_edenet_engine.cpp
    test/model/test_dec_curves.cpp)
  target_link_libraries(test_edenet_model edenet_model ${GTEST_MAIN_LIBRARIES})
  # The Python parity tests (test/python/test_edenet_*.py) run this tool.
  add_dependencies(tests edenet_forward)
endif()
