# GPR survey simulator: ROS-free libraries, the gpr_simulate tool, tests and a
# benchmark. Included by CMakeLists.txt after edenet_core / edenet_ros and catkin_package().

# ---- ROS-free: the simulator (edenet_geo is in CMakeLists.txt: the bag readers use it too)
add_library(edenet_sim
  src/sim/random_field.cpp
  src/sim/soil.cpp
  src/sim/conditions.cpp
  src/sim/scatterers.cpp
  src/sim/world.cpp
  src/sim/sensor.cpp
  src/sim/wavelet.cpp
  src/sim/trace_synth.cpp
  src/sim/kinematics.cpp
  src/sim/receiver.cpp
  src/sim/run.cpp)
target_include_directories(edenet_sim PUBLIC include)
target_link_libraries(edenet_sim edenet_geo edenet_core)

# ---- Tools (ROS side: bag writing) ---------------------------------------------------
add_executable(gpr_simulate src/tools/gpr_simulate.cpp)
target_link_libraries(gpr_simulate edenet_offline)
add_dependencies(gpr_simulate ${PROJECT_NAME}_generate_messages_cpp)
install(TARGETS gpr_simulate RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS edenet_sim
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# ---- Benchmark (make bench) -----------------------------------------------------------
if(benchmark_FOUND)
  add_executable(bench_simulator EXCLUDE_FROM_ALL bench/bench_simulator.cpp)
  target_link_libraries(bench_simulator edenet_sim benchmark::benchmark)
  add_dependencies(benchmarks bench_simulator)
endif()

# ---- Tests -----------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_simulator
    test/sim/test_geo.cpp
    test/sim/test_physics.cpp
    test/sim/test_runs.cpp)
  target_link_libraries(test_simulator edenet_sim ${GTEST_MAIN_LIBRARIES})

  # The shipped suites pass the checker of scripts/generate_suite.py (which can fail).
  catkin_add_gtest(test_sim_suites test/sim/test_suites.cpp)
  target_link_libraries(test_sim_suites ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_sim_suites PRIVATE EDENET_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  # Runs the built tool twice: byte-identical bags, expected topics and frames.
  catkin_add_gtest(test_gpr_simulate_bag test/sim/test_gpr_simulate_bag.cpp)
  target_link_libraries(test_gpr_simulate_bag edenet_ros ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_gpr_simulate_bag PRIVATE
    GPR_SIMULATE_EXE="$<TARGET_FILE:gpr_simulate>")
  add_dependencies(test_gpr_simulate_bag gpr_simulate)
endif()
