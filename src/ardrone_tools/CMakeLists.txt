cmake_minimum_required(VERSION 3.10)
project(ardrone_tools)

find_package(catkin REQUIRED COMPONENTS ardrone_autopilot ardrone_common ardrone_ekf ardrone_msgs ardrone_sim cv_bridge
  geometry_msgs localizer nav_msgs rosbag sensor_msgs std_msgs visual_map)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
ardrone_compile_settings()

catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_offline
  CATKIN_DEPENDS ardrone_autopilot ardrone_common ardrone_ekf ardrone_msgs ardrone_sim cv_bridge geometry_msgs localizer
    nav_msgs rosbag sensor_msgs std_msgs visual_map
  DEPENDS EIGEN3 OpenCV YAML_CPP
)

set(OUR_WARNINGS ${ARDRONE_WARNINGS})

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR})

# ROS-free experiment runners on ardrone_sim_core: only the cores are linked, not ardrone_sim's ROS layer.
set(TOOLS_CORE_LIBRARIES ${ardrone_sim_LIBRARIES})
list(FILTER TOOLS_CORE_LIBRARIES INCLUDE REGEX "ardrone_sim_core")
set(TOOLS_VISUAL_MAP_CORE ${visual_map_LIBRARIES})
list(FILTER TOOLS_VISUAL_MAP_CORE INCLUDE REGEX "visual_map_core")
set(TOOLS_EKF_CORE ${ardrone_ekf_LIBRARIES})
list(FILTER TOOLS_EKF_CORE INCLUDE REGEX "ardrone_ekf_core")
set(TOOLS_AUTOPILOT_CORE ${ardrone_autopilot_LIBRARIES})
list(FILTER TOOLS_AUTOPILOT_CORE INCLUDE REGEX "ardrone_autopilot_core")
add_library(${PROJECT_NAME}_core src/dead_reckoning.cpp src/ekf_calibration.cpp src/motion_validation.cpp
  src/round_metrics.cpp)
# round_errors' arithmetic step by step, as Python rounds it (no fused multiply-add on machines that have it).
set_source_files_properties(src/round_metrics.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_link_libraries(${PROJECT_NAME}_core ${TOOLS_CORE_LIBRARIES} ${TOOLS_VISUAL_MAP_CORE} ${TOOLS_EKF_CORE}
  ${TOOLS_AUTOPILOT_CORE} ${OpenCV_LIBRARIES} ${YAML_CPP_LIBRARIES})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OUR_WARNINGS})

add_executable(motion_validation src/tools/motion_validation_main.cpp)
target_link_libraries(motion_validation ${PROJECT_NAME}_core)
target_compile_options(motion_validation PRIVATE ${OUR_WARNINGS})
# The simulator's shipped configuration, validated by default.
get_filename_component(ARDRONE_TOOLS_SUITE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
target_compile_definitions(motion_validation PRIVATE
  ARDRONE_TOOLS_SIM_CONFIG="${ARDRONE_TOOLS_SUITE_ROOT}/config/sim.yaml")

catkin_install_python(PROGRAMS scripts/localization_experiment scripts/map_accuracy scripts/round_errors
  scripts/run_supervisor scripts/validate_motion_model scripts/bag_player scripts/autonomy_bridge
  scripts/convert_autonomy_bag scripts/run_metrics scripts/bench_autonomy_bridge scripts/bench_offline
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
# make demo's results table and rviz screenshots (scripts/demo, test/test_rviz_screenshot.py).
catkin_install_python(PROGRAMS scripts/demo_report scripts/rviz_screenshot
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
# Dead reckoning of a flight with the EKF core on the simulator core, per-round consistency table.
add_executable(ekf_consistency src/tools/ekf_consistency_main.cpp)
target_link_libraries(ekf_consistency ${PROJECT_NAME}_core)
target_compile_options(ekf_consistency PRIVATE ${OUR_WARNINGS})
target_compile_definitions(ekf_consistency PRIVATE ARDRONE_TOOLS_CONFIG_DIR="${ARDRONE_TOOLS_SUITE_ROOT}/config")

# Fits the EKF's noise parameters from a bag (rosbag C++ API, no master) or a simulated hover.
add_executable(calibrate_ekf src/tools/calibrate_ekf_main.cpp)
target_link_libraries(calibrate_ekf ${PROJECT_NAME}_core ${catkin_LIBRARIES})
target_compile_options(calibrate_ekf PRIVATE ${OUR_WARNINGS})
target_compile_definitions(calibrate_ekf PRIVATE ARDRONE_TOOLS_CONFIG_DIR="${ARDRONE_TOOLS_SUITE_ROOT}/config")

# The offline processor: a bag through the EKF, extractor, maps and localizer cores, no ROS master (rosbag
# API and the nodes' message conversions; extraction in a worker pool ahead of the sequential estimator).
add_library(${PROJECT_NAME}_offline src/offline_metrics.cpp src/offline_processor.cpp)
target_link_libraries(${PROJECT_NAME}_offline ${PROJECT_NAME}_core ${catkin_LIBRARIES} ${OpenCV_LIBRARIES} ${YAML_CPP_LIBRARIES} pthread)
target_compile_options(${PROJECT_NAME}_offline PRIVATE ${OUR_WARNINGS})
add_dependencies(${PROJECT_NAME}_offline ${catkin_EXPORTED_TARGETS})
add_executable(offline_process src/tools/offline_process_main.cpp)
target_link_libraries(offline_process ${PROJECT_NAME}_offline)
target_compile_options(offline_process PRIVATE ${OUR_WARNINGS})
target_compile_definitions(offline_process PRIVATE ARDRONE_TOOLS_CONFIG_DIR="${ARDRONE_TOOLS_SUITE_ROOT}/config")

# What `make demo` runs, as one target (scripts/build --demo builds it; one make goal, so that both cores stay
# busy across packages: catkin_make's top-level Makefile builds several goals one after the other):
# sim.launch's nodes, the simulator's floor textures, the messages for the Python tools, offline_process.
add_custom_target(ardrone_demo)
add_dependencies(ardrone_demo ardrone_msgs_generate_messages ardrone_sim_worlds ardrone_sim_node ardrone_ekf_node
  autopilot_node feature_extractor visual_map_node localizer_node offline_process)

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_offline
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS calibrate_ekf ekf_consistency motion_validation offline_process RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  ardrone_add_gtest(${PROJECT_NAME}_test_motion_validation test/unit/motion_validation_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test_motion_validation ${PROJECT_NAME}_core)
  target_compile_definitions(${PROJECT_NAME}_test_motion_validation PRIVATE
    ARDRONE_TOOLS_SIM_CONFIG="${ARDRONE_TOOLS_SUITE_ROOT}/config/sim.yaml")

  # The EKF's consistency over ten rounds of dead reckoning and calibrate_ekf's fit, both on the
  # simulator core and the EKF core in-process.
  ardrone_add_gtest(${PROJECT_NAME}_test_ekf_calibration test/unit/ekf_calibration_test.cpp
    test/unit/ekf_consistency_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test_ekf_calibration ${PROJECT_NAME}_core pthread)
  target_compile_definitions(${PROJECT_NAME}_test_ekf_calibration PRIVATE
    ARDRONE_TOOLS_CONFIG_DIR="${ARDRONE_TOOLS_SUITE_ROOT}/config")

  # The offline processor on bags written by the test: bit-identical outputs, bad input refused.
  ardrone_add_gtest(${PROJECT_NAME}_test_offline_processor test/unit/offline_processor_test.cpp)
  target_link_libraries(${PROJECT_NAME}_test_offline_processor ${PROJECT_NAME}_offline)
  target_compile_definitions(${PROJECT_NAME}_test_offline_processor PRIVATE
    ARDRONE_TOOLS_CONFIG_DIR="${ARDRONE_TOOLS_SUITE_ROOT}/config"
    ARDRONE_TOOLS_SCRIPTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scripts" ARDRONE_TOOLS_PYTHON_DIR="${CMAKE_CURRENT_SOURCE_DIR}/src")

  # Python: the validation entry point and plots, the run supervisor (starts its own roslaunch
  # on a free port), and roslaunch's file check of the suite-level launch files (the
  # roslaunch_add_file_check macro only takes files inside a package; launch/ is not). They need
  # this workspace's devel space, which run_tests provides.
  foreach(py_test validate_motion_model supervisor launch_files map_accuracy autonomy_bridge bag_tools run_analysis saved_map)
    catkin_run_tests_target(pytest test_${py_test} pytest-test_${py_test}.xml
      COMMAND "/usr/bin/python3 -m pytest -q ${CMAKE_CURRENT_SOURCE_DIR}/test/python/test_${py_test}.py --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-test_${py_test}.xml"
      DEPENDENCIES motion_validation)
  endforeach()

  ardrone_check_core(${PROJECT_NAME}_core)

  # The maps on the simulator: one round, then the saved map directory is checked (needs the simulator,
  # the autopilot, the EKF and visual_map in the same build).
  find_package(rostest REQUIRED)
  add_rostest(test/ros/sim_mapping.test)
endif()
