cmake_minimum_required(VERSION 3.10)
project(localizer)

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

set(LOCALIZER_WARNINGS ${ARDRONE_WARNINGS})

# ROS-free core: translation RANSAC (eq. 13-17) and the Kabsch yaw correction.
add_library(${PROJECT_NAME}_core
  src/kabsch.cpp
  src/translation_ransac.cpp
)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${LOCALIZER_WARNINGS})

add_executable(bench_${PROJECT_NAME}_ransac bench/bench_localizer_ransac.cpp)
target_link_libraries(bench_${PROJECT_NAME}_ransac ${PROJECT_NAME}_core ${ardrone_common_CORE_LIBRARIES})
target_compile_options(bench_${PROJECT_NAME}_ransac PRIVATE ${LOCALIZER_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS bench_${PROJECT_NAME}_ransac
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  ardrone_add_gtest(${PROJECT_NAME}_test_core
    test/unit/kabsch_test.cpp
    test/unit/translation_ransac_test.cpp
  )
  target_link_libraries(${PROJECT_NAME}_test_core ${PROJECT_NAME}_core)

  ardrone_check_core(${PROJECT_NAME}_core)
endif()
