cmake_minimum_required(VERSION 3.10)
project(visual_map)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)
find_package(octomap REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  DEPENDS EIGEN3 OCTOMAP OpenCV YAML_CPP
)

include_directories(include)
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})

set(VISUAL_MAP_WARNINGS -Wall -Wextra -Werror)

# ROS-free core: camera model and floor-plane geometry, feature extraction, texture map, feature
# map, elevation layer and map files (Eigen, OpenCV, OctoMap, yaml-cpp).
add_library(${PROJECT_NAME}_core
  src/camera_model.cpp
  src/elevation_map.cpp
  src/feature_extractor.cpp
  src/feature_map.cpp
  src/floor_geometry.cpp
  src/map_io.cpp
  src/texture_map.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${OpenCV_LIBRARIES} ${OCTOMAP_LIBRARIES} yaml-cpp)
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
  catkin_add_gtest(test_camera_model test/unit/camera_model_test.cpp)
  target_link_libraries(test_camera_model ${PROJECT_NAME}_core yaml-cpp)
  target_compile_options(test_camera_model PRIVATE ${VISUAL_MAP_WARNINGS})
  # The mount test reads the suite's frames contract.
  target_compile_definitions(test_camera_model PRIVATE
    VISUAL_MAP_FRAMES_YAML="${CMAKE_CURRENT_SOURCE_DIR}/../../config/frames.yaml")

  catkin_add_gtest(test_floor_geometry test/unit/floor_geometry_test.cpp)
  target_link_libraries(test_floor_geometry ${PROJECT_NAME}_core)
  target_compile_options(test_floor_geometry PRIVATE ${VISUAL_MAP_WARNINGS})

  foreach(unit feature_extractor texture_map feature_map elevation_map map_io)
    catkin_add_gtest(test_${unit} test/unit/${unit}_test.cpp test/unit/synthetic_floor.cpp)
    target_link_libraries(test_${unit} ${PROJECT_NAME}_core)
    target_compile_options(test_${unit} PRIVATE ${VISUAL_MAP_WARNINGS})
  endforeach()
endif()
