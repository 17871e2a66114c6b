cmake_minimum_required(VERSION 3.10)
project(visual_map)

find_package(catkin REQUIRED COMPONENTS ardrone_common)
find_package(Eigen3 REQUIRED)
ardrone_compile_settings()
# The core's include directories are its own, Eigen's and ardrone_common_core's (through the target), never the
# catkin ones: catkin_INCLUDE_DIRS would bring roscpp's (ardrone_common's ROS layer depends on it).
#catkin_lint: ignore unused_catkin_include_dirs

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS ardrone_common
  DEPENDS EIGEN3
)

include_directories(include)
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS})

set(VISUAL_MAP_WARNINGS ${ARDRONE_WARNINGS})

# ROS-free core: camera model and floor-plane geometry (Eigen only).
add_library(${PROJECT_NAME}_core
  src/camera_model.cpp
  src/floor_geometry.cpp
)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${VISUAL_MAP_WARNINGS})

add_executable(bench_floor_geometry bench/bench_floor_geometry.cpp)
target_link_libraries(bench_floor_geometry ${PROJECT_NAME}_core ${ardrone_common_CORE_LIBRARIES})
target_include_directories(bench_floor_geometry PRIVATE test/unit)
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
  ardrone_add_gtest(${PROJECT_NAME}_test_camera_model test/unit/camera_model_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test_camera_model ${PROJECT_NAME}_core ${ardrone_common_CORE_LIBRARIES} yaml-cpp)
  # The mount test reads the suite's frames contract.
  target_compile_definitions(${PROJECT_NAME}_test_camera_model PRIVATE
    VISUAL_MAP_FRAMES_YAML="${CMAKE_CURRENT_SOURCE_DIR}/../../config/frames.yaml")

  ardrone_add_gtest(${PROJECT_NAME}_test_floor_geometry test/unit/floor_geometry_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test_floor_geometry ${PROJECT_NAME}_core ${ardrone_common_CORE_LIBRARIES})

  ardrone_check_core(${PROJECT_NAME}_core)
endif()
