cmake_minimum_required(VERSION 3.10)
project(visual_map)

set(VISUAL_MAP_CATKIN_DEPS
  ardrone_common
  ardrone_msgs
  cv_bridge
  diagnostic_msgs
  diagnostic_updater
  geometry_msgs
  image_transport
  nodelet
  pluginlib
  roscpp
  sensor_msgs
  std_msgs
  tf2
  tf2_eigen
  tf2_ros
  visualization_msgs
)
find_package(catkin REQUIRED COMPONENTS ${VISUAL_MAP_CATKIN_DEPS})
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)
find_package(octomap REQUIRED)
find_package(yaml-cpp REQUIRED)
ardrone_compile_settings()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS ${VISUAL_MAP_CATKIN_DEPS}
  DEPENDS EIGEN3 OCTOMAP OpenCV YAML_CPP
)

include_directories(include)
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})

set(VISUAL_MAP_WARNINGS ${ARDRONE_WARNINGS})

# ROS-free core: camera model and floor-plane geometry, feature extraction, texture map, feature
# map, elevation layer, map files and parameters (Eigen, OpenCV, OctoMap, yaml-cpp, ardrone_common_core).
add_library(${PROJECT_NAME}_core
  src/camera_model.cpp
  src/elevation_map.cpp
  src/feature_extractor.cpp
  src/feature_map.cpp
  src/floor_geometry.cpp
  src/map_io.cpp
  src/params.cpp
  src/texture_map.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${ardrone_common_CORE_LIBRARIES} ${OpenCV_LIBRARIES} ${OCTOMAP_LIBRARIES}
  yaml-cpp)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${VISUAL_MAP_WARNINGS})

# ROS layer: conversions and the two wrappers (feature extractor, mapper), shared by nodes and nodelets.
add_library(${PROJECT_NAME}_ros
  src/ros/conversions.cpp
  src/ros/feature_extractor_ros.cpp
  src/ros/mapper_ros.cpp
)
target_include_directories(${PROJECT_NAME}_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${VISUAL_MAP_WARNINGS})

add_library(${PROJECT_NAME}_nodelets src/ros/nodelets.cpp)
target_include_directories(${PROJECT_NAME}_nodelets SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
target_compile_options(${PROJECT_NAME}_nodelets PRIVATE ${VISUAL_MAP_WARNINGS})

add_executable(feature_extractor src/nodes/feature_extractor_node.cpp)
target_include_directories(feature_extractor SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(feature_extractor ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
target_compile_options(feature_extractor PRIVATE ${VISUAL_MAP_WARNINGS})

add_executable(${PROJECT_NAME}_node src/nodes/visual_map_node.cpp)
target_include_directories(${PROJECT_NAME}_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
target_compile_options(${PROJECT_NAME}_node PRIVATE ${VISUAL_MAP_WARNINGS})

add_executable(bench_floor_geometry bench/bench_floor_geometry.cpp)
target_link_libraries(bench_floor_geometry ${PROJECT_NAME}_core)
target_compile_options(bench_floor_geometry PRIVATE ${VISUAL_MAP_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_ros ${PROJECT_NAME}_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS feature_extractor ${PROJECT_NAME}_node bench_floor_geometry
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(FILES nodelet_plugins.xml
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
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

  foreach(unit feature_extractor texture_map feature_map elevation_map map_io params)
    catkin_add_gtest(test_${unit} test/unit/${unit}_test.cpp test/unit/synthetic_floor.cpp)
    target_link_libraries(test_${unit} ${PROJECT_NAME}_core)
    target_compile_options(test_${unit} PRIVATE ${VISUAL_MAP_WARNINGS})
  endforeach()
  # The shipped configuration validates.
  target_compile_definitions(test_params PRIVATE
    VISUAL_MAP_CONFIG_YAML="${CMAKE_CURRENT_SOURCE_DIR}/../../config/visual_map.yaml")
  ardrone_check_core(${PROJECT_NAME}_core)
endif()
