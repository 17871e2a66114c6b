cmake_minimum_required(VERSION 3.10)
project(visual_map)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  DEPENDS EIGEN3
)

include_directories(include)
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS})

set(VISUAL_MAP_WARNINGS -Wall -Wextra -Werror)

# ROS-free core: camera model and floor-plane geometry (Eigen only).
add_library(${PROJECT_NAME}_core
  src/camera_model.cpp
  src/floor_geometry.cpp
)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${VISUAL_MAP_WARNINGS})

add_executable(bench_floor_geometry bench/bench_floor_geometry.cpp)
target_link_libraries(bench_floor_geometry ${PROJECT_NAME}_core)
target_compile_options(bench_floor_geometry PRIVATE ${VISUAL_MAP_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS bench_floor_geometry
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  find_package(yaml-cpp REQUIRED)
  catkin_add_gtest(test_camera_model test/unit/camera_model_test.cpp)
  target_link_libraries(test_camera_model ${PROJECT_NAME}_core yaml-cpp)
  target_compile_options(test_camera_model PRIVATE ${VISUAL_MAP_WARNINGS})
  # The mount test reads the suite's frames contract.
  target_compile_definitions(test_camera_model PRIVATE
    VISUAL_MAP_FRAMES_YAML="${CMAKE_CURRENT_SOURCE_DIR}/../../config/frames.yaml")

  catkin_add_gtest(test_floor_geometry test/unit/floor_geometry_test.cpp)
  target_link_libraries(test_floor_geometry ${PROJECT_NAME}_core)
  target_compile_options(test_floor_geometry PRIVATE ${VISUAL_MAP_WARNINGS})
endif()
