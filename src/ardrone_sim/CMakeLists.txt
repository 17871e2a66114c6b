cmake_minimum_required(VERSION 3.10)
project(ardrone_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(catkin REQUIRED COMPONENTS
  visual_map
)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS visual_map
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
  src/simulator.cpp
  src/sonar.cpp
  src/world.cpp
  src/yaml_reader.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${catkin_LIBRARIES} ${OpenCV_LIBRARIES} yaml-cpp)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${ARDRONE_SIM_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  set(ARDRONE_SIM_TEST_DEFINITIONS
    ARDRONE_SIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    ARDRONE_SIM_CONFIG_DIR="${ARDRONE_SIM_CONFIG_DIR}")
  foreach(unit command motion_model renderer sensor_model simulator world)
    catkin_add_gtest(test_${unit} test/unit/${unit}_test.cpp test/unit/test_main.cpp)
    target_link_libraries(test_${unit} ${PROJECT_NAME}_core)
    target_compile_options(test_${unit} PRIVATE ${ARDRONE_SIM_WARNINGS})
    target_compile_definitions(test_${unit} PRIVATE ${ARDRONE_SIM_TEST_DEFINITIONS})
  endforeach()
endif()
