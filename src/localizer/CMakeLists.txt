cmake_minimum_required(VERSION 3.10)
project(localizer)

set(LOCALIZER_CATKIN_DEPS
  ardrone_common
  ardrone_msgs
  cv_bridge
  diagnostic_msgs
  diagnostic_updater
  geometry_msgs
  image_transport
  nav_msgs
  nodelet
  pluginlib
  roscpp
  sensor_msgs
  std_msgs
  tf2
  tf2_ros
  visual_map
  visualization_msgs
)
find_package(catkin REQUIRED COMPONENTS ${LOCALIZER_CATKIN_DEPS})
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d flann)
ardrone_compile_settings()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS ${LOCALIZER_CATKIN_DEPS}
  DEPENDS EIGEN3 OpenCV
)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

set(LOCALIZER_WARNINGS ${ARDRONE_WARNINGS})

# ROS-free core: the localizer's feature-map copy and window query, brute-force matching
# (eq. 11-12), translation RANSAC (eq. 13-17), Kabsch yaw, rigid refit, relocalization index.
# It links visual_map_core only (no ROS library).
add_library(${PROJECT_NAME}_core
  src/descriptor_matching.cpp
  src/feature_map.cpp
  src/frame_localizer.cpp
  src/kabsch.cpp
  src/map_correction.cpp
  src/rigid_fit.cpp
  src/translation_ransac.cpp
)
# visual_map_LIBRARIES also holds its ROS layer (and ardrone_common's): the core links visual_map_core alone.
set(LOCALIZER_VISUAL_MAP_CORE ${visual_map_LIBRARIES})
list(FILTER LOCALIZER_VISUAL_MAP_CORE INCLUDE REGEX "visual_map_core")
target_link_libraries(${PROJECT_NAME}_core ${LOCALIZER_VISUAL_MAP_CORE} ${ardrone_common_CORE_LIBRARIES} ${OpenCV_LIBRARIES})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${LOCALIZER_WARNINGS})

# ROS layer: conversions, parameter reader, the wrapper class shared by node and nodelet.
add_library(${PROJECT_NAME}_ros
  src/ros/conversions.cpp
  src/ros/localizer_node.cpp
  src/ros/param_reader.cpp
)
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES} ${OpenCV_LIBRARIES})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${LOCALIZER_WARNINGS})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})

add_executable(${PROJECT_NAME}_node src/nodes/localizer_node.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
target_compile_options(${PROJECT_NAME}_node PRIVATE ${LOCALIZER_WARNINGS})

add_library(${PROJECT_NAME}_nodelet src/ros/localizer_nodelet.cpp)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
target_compile_options(${PROJECT_NAME}_nodelet PRIVATE ${LOCALIZER_WARNINGS})

# Synthetic floors, rendered frames and maps with real SIFT/ORB features, shared by the tests and
# the benchmark (not installed).
add_library(${PROJECT_NAME}_synthetic STATIC test/common/synthetic_floor.cpp)
target_link_libraries(${PROJECT_NAME}_synthetic ${PROJECT_NAME}_core ${OpenCV_LIBRARIES})
target_compile_options(${PROJECT_NAME}_synthetic PRIVATE ${LOCALIZER_WARNINGS})

# The per-frame benchmark renders its frames with the simulator over its shipped worlds: built when
# ardrone_sim (a test_depend) is in the workspace.
if(CATKIN_ENABLE_TESTING)
  find_package(ardrone_sim QUIET)
endif()
if(ardrone_sim_FOUND)
  set(LOCALIZER_SIM_CORE ${ardrone_sim_LIBRARIES})
  list(FILTER LOCALIZER_SIM_CORE INCLUDE REGEX "ardrone_sim_core")
  add_executable(bench_${PROJECT_NAME} bench/bench_localizer.cpp)
  target_include_directories(bench_${PROJECT_NAME} PRIVATE test/common)
  target_include_directories(bench_${PROJECT_NAME} SYSTEM PRIVATE ${ardrone_sim_INCLUDE_DIRS})
  target_link_libraries(bench_${PROJECT_NAME} ${PROJECT_NAME}_synthetic ${PROJECT_NAME}_core ${LOCALIZER_SIM_CORE}
    ${ardrone_common_CORE_LIBRARIES})
  target_compile_options(bench_${PROJECT_NAME} PRIVATE ${LOCALIZER_WARNINGS})
  target_compile_definitions(bench_${PROJECT_NAME} PRIVATE
    LOCALIZER_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/worlds")
  if(TARGET ardrone_sim_core)
    add_dependencies(bench_${PROJECT_NAME} ardrone_sim_core ardrone_sim_worlds)
  endif()
  install(TARGETS bench_${PROJECT_NAME} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
else()
  message(STATUS "${PROJECT_NAME}: ardrone_sim not in this build: bench_${PROJECT_NAME} skipped")
endif()

add_executable(bench_${PROJECT_NAME}_ransac bench/bench_localizer_ransac.cpp)
target_link_libraries(bench_${PROJECT_NAME}_ransac ${PROJECT_NAME}_core ${ardrone_common_CORE_LIBRARIES})
target_compile_options(bench_${PROJECT_NAME}_ransac PRIVATE ${LOCALIZER_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelet ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS bench_${PROJECT_NAME}_ransac ${PROJECT_NAME}_node
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(FILES nodelet_plugins.xml
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  ardrone_add_gtest(${PROJECT_NAME}_test_core
    test/unit/feature_map_test.cpp
    test/unit/kabsch_test.cpp
    test/unit/localization_test.cpp
    test/unit/map_correction_test.cpp
    test/unit/translation_ransac_test.cpp
  )
  target_include_directories(${PROJECT_NAME}_test_core PRIVATE test/common)
  target_link_libraries(${PROJECT_NAME}_test_core ${PROJECT_NAME}_synthetic ${PROJECT_NAME}_core)
  ardrone_check_core(${PROJECT_NAME}_core)

  # The shipped config/localizer.yaml loads and validates.
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_${PROJECT_NAME}_config test/ros/config.test test/ros/config_test.cpp)
  target_link_libraries(test_${PROJECT_NAME}_config ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
  target_compile_options(test_${PROJECT_NAME}_config PRIVATE ${LOCALIZER_WARNINGS})

  # Node contract on synthetic messages (frames, cells, camera_info, tf).
  add_rostest_gtest(test_${PROJECT_NAME}_node_contract test/ros/node_contract.test test/ros/node_contract_test.cpp)
  target_include_directories(test_${PROJECT_NAME}_node_contract PRIVATE test/common)
  target_link_libraries(test_${PROJECT_NAME}_node_contract ${PROJECT_NAME}_synthetic ${PROJECT_NAME}_core
    ${catkin_LIBRARIES})
  target_compile_options(test_${PROJECT_NAME}_node_contract PRIVATE ${LOCALIZER_WARNINGS})
  add_dependencies(test_${PROJECT_NAME}_node_contract ${PROJECT_NAME}_node ${catkin_EXPORTED_TARGETS})

  # The closed loop on the simulator (two rounds, ~2 min): needs the simulator, the autopilot, the
  # EKF and visual_map's nodes in the same workspace build (test_depend).
  if(TARGET ardrone_sim_node AND TARGET autopilot_node AND TARGET ardrone_ekf_node AND TARGET feature_extractor)
    add_rostest(test/ros/sim_closed_loop.test
      DEPENDENCIES ${PROJECT_NAME}_node ardrone_sim_node autopilot_node ardrone_ekf_node feature_extractor)
  else()
    message(STATUS "${PROJECT_NAME}: simulator, autopilot, EKF or visual_map nodes not in this build: closed-loop test skipped")
  endif()
endif()
