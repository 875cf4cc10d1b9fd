# Importers: ROS-free readers of vendor GPR formats (edenet_io), the two bag
# tools, and their tests. Included by CMakeLists.txt after edenet_core / edenet_ros and
# catkin_package(), so the tools land in devel/lib/edenet_localization (rosrun finds them).

add_library(edenet_io
  src/io/array_export.cpp
  src/io/byte_buffer.cpp
  src/io/civil_time.cpp
  src/io/cmu.cpp
  src/io/dt1.cpp
  src/io/dzt.cpp
  src/io/grid.cpp
  src/io/grounded.cpp
  src/io/importer.cpp
  src/io/ipr.cpp
  src/io/limits.cpp
  src/io/mala.cpp
  src/io/nmea.cpp
  src/io/npy.cpp
  src/io/options.cpp
  src/io/placement.cpp
  src/io/positions_table.cpp
  src/io/recording.cpp
  src/io/text_table.cpp
  src/io/track.cpp)
target_link_libraries(edenet_io edenet_core)  # STL + the Sweep type only: no ROS here

# ---- Tools: file -> bag and bag -> arrays (the ROS side) --------------------------------
add_executable(import_gpr src/tools/import_gpr.cpp)
target_link_libraries(import_gpr edenet_offline)

add_executable(export_gpr src/tools/export_gpr.cpp)
target_link_libraries(export_gpr edenet_offline)

install(TARGETS import_gpr export_gpr RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS edenet_io
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The real recordings live outside the repository (../shared/data/real); tests skip
  # when that folder is absent, and fail instead under CI=true.
  set(EDENET_IO_TEST_DEFS EDENET_REPO_ROOT="${CMAKE_CURRENT_SOURCE_DIR}")

  catkin_add_gtest(test_io_readers
    test/io/test_npy.cpp
    test/io/test_text_formats.cpp
    test/io/test_real_files.cpp
    test/io/test_synthetic_roundtrip.cpp
    test/io/test_fuzz.cpp
    test/io/test_array_export.cpp
    test/io/test_odometry_from_positions.cpp
    test/io/test_ipr.cpp
    test/io/test_placement.cpp
    test/io/test_grid.cpp
    test/io/test_header_limits.cpp)
  target_link_libraries(test_io_readers edenet_io ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_io_readers PRIVATE ${EDENET_IO_TEST_DEFS})

  catkin_add_gtest(test_io_bag_tools test/io/test_bag_tools.cpp test/io/test_grid_import.cpp)
  target_link_libraries(test_io_bag_tools edenet_offline ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_io_bag_tools PRIVATE ${EDENET_IO_TEST_DEFS}
    IMPORT_GPR_BIN="$<TARGET_FILE:import_gpr>" EXPORT_GPR_BIN="$<TARGET_FILE:export_gpr>")
  add_dependencies(test_io_bag_tools import_gpr export_gpr)
endif()

# -DEDENET_IO_SANITIZE=ON: the readers and their tests under AddressSanitizer +
# UndefinedBehaviorSanitizer (the fuzz tests are meant to run this way in CI), e.g.
#   cmake -S . -B build_asan -DEDENET_IO_SANITIZE=ON -DCATKIN_ENABLE_TESTING=ON ...
#   cmake --build build_asan --target test_io_readers && build_asan/devel/lib/edenet_localization/test_io_readers
option(EDENET_IO_SANITIZE "Build edenet_io and its tests with ASan + UBSan" OFF)
if(EDENET_IO_SANITIZE)
  target_compile_options(edenet_io PUBLIC -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(edenet_io PUBLIC -fsanitize=address,undefined)
endif()
