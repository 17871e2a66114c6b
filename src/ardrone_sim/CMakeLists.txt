cmake_minimum_required(VERSION 3.10)
project(ardrone_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(catkin REQUIRED COMPONENTS
  ardrone_msgs
  ardrone_protocol
  diagnostic_msgs
  diagnostic_updater
  geometry_msgs
  image_transport
  nav_msgs
  roscpp
  rosgraph_msgs
  sensor_msgs
  std_msgs
  std_srvs
  tf2_eigen
  tf2_ros
  visual_map
  xmlrpcpp
)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS ardrone_msgs ardrone_protocol diagnostic_msgs diagnostic_updater geometry_msgs image_transport nav_msgs
    roscpp rosgraph_msgs sensor_msgs std_msgs std_srvs tf2_eigen tf2_ros visual_map xmlrpcpp
  DEPENDS EIGEN3 OpenCV
)

set(ARDRONE_SIM_WARNINGS -Wall -Wextra -Werror)
set(ARDRONE_SIM_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../config)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ROS-free core: motion model, sensor model, renderer, worlds (Eigen, OpenCV, yaml-cpp and
# visual_map_core only).
add_library(${PROJECT_NAME}_core
  src/camera.cpp
  src/command.cpp
  src/motion_model.cpp
  src/mounts.cpp
  src/noise.cpp
  src/random.cpp
  src/renderer.cpp
  src/sensor_model.cpp
  src/sim_config.cpp
  src/simulator.cpp
  src/sonar.cpp
  src/world.cpp
  src/yaml_reader.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${visual_map_LIBRARIES} ${ardrone_protocol_LIBRARIES} ${OpenCV_LIBRARIES}
  yaml-cpp)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${ARDRONE_SIM_WARNINGS})

# ROS layer: conversions, the parameter reader, the node's wrapper class.
add_library(${PROJECT_NAME}_ros
  src/ros/conversions.cpp
  src/ros/param_reader.cpp
  src/ros/sim_node.cpp
)
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${ARDRONE_SIM_WARNINGS})

add_executable(${PROJECT_NAME}_node src/nodes/ardrone_sim_node.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_ros)
target_compile_options(${PROJECT_NAME}_node PRIVATE ${ARDRONE_SIM_WARNINGS})

# Floor textures of the shipped worlds, generated deterministically next to their YAML
# (config/worlds/<world>_floor.png, ignored by git).
set(ARDRONE_SIM_WORLDS gym concrete)
set(ARDRONE_SIM_FLOOR_IMAGES)
foreach(world ${ARDRONE_SIM_WORLDS})
  set(image ${ARDRONE_SIM_CONFIG_DIR}/worlds/${world}_floor.png)
  add_custom_command(OUTPUT ${image}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/generate_floor.py
      ${ARDRONE_SIM_CONFIG_DIR}/worlds/${world}.yaml
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/generate_floor.py ${ARDRONE_SIM_CONFIG_DIR}/worlds/${world}.yaml
    COMMENT "Generating the ${world} floor texture"
    VERBATIM)
  list(APPEND ARDRONE_SIM_FLOOR_IMAGES ${image})
endforeach()
add_custom_target(${PROJECT_NAME}_worlds ALL DEPENDS ${ARDRONE_SIM_FLOOR_IMAGES})

# Benchmark: scripts/bench runs it as bench_sim_speed --out DIR.
add_executable(bench_sim_speed bench/bench_sim_speed.cpp)
target_link_libraries(bench_sim_speed ${PROJECT_NAME}_core)
target_compile_options(bench_sim_speed PRIVATE ${ARDRONE_SIM_WARNINGS})
target_compile_definitions(bench_sim_speed PRIVATE ARDRONE_SIM_CONFIG_DIR="${ARDRONE_SIM_CONFIG_DIR}")
add_dependencies(bench_sim_speed ${PROJECT_NAME}_worlds)

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(TARGETS ${PROJECT_NAME}_node bench_sim_speed
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
catkin_install_python(PROGRAMS scripts/generate_floor.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  set(ARDRONE_SIM_TEST_DEFINITIONS
    ARDRONE_SIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    ARDRONE_SIM_CONFIG_DIR="${ARDRONE_SIM_CONFIG_DIR}")
  foreach(unit command motion_model renderer sensor_model sim_config simulator world worlds)
    catkin_add_gtest(test_${unit} test/unit/${unit}_test.cpp test/unit/test_main.cpp)
    target_link_libraries(test_${unit} ${PROJECT_NAME}_core)
    target_compile_options(test_${unit} PRIVATE ${ARDRONE_SIM_WARNINGS})
    target_compile_definitions(test_${unit} PRIVATE ${ARDRONE_SIM_TEST_DEFINITIONS})
  endforeach()
  add_dependencies(test_worlds ${PROJECT_NAME}_worlds)
  add_dependencies(test_sim_config ${PROJECT_NAME}_worlds)
  catkin_add_gtest(test_conversions test/unit/conversions_test.cpp test/unit/test_main.cpp)
  target_link_libraries(test_conversions ${PROJECT_NAME}_ros)
  target_compile_options(test_conversions PRIVATE ${ARDRONE_SIM_WARNINGS})

  find_package(rostest REQUIRED)
  add_rostest(test/ros/sim_contract.test DEPENDENCIES ${PROJECT_NAME}_node)

  catkin_run_tests_target(pytest test_generate_floor pytest-test_generate_floor.xml
    COMMAND "/usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test/test_generate_floor.py --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-test_generate_floor.xml")
endif()
