cmake_minimum_required(VERSION 3.10)
project(ardrone_ekf)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  DEPENDS EIGEN3 YAML_CPP
)

include_directories(include)
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS})

set(EKF_WARNINGS -Wall -Wextra -Werror)

# ROS-free core: parameters, state, measurement models, history (Eigen and yaml-cpp only).
add_library(${PROJECT_NAME}_core
  src/config_yaml.cpp
  src/ekf.cpp
  src/estimator.cpp
  src/params.cpp
  src/state.cpp
)
target_link_libraries(${PROJECT_NAME}_core yaml-cpp)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${EKF_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  set(EKF_SYNTHETIC test/common/synthetic.cpp)
  catkin_add_gtest(test_ekf_models test/unit/ekf_models_test.cpp)
  target_link_libraries(test_ekf_models ${PROJECT_NAME}_core)
  target_compile_options(test_ekf_models PRIVATE ${EKF_WARNINGS})

  catkin_add_gtest(test_ekf_estimator test/unit/estimator_test.cpp ${EKF_SYNTHETIC})
  target_link_libraries(test_ekf_estimator ${PROJECT_NAME}_core)
  target_compile_options(test_ekf_estimator PRIVATE ${EKF_WARNINGS})

  catkin_add_gtest(test_ekf_trajectory test/unit/trajectory_test.cpp ${EKF_SYNTHETIC})
  target_link_libraries(test_ekf_trajectory ${PROJECT_NAME}_core)
  target_compile_options(test_ekf_trajectory PRIVATE ${EKF_WARNINGS})

  catkin_add_gtest(test_ekf_config test/unit/config_test.cpp)
  target_link_libraries(test_ekf_config ${PROJECT_NAME}_core)
  target_compile_options(test_ekf_config PRIVATE ${EKF_WARNINGS})
  target_compile_definitions(test_ekf_config PRIVATE
    EKF_CONFIG_YAML="${CMAKE_CURRENT_SOURCE_DIR}/../../config/ekf.yaml")
endif()
