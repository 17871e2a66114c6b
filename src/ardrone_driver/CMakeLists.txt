cmake_minimum_required(VERSION 3.10)
project(ardrone_driver)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(ARDRONE_DRIVER_WARNINGS -Wall -Wextra -Werror)

set(ARDRONE_DRIVER_CATKIN_DEPS
  ardrone_common
  ardrone_msgs
  ardrone_protocol
  camera_info_manager
  diagnostic_msgs
  diagnostic_updater
  geometry_msgs
  image_transport
  roscpp
  sensor_msgs
  std_msgs
  std_srvs
  tf2_ros
)
find_package(catkin REQUIRED COMPONENTS ${ARDRONE_DRIVER_CATKIN_DEPS})
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavutil libswscale)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS ${ARDRONE_DRIVER_CATKIN_DEPS}
  DEPENDS EIGEN3 YAML_CPP
)

# ROS-free protocol library: no catkin include directories on purpose, and a configure-time check
# that none of its files includes a ROS or message header.
# The connection (DroneClient) and the AR.Drone 1.0 video (the UVLC codec and the UDP 5555 link)
# are part of it.
set(ARDRONE_DRIVER_CORE_SOURCES
  src/ardrone1_images.cpp
  src/config_handshake.cpp
  src/driver_params.cpp
  src/drone_client.cpp
  src/drone_client_loops.cpp
  src/drone_client_video.cpp
  src/drone_link.cpp
  src/uvlc_video_link.cpp
  src/video_decoder.cpp
)
set(ARDRONE_DRIVER_CORE_HEADERS
  include/${PROJECT_NAME}/ardrone1_camera.h
  include/${PROJECT_NAME}/config_handshake.h
  include/${PROJECT_NAME}/driver_params.h
  include/${PROJECT_NAME}/drone_client.h
  include/${PROJECT_NAME}/drone_link.h
  include/${PROJECT_NAME}/uvlc_video_link.h
  include/${PROJECT_NAME}/video_decoder.h
)
foreach(f ${ARDRONE_DRIVER_CORE_SOURCES} ${ARDRONE_DRIVER_CORE_HEADERS})
  file(STRINGS ${f} ros_includes REGEX "#include [<\"](ros/|tf2|[a-z_]+_msgs/|${PROJECT_NAME}/ros/)")
  if(ros_includes)
    message(FATAL_ERROR "${f} is part of the ROS-free core but includes: ${ros_includes}")
  endif()
endforeach()
add_library(${PROJECT_NAME}_core ${ARDRONE_DRIVER_CORE_SOURCES})
# Its suite dependencies are ROS-free too: ardrone_protocol and ardrone_common's core (the parameter
# schema). Their include directories only (ardrone_common's exported ones filtered to its own), never
# the catkin-wide ones.
# (catkin_lint counts a component's include directory next to the catkin-wide ones as a duplicate;
# here they go to different targets.)
#catkin_lint: ignore duplicate_include_path
set(ARDRONE_DRIVER_CORE_INCLUDES ${ardrone_common_INCLUDE_DIRS})
list(FILTER ARDRONE_DRIVER_CORE_INCLUDES INCLUDE REGEX "ardrone_common")
list(APPEND ARDRONE_DRIVER_CORE_INCLUDES ${ardrone_protocol_CORE_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})
target_include_directories(${PROJECT_NAME}_core PUBLIC include)
target_include_directories(${PROJECT_NAME}_core SYSTEM PRIVATE ${ARDRONE_DRIVER_CORE_INCLUDES})
target_link_libraries(${PROJECT_NAME}_core PUBLIC ${ardrone_protocol_CORE_LIBRARIES} ${ardrone_common_CORE_LIBRARIES}
  yaml-cpp PRIVATE PkgConfig::LIBAV)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${ARDRONE_DRIVER_WARNINGS})

# Thin ROS layer: conversions, parameter reader, the wrapper class.
add_library(${PROJECT_NAME}_ros
  src/ros/conversions.cpp
  src/ros/driver_diagnostics.cpp
  src/ros/driver_ros.cpp
  src/ros/param_reader.cpp
)
target_include_directories(${PROJECT_NAME}_ros PUBLIC include)
target_include_directories(${PROJECT_NAME}_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${ARDRONE_DRIVER_WARNINGS})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})

add_executable(${PROJECT_NAME}_node src/nodes/ardrone_driver_node.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
target_include_directories(${PROJECT_NAME}_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_compile_options(${PROJECT_NAME}_node PRIVATE ${ARDRONE_DRIVER_WARNINGS})

# Benchmark (scripts/bench runs it as bench_driver --out DIR).
add_executable(bench_driver bench/bench_driver.cpp)
target_link_libraries(bench_driver ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
target_include_directories(bench_driver SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_compile_options(bench_driver PRIVATE ${ARDRONE_DRIVER_WARNINGS})
target_compile_definitions(bench_driver PRIVATE ARDRONE_DRIVER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS ${PROJECT_NAME}_node bench_driver
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  pkg_check_modules(YAMLCPP REQUIRED IMPORTED_TARGET yaml-cpp)
  set(ARDRONE_DRIVER_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  get_filename_component(ARDRONE_DRIVER_CONFIG_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../config" ABSOLUTE)

  # A unit test of the ROS-free core: ardrone_common's gtest (the one main, the warning flags), the
  # core's include directories, the captures and the suite's config directory.
  function(driver_core_gtest target)
    ardrone_add_gtest(${target} ${ARGN})
    target_link_libraries(${target} ${PROJECT_NAME}_core)
    target_include_directories(${target} SYSTEM PRIVATE ${ARDRONE_DRIVER_CORE_INCLUDES})
    target_compile_definitions(${target} PRIVATE ARDRONE_DRIVER_TEST_DATA="${ARDRONE_DRIVER_TEST_DATA}"
      ARDRONE_DRIVER_CONFIG_DIR="${ARDRONE_DRIVER_CONFIG_DIR}")
  endfunction()
  driver_core_gtest(driver_pave_video_test test/unit/pave_video_test.cpp)
  target_link_libraries(driver_pave_video_test PkgConfig::LIBAV)
  driver_core_gtest(driver_drone_link_test test/unit/drone_link_test.cpp)
  driver_core_gtest(driver_params_test test/unit/params_test.cpp)
  target_link_libraries(driver_params_test PkgConfig::YAMLCPP)
  driver_core_gtest(driver_fuzz_corpus_test test/unit/fuzz_corpus_test.cpp test/fuzz/fuzz_targets.cpp
    test/fuzz/uvlc_fuzz_target.cpp)
  driver_core_gtest(driver_uvlc_codec_test test/unit/uvlc_codec_test.cpp)
  # Opens UDP sockets on 127.0.0.1 (ephemeral ports).
  driver_core_gtest(driver_uvlc_video_link_test test/unit/uvlc_video_link_test.cpp)

  catkin_add_gtest(driver_conversions_test test/unit/conversions_test.cpp)
  target_link_libraries(driver_conversions_test ${PROJECT_NAME}_ros ${catkin_LIBRARIES} gtest_main)
  target_include_directories(driver_conversions_test SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_compile_options(driver_conversions_test PRIVATE ${ARDRONE_DRIVER_WARNINGS})
  target_compile_definitions(driver_conversions_test PRIVATE ARDRONE_DRIVER_TEST_DATA="${ARDRONE_DRIVER_TEST_DATA}")

  # The driver against the real emulator (a test dependency only: the emulator never uses the driver).
  find_package(ardrone_emulator REQUIRED)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc)
  set(ARDRONE_DRIVER_EMULATOR_DEFINITIONS ARDRONE_CONFIG_DIR="${ARDRONE_DRIVER_CONFIG_DIR}")
  foreach(unit drone_client emulator video_stream)
    catkin_add_gtest(driver_${unit}_test test/emulator/${unit}_test.cpp)
    target_link_libraries(driver_${unit}_test ${PROJECT_NAME}_core ${ardrone_emulator_LIBRARIES} gtest_main)
    target_include_directories(driver_${unit}_test SYSTEM PRIVATE ${ardrone_emulator_INCLUDE_DIRS})
    target_compile_options(driver_${unit}_test PRIVATE ${ARDRONE_DRIVER_WARNINGS})
    target_compile_definitions(driver_${unit}_test PRIVATE ${ARDRONE_DRIVER_EMULATOR_DEFINITIONS})
  endforeach()
  add_rostest(test/emulator/emulator_flight.test DEPENDENCIES ${PROJECT_NAME}_node)
  # The same in model 1 (an AR.Drone 1.0: UVLC video over UDP, 176x144 bottom images).
  add_rostest(test/emulator/emulator_model1.test DEPENDENCIES ${PROJECT_NAME}_node)

  # The node against the emulator in the test process, with its fault injection; a second node in
  # model 1 against the emulator as an AR.Drone 1.0.
  add_rostest_gtest(driver_rostest test/ros/driver.test test/ros/driver_rostest.cpp test/ros/driver_model1_rostest.cpp)
  target_link_libraries(driver_rostest ${ardrone_emulator_LIBRARIES} ${catkin_LIBRARIES} gtest_main)
  target_include_directories(driver_rostest SYSTEM PRIVATE ${ardrone_emulator_INCLUDE_DIRS} ${catkin_INCLUDE_DIRS})
  target_compile_options(driver_rostest PRIVATE ${ARDRONE_DRIVER_WARNINGS})
  target_compile_definitions(driver_rostest PRIVATE ${ARDRONE_DRIVER_EMULATOR_DEFINITIONS})
  add_dependencies(driver_rostest ${PROJECT_NAME}_node)

  # Benchmark of the emulator over loopback, with this driver's session as the client: navdata rate,
  # video fps, encode latency (scripts/bench runs it as bench_emulator --out DIR).
  add_executable(bench_emulator bench/bench_emulator.cpp)
  target_link_libraries(bench_emulator ${PROJECT_NAME}_core ${ardrone_emulator_LIBRARIES})
  target_include_directories(bench_emulator SYSTEM PRIVATE ${ardrone_emulator_INCLUDE_DIRS})
  target_compile_options(bench_emulator PRIVATE ${ARDRONE_DRIVER_WARNINGS})
  target_compile_definitions(bench_emulator PRIVATE ${ARDRONE_DRIVER_EMULATOR_DEFINITIONS})
  install(TARGETS bench_emulator RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  if(TARGET ardrone_sim_worlds)
    foreach(t driver_drone_client_test driver_emulator_test driver_rostest driver_video_stream_test bench_emulator)
      add_dependencies(${t} ardrone_sim_worlds)  # the generated floor textures
    endforeach()
  endif()
endif()

# Benchmark (scripts/bench runs it as bench_uvlc --out DIR).
add_executable(bench_uvlc bench/bench_uvlc.cpp)
target_link_libraries(bench_uvlc ${PROJECT_NAME}_core)
target_compile_options(bench_uvlc PRIVATE ${ARDRONE_DRIVER_WARNINGS})
target_include_directories(bench_uvlc SYSTEM PRIVATE ${ARDRONE_DRIVER_CORE_INCLUDES})
target_compile_definitions(bench_uvlc PRIVATE ARDRONE_DRIVER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
install(TARGETS bench_uvlc RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
