cmake_minimum_required(VERSION 3.10)
project(ardrone_ekf)

set(EKF_CATKIN_DEPS
  ardrone_common
  ardrone_msgs
  diagnostic_msgs
  diagnostic_updater
  geometry_msgs
  nav_msgs
  roscpp
  sensor_msgs
  std_msgs
  std_srvs
  tf2
  tf2_eigen
  tf2_ros
)
find_package(catkin REQUIRED COMPONENTS ${EKF_CATKIN_DEPS})
find_package(Eigen3 REQUIRED)
ardrone_compile_settings()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS ${EKF_CATKIN_DEPS}
  DEPENDS EIGEN3
)

# Include directories per target: the core sees Eigen and ardrone_common_core, never the catkin (ROS) ones.
include_directories(include)
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS})
set(EKF_WARNINGS ${ARDRONE_WARNINGS})

# ROS-free core: parameters, state, measurement models, history (Eigen and ardrone_common_core only).
add_library(${PROJECT_NAME}_core
  src/config_yaml.cpp
  src/ekf.cpp
  src/estimator.cpp
  src/params.cpp
  src/state.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${ardrone_common_CORE_LIBRARIES})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${EKF_WARNINGS})

# ROS layer: conversions, parameter reader, the node wrapper.
add_library(${PROJECT_NAME}_ros
  src/ros/conversions.cpp
  src/ros/ekf_node.cpp
  src/ros/param_reader.cpp
)
target_include_directories(${PROJECT_NAME}_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${EKF_WARNINGS})

add_executable(${PROJECT_NAME}_node src/nodes/${PROJECT_NAME}_node.cpp)
target_include_directories(${PROJECT_NAME}_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
target_compile_options(${PROJECT_NAME}_node PRIVATE ${EKF_WARNINGS})

# Benchmark (scripts/bench runs it as bench_ekf --out DIR); drives the core with the synthetic flights
# of the tests.
add_executable(bench_ekf bench/bench_ekf.cpp test/common/synthetic.cpp)
target_link_libraries(bench_ekf ${PROJECT_NAME}_core)
target_compile_options(bench_ekf PRIVATE ${EKF_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS ${PROJECT_NAME}_node bench_ekf
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
# The suite keeps launch files and configs at the workspace root; ours are installed with the same
# relative layout, so that launch/include/ekf.launch still finds ../../config/ekf.yaml.
get_filename_component(SUITE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
#catkin_lint: ignore_once external_file
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/../../launch/include/ekf.launch
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/launch/include
)
#catkin_lint: ignore_once external_file
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/../../config/ekf.yaml
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/config
)

if(CATKIN_ENABLE_TESTING)
  set(EKF_SYNTHETIC test/common/synthetic.cpp)
  ardrone_add_gtest(${PROJECT_NAME}_test_models test/unit/ekf_models_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test_models ${PROJECT_NAME}_core)
  target_compile_options(${PROJECT_NAME}_test_models PRIVATE ${EKF_WARNINGS})

  ardrone_add_gtest(${PROJECT_NAME}_test_estimator test/unit/estimator_test.cpp ${EKF_SYNTHETIC})
  target_link_libraries(${PROJECT_NAME}_test_estimator ${PROJECT_NAME}_core)
  target_compile_options(${PROJECT_NAME}_test_estimator PRIVATE ${EKF_WARNINGS})

  ardrone_add_gtest(${PROJECT_NAME}_test_trajectory test/unit/trajectory_test.cpp ${EKF_SYNTHETIC})
  target_link_libraries(${PROJECT_NAME}_test_trajectory ${PROJECT_NAME}_core)
  target_compile_options(${PROJECT_NAME}_test_trajectory PRIVATE ${EKF_WARNINGS})

  find_package(rostest REQUIRED)
  find_package(rosgraph_msgs REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_test_node_contract test/ros/node_contract.test test/ros/node_contract_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test_node_contract ${catkin_LIBRARIES})
  target_include_directories(${PROJECT_NAME}_test_node_contract SYSTEM PRIVATE ${catkin_INCLUDE_DIRS} ${rosgraph_msgs_INCLUDE_DIRS})
  add_dependencies(${PROJECT_NAME}_test_node_contract ${PROJECT_NAME}_node ${catkin_EXPORTED_TARGETS})
  target_compile_options(${PROJECT_NAME}_test_node_contract PRIVATE ${EKF_WARNINGS})

  add_rostest_gtest(${PROJECT_NAME}_test_param_reader test/ros/param_reader.test test/ros/param_reader_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test_param_reader ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
  target_include_directories(${PROJECT_NAME}_test_param_reader SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_compile_options(${PROJECT_NAME}_test_param_reader PRIVATE ${EKF_WARNINGS})

  add_rostest(test/ros/timer_publishing.test DEPENDENCIES ${PROJECT_NAME}_node)

  # On the simulator, two 8-shape rounds each: dead reckoning, and ground-truth fixes 100 ms late. They need
  # ardrone_sim and ardrone_autopilot in the same workspace build (test_depend).
  if(TARGET ardrone_sim_node AND TARGET autopilot_node)
    add_rostest(test/ros/sim_dead_reckoning.test DEPENDENCIES ${PROJECT_NAME}_node ardrone_sim_node autopilot_node)
    add_rostest(test/ros/sim_ground_truth_fixes.test
      DEPENDENCIES ${PROJECT_NAME}_node ardrone_sim_node autopilot_node)
  else()
    message(STATUS "${PROJECT_NAME}: ardrone_sim or ardrone_autopilot not in this build: simulator tests skipped")
  endif()

  ardrone_add_gtest(${PROJECT_NAME}_test_config test/unit/config_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test_config ${PROJECT_NAME}_core)
  target_compile_options(${PROJECT_NAME}_test_config PRIVATE ${EKF_WARNINGS})
  target_compile_definitions(${PROJECT_NAME}_test_config PRIVATE
    EKF_CONFIG_YAML="${SUITE_ROOT}/config/ekf.yaml")

  ardrone_check_core(${PROJECT_NAME}_core)
endif()
