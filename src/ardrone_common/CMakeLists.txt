cmake_minimum_required(VERSION 3.10)
project(ardrone_common)

set(COMMON_CATKIN_DEPS geometry_msgs roscpp tf2 tf2_ros xmlrpcpp)
find_package(catkin REQUIRED COMPONENTS ${COMMON_CATKIN_DEPS})
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS ${COMMON_CATKIN_DEPS}
  DEPENDS EIGEN3 YAML_CPP
  CFG_EXTRAS ${PROJECT_NAME}-extras.cmake
)
# The helpers this package gives its dependents (ardrone_compile_settings, ardrone_add_gtest,
# ardrone_check_core), used here too.
set(ARDRONE_CHECK_CORE_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_core_isolation)
include(cmake/${PROJECT_NAME}_macros.cmake)
ardrone_compile_settings()
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS})

# ROS-free core: parameter schema, validation, angles, benchmark report (yaml-cpp and Eigen only). Include
# directories are per target, so that the core never sees the catkin (ROS) ones.
add_library(${PROJECT_NAME}_core
  src/bench_report.cpp
  src/param_schema.cpp
  src/validation.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)
target_link_libraries(${PROJECT_NAME}_core yaml-cpp)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${ARDRONE_WARNINGS})

# ROS layer: rosparam (XmlRpc) -> YAML, and the reader that applies a schema to a node's namespace.
add_library(${PROJECT_NAME}_ros
  src/ros/param_reader.cpp
  src/ros/tf_wait.cpp
)
target_include_directories(${PROJECT_NAME}_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${ARDRONE_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(PROGRAMS scripts/check_core_isolation
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(FILES cmake/${PROJECT_NAME}_macros.cmake
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/cmake
)

if(CATKIN_ENABLE_TESTING)
  ardrone_add_gtest(${PROJECT_NAME}_test_core
    test/unit/angles_test.cpp
    test/unit/bench_report_test.cpp
    test/unit/param_schema_test.cpp
    test/unit/validation_test.cpp
  )
  target_link_libraries(${PROJECT_NAME}_test_core ${PROJECT_NAME}_core)

  find_package(rostest REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_test_param_reader test/ros/param_reader.test test/ros/param_reader_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test_param_reader ${PROJECT_NAME}_ros)
  target_include_directories(${PROJECT_NAME}_test_param_reader SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_compile_options(${PROJECT_NAME}_test_param_reader PRIVATE ${ARDRONE_WARNINGS})

  ardrone_check_core(${PROJECT_NAME}_core)

  # The isolation check itself must be able to fail: it is run on a ROS library and on a core source that
  # includes a ROS header (test/data/), and must refuse both.
  catkin_run_tests_target(pytest check_core_isolation pytest-check_core_isolation.xml
    COMMAND "env CORE_LIB=$<TARGET_FILE:${PROJECT_NAME}_core> ROS_LIB=$<TARGET_FILE:${PROJECT_NAME}_ros> /usr/bin/python3 -m pytest -q ${CMAKE_CURRENT_SOURCE_DIR}/test/python/test_check_core_isolation.py --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-check_core_isolation.xml"
    DEPENDENCIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros)
endif()
