cmake_minimum_required(VERSION 3.10)
project(localizer)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(catkin REQUIRED COMPONENTS visual_map)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d flann)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS visual_map
  DEPENDS EIGEN3 OpenCV
)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

set(LOCALIZER_WARNINGS -Wall -Wextra -Werror)

# ROS-free core: the localizer's feature-map copy and window query, brute-force matching
# (eq. 11-12), translation RANSAC (eq. 13-17), Kabsch yaw, rigid refit, relocalization index.
add_library(${PROJECT_NAME}_core
  src/descriptor_matching.cpp
  src/feature_map.cpp
  src/frame_localizer.cpp
  src/kabsch.cpp
  src/rigid_fit.cpp
  src/translation_ransac.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${catkin_LIBRARIES} ${OpenCV_LIBRARIES})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${LOCALIZER_WARNINGS})

# Synthetic floors, rendered frames and maps with real SIFT/ORB features, shared by the gtests
# and the benchmark (not installed).
add_library(${PROJECT_NAME}_synthetic STATIC test/common/synthetic_floor.cpp)
target_link_libraries(${PROJECT_NAME}_synthetic ${PROJECT_NAME}_core ${OpenCV_LIBRARIES})
target_compile_options(${PROJECT_NAME}_synthetic PRIVATE ${LOCALIZER_WARNINGS})

add_executable(bench_${PROJECT_NAME} bench/bench_localizer.cpp)
target_include_directories(bench_${PROJECT_NAME} PRIVATE test/common)
target_link_libraries(bench_${PROJECT_NAME} ${PROJECT_NAME}_synthetic ${PROJECT_NAME}_core)
target_compile_options(bench_${PROJECT_NAME} PRIVATE ${LOCALIZER_WARNINGS})

add_executable(bench_${PROJECT_NAME}_ransac bench/bench_localizer_ransac.cpp)
target_link_libraries(bench_${PROJECT_NAME}_ransac ${PROJECT_NAME}_core)
target_compile_options(bench_${PROJECT_NAME}_ransac PRIVATE ${LOCALIZER_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS bench_${PROJECT_NAME} bench_${PROJECT_NAME}_ransac
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_${PROJECT_NAME}_core
    test/unit/feature_map_test.cpp
    test/unit/kabsch_test.cpp
    test/unit/localization_test.cpp
    test/unit/translation_ransac_test.cpp
  )
  target_include_directories(test_${PROJECT_NAME}_core PRIVATE test/common)
  target_link_libraries(test_${PROJECT_NAME}_core ${PROJECT_NAME}_synthetic ${PROJECT_NAME}_core gtest_main)
  target_compile_options(test_${PROJECT_NAME}_core PRIVATE ${LOCALIZER_WARNINGS})
endif()
