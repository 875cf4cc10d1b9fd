cmake_minimum_required(VERSION 3.16)
project(edenet_localization)

# Release unless the user chooses: the forward pass and the simulator are hot loops.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

# make sanitize (build-asan/): ASan + UBSan (LSan comes with ASan), every finding fatal.
# make fuzz (build-fuzz/, clang): the same, plus libFuzzer's coverage instrumentation.
option(EDENET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EDENET_FUZZ "Build the libFuzzer targets (clang; implies the sanitizers)" OFF)
if(EDENET_SANITIZE OR EDENET_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(EDENET_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

set(CATKIN_DEPS
  roscpp roslib nodelet pluginlib rosbag std_msgs geometry_msgs sensor_msgs nav_msgs
  diagnostic_msgs diagnostic_updater tf2 tf2_ros tf2_geometry_msgs tf2_msgs std_srvs topic_tools
  message_generation)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
find_package(Eigen3 REQUIRED)
find_package(flann REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)  # the tools' command lines
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256
find_package(yaml-cpp REQUIRED)                   # the offline tools' config files
find_package(nlohmann_json 3 REQUIRED)            # the weights-file header

# The Python package src/edenet_localization (setup.py). Before generate_messages: the devel
# space's edenet_localization/__init__.py then relays to src/, beside the generated .msg module.
catkin_python_setup()

add_message_files(FILES GprScan.msg LocalizationCandidate.msg Localization.msg)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES edenet_util edenet_core edenet_geo edenet_map edenet_model edenet_io edenet_sim edenet_localize edenet_ros
            edenet_offline
  CATKIN_DEPENDS roscpp nodelet rosbag std_msgs geometry_msgs sensor_msgs nav_msgs
                 diagnostic_msgs diagnostic_updater tf2 tf2_ros std_srvs topic_tools message_runtime
  DEPENDS EIGEN3)

# Installed binaries find the package's libraries beside them (lib/) or one folder up (the
# tools in lib/edenet_localization/) without LD_LIBRARY_PATH, wherever the install space
# is put (DESTDIR staging, a copied tree).
set(CMAKE_INSTALL_RPATH "$ORIGIN:$ORIGIN/..")

# ---- ROS-free utilities: SHA-256 (OpenSSL), atomic outputs, progress bar -------------
# OpenSSL, yaml-cpp and nlohmann-json are private to the libraries that use them: no
# public header includes them.
add_library(edenet_util
  src/util/sha256.cpp
  src/util/progress.cpp
  src/util/atomic_file.cpp)
target_include_directories(edenet_util PUBLIC include)
target_link_libraries(edenet_util PRIVATE OpenSSL::Crypto)

# ---- ROS-free core: the scan pipeline and its configuration (STL, Eigen) --------------
add_library(edenet_core
  src/core/sweep.cpp
  src/core/preprocess.cpp
  src/core/channel_shift.cpp
  src/core/depth_shift.cpp
  src/core/rolling_window.cpp
  src/core/scan_pipeline.cpp
  src/core/travelled_distance.cpp
  src/core/pose_history.cpp
  src/core/mounting.cpp
  src/core/odometry_check.cpp
  src/core/params.cpp
  src/core/yaml_scalar.cpp
  src/core/flat_yaml.cpp
  src/core/trace_config.cpp
  src/core/trace_layout.cpp
  src/core/header_trace.cpp)
target_include_directories(edenet_core PUBLIC include ${EIGEN3_INCLUDE_DIRS})
target_link_libraries(edenet_core PUBLIC edenet_util PRIVATE yaml-cpp)

# ---- ROS-free geography: UTM <-> lat/lon (GeographicLib), route geometry -------------
add_library(edenet_geo
  src/geo/utm.cpp
  src/geo/gps_fix.cpp
  src/geo/polyline.cpp)
target_include_directories(edenet_geo PUBLIC include ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(edenet_geo ${GeographicLib_LIBRARIES})

# ---- ROS-free map layer: descriptor search (FLANN), map files ------------------------
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(edenet_map
  src/map/descriptor_index.cpp
  src/map/file_seal.cpp
  src/map/descriptor_map.cpp
  src/map/map_file.cpp
  src/map/h5_file.cpp)
target_include_directories(edenet_map PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(edenet_map edenet_core flann::flann_cpp ${HDF5_C_LIBRARIES})

# ---- ROS-free localization: configuration, map trajectories, place filter, localizer --
# (edenet_model comes from cmake/edenet.cmake, included below: the localizer needs it.)
add_library(edenet_localize
  src/localize/localizer_config.cpp
  src/localize/map_track.cpp
  src/localize/place_filter.cpp
  src/localize/disc_mass.cpp
  src/localize/confidence_model.cpp
  src/localize/localizer.cpp
  src/localize/localizer_input.cpp
  src/localize/compatibility.cpp)
target_link_libraries(edenet_localize edenet_map edenet_model edenet_geo)

# ---- ROS wrapper library -------------------------------------------------------------
add_library(edenet_ros
  src/ros/conversions.cpp
  src/ros/param_reader.cpp
  src/ros/localizer_ros.cpp
  src/ros/localizer_ros_amcl.cpp
  src/ros/amcl_interface.cpp
  src/ros/localization_outputs.cpp
  src/ros/mounting_lookup.cpp
  src/ros/trace_adapter_ros.cpp)
target_include_directories(edenet_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(edenet_ros edenet_localize edenet_geo ${catkin_LIBRARIES})
add_dependencies(edenet_ros ${PROJECT_NAME}_generate_messages_cpp)

# ---- Offline layer: what the tools share (bags in and out, configuration, replay, map
# building); each file in src/tools is a main() over it -------------------------------
add_library(edenet_offline
  src/offline/tool_options.cpp
  src/offline/tool_common.cpp
  src/offline/survey_bag.cpp
  src/offline/bag_validator.cpp
  src/offline/atomic_bag.cpp
  src/offline/bag_replay.cpp
  src/offline/map_build.cpp
  src/offline/window_export.cpp
  src/offline/gpr_import.cpp
  src/offline/recording_bag.cpp
  src/offline/map_extension.cpp
  src/offline/build_map_args.cpp
  src/offline/sim_args.cpp
  src/offline/sim_bag_writer.cpp)
target_link_libraries(edenet_offline edenet_ros edenet_io edenet_sim edenet_map edenet_model Boost::program_options)
add_executable(export_windows src/tools/export_windows.cpp)
target_link_libraries(export_windows edenet_offline)
add_executable(localize_bag src/tools/localize_bag.cpp)  # the online localizer, replayed offline
target_link_libraries(localize_bag edenet_offline)

# ---- Thin shells: nodes and nodelets (the localizer; the adapter from drivers' traces) -
add_executable(localizer_node src/nodes/localizer_node.cpp)
target_link_libraries(localizer_node edenet_ros)
add_executable(trace_adapter_node src/nodes/trace_adapter_node.cpp)
target_link_libraries(trace_adapter_node edenet_ros)

add_library(edenet_localization_nodelet src/nodelets/localizer_nodelet.cpp src/nodelets/trace_adapter_nodelet.cpp)
target_link_libraries(edenet_localization_nodelet edenet_ros)

install(TARGETS edenet_util edenet_core edenet_geo edenet_map edenet_localize edenet_ros edenet_offline edenet_localization_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS localizer_node trace_adapter_node export_windows localize_bag RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The Python tools, installed for rosrun edenet_localization <name>.py. The destination is
# absolute so catkin writes no devel-space relay: make build's devel space lies inside the
# package folder, where rosrun would find each script twice more (relay and source) and ask
# which to run; in the devel space rosrun runs the source script itself.
catkin_install_python(PROGRAMS
  scripts/calibrate_confidence.py scripts/fit_confidence_model.py scripts/diagnostics_summary.py scripts/eval_retrieval.py
  scripts/evaluate.py scripts/export_suite_windows.py scripts/generate_suite.py
  scripts/localization_monitor.py scripts/perturb_bag.py scripts/plot_bscan.py scripts/readme_table.py
  scripts/real_grids.py scripts/score_replay.py scripts/splice_bags.py scripts/train_edenet.py
  scripts/weights_for_input.py
  DESTINATION ${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

# ---- Modules, one cmake file each (libraries, tools, their tests and benchmarks) ------
find_package(benchmark QUIET)
add_custom_target(benchmarks)  # `make bench` builds this and runs every bench_* it made
foreach(part simulator importers edenet map_builder)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/${part}.cmake)
endforeach()
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/fuzz.cmake)  # fuzz targets and the corpus replay of make test

# ---- Benchmarks (make bench) ---------------------------------------------------------
if(benchmark_FOUND)
  add_executable(bench_scan_core EXCLUDE_FROM_ALL bench/bench_scan_core.cpp)
  target_link_libraries(bench_scan_core edenet_core benchmark::benchmark)
  add_dependencies(benchmarks bench_scan_core)
endif()

# ---- Tests (make test) ---------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_scan_core
    test/core/test_sweep.cpp
    test/core/test_preprocess.cpp
    test/core/test_channel_shift.cpp
    test/core/test_depth_shift.cpp
    test/core/test_rolling_window.cpp
    test/core/test_scan_pipeline.cpp
    test/core/test_travelled_distance.cpp
    test/core/test_params.cpp
    test/core/test_sha256.cpp
    test/core/test_mounting.cpp
    test/core/test_trace_layout.cpp
    test/core/test_header_trace.cpp)
  target_link_libraries(test_scan_core edenet_localize ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_scan_core PRIVATE EDENET_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  catkin_add_gtest(test_map test/map/test_descriptor_index.cpp test/map/test_map_file.cpp)
  target_link_libraries(test_map edenet_map ${GTEST_MAIN_LIBRARIES})

  catkin_add_gtest(test_localize test/localize/test_place_filter.cpp test/localize/test_confidence_model.cpp)
  target_link_libraries(test_localize edenet_localize ${GTEST_MAIN_LIBRARIES})
  # The Localizer class on a simulated road (gpr_simulate + build_map in its set-up).
  catkin_add_gtest(test_localizer test/localize/test_localizer.cpp)
  target_link_libraries(test_localizer edenet_offline ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_localizer PRIVATE EDENET_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    EDENET_GPR_SIMULATE="$<TARGET_FILE:gpr_simulate>" EDENET_BUILD_MAP="$<TARGET_FILE:build_map>")
  add_dependencies(test_localizer build_map gpr_simulate)

  catkin_add_gtest(test_bag_roundtrip test/ros/test_bag_roundtrip.cpp)
  target_link_libraries(test_bag_roundtrip edenet_ros ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_amcl_interface test/ros/test_amcl_interface.cpp test/ros/test_localization_outputs.cpp)
  target_link_libraries(test_amcl_interface edenet_ros ${GTEST_MAIN_LIBRARIES})

  # Parameter reading needs a master: a rostest that also loads every shipped yaml.
  add_rostest_gtest(test_params test/rostest/params.test test/rostest/test_params.cpp)
  target_link_libraries(test_params edenet_ros ${GTEST_LIBRARIES})

  # Data for the localizer rostests: a map of a sunny simulator run, a rainy query, a
  # kidnap bag (test/rostest/make_test_data.sh, built with the tests).
  set(TEST_DATA ${CMAKE_BINARY_DIR}/test_data)
  add_custom_command(
    OUTPUT ${TEST_DATA}/map.h5 ${TEST_DATA}/map_fused.h5 ${TEST_DATA}/query_rainy.bag ${TEST_DATA}/kidnap.bag
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/rostest/make_test_data.sh ${CATKIN_DEVEL_PREFIX} ${TEST_DATA}
    DEPENDS gpr_simulate build_map test/rostest/make_test_data.sh scripts/splice_bags.py
            config/localizer.yaml config/weights/edenet_grounded_v2.edenet
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Simulating the localizer rostests' map and query bags")
  add_custom_target(localizer_test_data DEPENDS ${TEST_DATA}/map.h5 ${TEST_DATA}/map_fused.h5 ${TEST_DATA}/query_rainy.bag
                                                ${TEST_DATA}/kidnap.bag)
  add_dependencies(tests localizer_test_data edenet_localization_nodelet localizer_node trace_adapter_node)
  set(TEST_MAP map:=${TEST_DATA}/map.h5)

  # The same checker drives the nodelet (in a manager, from the shipped launch file)
  # and the standalone node.
  # (add_rostest_gtest cannot pass launch arguments: the checkers are built by hand.)
  add_executable(localizer_input_checker EXCLUDE_FROM_ALL test/rostest/localizer_input_checker.cpp)
  target_link_libraries(localizer_input_checker edenet_ros ${GTEST_LIBRARIES})
  add_dependencies(tests localizer_input_checker)
  add_rostest(test/rostest/localizer_nodelet.test DEPENDENCIES localizer_input_checker ARGS ${TEST_MAP})
  add_rostest(test/rostest/localizer_node.test DEPENDENCIES localizer_input_checker ARGS ${TEST_MAP})
  # Replays of real bags into the nodelet and the node, a kidnap, every kind of bad input.
  add_rostest(test/rostest/localizer_replay.test ARGS ${TEST_MAP} bag:=${TEST_DATA}/query_rainy.bag)
  add_rostest(test/rostest/localizer_replay.test ARGS ${TEST_MAP} bag:=${TEST_DATA}/query_rainy.bag standalone:=true)
  add_rostest(test/rostest/localizer_rates.test ARGS ${TEST_MAP} bag:=${TEST_DATA}/query_rainy.bag)
  add_rostest(test/rostest/localizer_kidnap.test ARGS ${TEST_MAP} bag:=${TEST_DATA}/kidnap.bag)
  add_rostest(test/rostest/localizer_faults.test ARGS ${TEST_MAP} bag:=${TEST_DATA}/query_rainy.bag)
  # amcl's interfaces: ~reset, ~global_localization and the displays; an initial pose.
  add_rostest(test/rostest/localizer_services.test ARGS ${TEST_MAP} bag:=${TEST_DATA}/query_rainy.bag)
  add_rostest(test/rostest/localizer_initialpose.test ARGS ${TEST_MAP} bag:=${TEST_DATA}/query_rainy.bag)
  # The adapter from drivers' traces: every input type, malformed input; the bridge launch
  # file (adapter and localizer in one manager) end to end.
  add_rostest(test/rostest/trace_adapter.test)
  add_rostest(test/rostest/gpr_driver_bridge.test ARGS ${TEST_MAP})

  # make bench: the localizer's per-sweep cost with a 1M-entry map, on the rostest data.
  if(benchmark_FOUND)
    add_executable(bench_localizer EXCLUDE_FROM_ALL bench/bench_localizer.cpp)
    target_link_libraries(bench_localizer edenet_offline)
    target_compile_definitions(bench_localizer PRIVATE EDENET_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                               EDENET_TEST_DATA="${TEST_DATA}")
    add_dependencies(bench_localizer localizer_test_data)
    add_dependencies(benchmarks bench_localizer)
  endif()
  add_executable(pad_map EXCLUDE_FROM_ALL bench/pad_map.cpp)  # make soak's 1M-entry map
  target_link_libraries(pad_map edenet_map)

  add_executable(localizer_odometry_checker EXCLUDE_FROM_ALL test/rostest/localizer_odometry_checker.cpp)
  target_link_libraries(localizer_odometry_checker edenet_ros ${GTEST_LIBRARIES})
  add_dependencies(tests localizer_odometry_checker)
  add_rostest(test/rostest/localizer_distance.test DEPENDENCIES localizer_odometry_checker ARGS ${TEST_MAP})
endif()
