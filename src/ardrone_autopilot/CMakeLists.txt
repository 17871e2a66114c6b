cmake_minimum_required(VERSION 3.10)
project(ardrone_autopilot)

find_package(catkin REQUIRED COMPONENTS
  ardrone_common
  ardrone_msgs
  diagnostic_msgs
  diagnostic_updater
  geometry_msgs
  nav_msgs
  roscpp
  std_msgs
)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
ardrone_compile_settings()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS ardrone_common ardrone_msgs diagnostic_msgs diagnostic_updater geometry_msgs nav_msgs roscpp std_msgs
  DEPENDS EIGEN3 YAML_CPP
)

set(OUR_WARNINGS ${ARDRONE_WARNINGS})

# Include directories per target: the core sees Eigen, yaml-cpp and ardrone_common_core, never the catkin ones.
include_directories(include)
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR})

# ROS-free core: flight files, maneuver player, velocity controller, waypoint follower.
add_library(${PROJECT_NAME}_core
  src/autopilot_config.cpp
  src/command.cpp
  src/flight_plan.cpp
  src/maneuver_player.cpp
  src/velocity_controller.cpp
  src/waypoint_follower.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${ardrone_common_CORE_LIBRARIES} ${YAML_CPP_LIBRARIES})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OUR_WARNINGS})

# ROS layer: conversions, parameter reader, the node wrapper.
add_library(${PROJECT_NAME}_ros
  src/ros/autopilot_node.cpp
  src/ros/conversions.cpp
  src/ros/param_reader.cpp
)
target_include_directories(${PROJECT_NAME}_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${OUR_WARNINGS})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})

add_executable(autopilot_node src/nodes/autopilot_node.cpp)
target_include_directories(autopilot_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(autopilot_node ${PROJECT_NAME}_ros)
target_compile_options(autopilot_node PRIVATE ${OUR_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS autopilot_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The suite's shipped YAML lives at the workspace root (config/).
  get_filename_component(SUITE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

  ardrone_add_gtest(${PROJECT_NAME}_test_core
    test/unit/flight_plan_test.cpp
    test/unit/maneuver_player_test.cpp
    test/unit/velocity_controller_test.cpp
    test/unit/waypoint_follower_test.cpp
    test/unit/config_files_test.cpp
  )
  target_link_libraries(${PROJECT_NAME}_test_core ${PROJECT_NAME}_core)
  target_compile_definitions(${PROJECT_NAME}_test_core PRIVATE SUITE_CONFIG_DIR="${SUITE_ROOT}/config")

  # ROS conversions (no roscore needed).
  ardrone_add_gtest(${PROJECT_NAME}_test_ros test/unit/conversions_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test_ros ${PROJECT_NAME}_ros)
  target_include_directories(${PROJECT_NAME}_test_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})

  ardrone_check_core(${PROJECT_NAME}_core)

  find_package(rostest REQUIRED)
  # Node contract without a simulator, then one full 8-shape on the simulator (4x real time).
  add_rostest(test/ros/refuse_flight.test DEPENDENCIES autopilot_node)
  add_rostest(test/ros/pose_loss.test DEPENDENCIES autopilot_node)
  add_rostest(test/ros/eight_shape.test DEPENDENCIES autopilot_node)
endif()
