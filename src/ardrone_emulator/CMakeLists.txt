cmake_minimum_required(VERSION 3.10)
project(ardrone_emulator)

set(ARDRONE_EMULATOR_CATKIN_DEPS
  ardrone_common
  ardrone_protocol
  ardrone_sim
  diagnostic_msgs
  diagnostic_updater
  nav_msgs
  roscpp
  std_srvs
  tf2_ros
)
find_package(catkin REQUIRED COMPONENTS ${ARDRONE_EMULATOR_CATKIN_DEPS})
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavutil libswscale)
ardrone_compile_settings()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS ${ARDRONE_EMULATOR_CATKIN_DEPS}
  DEPENDS EIGEN3 OpenCV
)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
get_filename_component(ARDRONE_EMULATOR_SUITE_CONFIG_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../config" ABSOLUTE)

# The ROS-free emulator: ardrone_sim's simulator behind the drone's sockets, speaking ardrone_protocol's wire
# formats, with libavcodec's libx264 for the video. It links the simulator's core, the protocol core and
# ardrone_common's core: never the driver, never a ROS library.
set(ARDRONE_EMULATOR_SIM_CORE ${ardrone_sim_LIBRARIES})
list(FILTER ARDRONE_EMULATOR_SIM_CORE INCLUDE REGEX "ardrone_sim_core")
add_library(${PROJECT_NAME}_core
  src/drone_config.cpp
  src/emulator.cpp
  src/emulator_params.cpp
  src/fault_injection.cpp
  src/firmware.cpp
  src/navdata_composer.cpp
  src/sockets.cpp
  src/video_stream.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${ARDRONE_EMULATOR_SIM_CORE} ${ardrone_protocol_CORE_LIBRARIES}
  ${ardrone_common_CORE_LIBRARIES} PkgConfig::LIBAV Threads::Threads yaml-cpp)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${ARDRONE_WARNINGS})
ardrone_check_core(${PROJECT_NAME}_core)

# Its ROS node: ground truth, diagnostics and the link switch around the emulator.
add_library(${PROJECT_NAME}_ros src/ros/emulator_node.cpp)
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${ARDRONE_WARNINGS})

add_executable(${PROJECT_NAME}_node src/nodes/ardrone_emulator_node.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_ros)
target_compile_options(${PROJECT_NAME}_node PRIVATE ${ARDRONE_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS ${PROJECT_NAME}_node
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
# The suite's config/ holds the emulator's YAML and the emulated cameras' calibrations.
#catkin_lint: ignore_once external_file
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/../../config/emulator.yaml
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/config
)
#catkin_lint: ignore_once external_file
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/../../config/camera_info/ardrone1_bottom_emulated.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/../../config/camera_info/ardrone1_front_emulated.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/../../config/camera_info/ardrone2_bottom_emulated.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/../../config/camera_info/ardrone2_front_emulated.yaml
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/config/camera_info
)

if(CATKIN_ENABLE_TESTING)
  foreach(unit emulator_config firmware)
    ardrone_add_gtest(emulator_${unit}_test test/unit/${unit}_test.cpp)
    target_link_libraries(emulator_${unit}_test ${PROJECT_NAME}_core)
    target_compile_definitions(emulator_${unit}_test PRIVATE
      ARDRONE_CONFIG_DIR="${ARDRONE_EMULATOR_SUITE_CONFIG_DIR}")
    if(TARGET ardrone_sim_worlds)
      add_dependencies(emulator_${unit}_test ardrone_sim_worlds)  # the generated floor textures
    endif()
  endforeach()
endif()
