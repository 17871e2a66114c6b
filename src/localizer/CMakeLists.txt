cmake_minimum_required(VERSION 3.10)
project(localizer)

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

set(LOCALIZER_WARNINGS -Wall -Wextra -Werror)

# ROS-free core: translation RANSAC (eq. 13-17) and the Kabsch yaw correction.
add_library(${PROJECT_NAME}_core
  src/kabsch.cpp
  src/translation_ransac.cpp
)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${LOCALIZER_WARNINGS})

add_executable(bench_${PROJECT_NAME}_ransac bench/bench_localizer_ransac.cpp)
target_link_libraries(bench_${PROJECT_NAME}_ransac ${PROJECT_NAME}_core)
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
  catkin_add_gtest(test_${PROJECT_NAME}_core
    test/unit/kabsch_test.cpp
    test/unit/translation_ransac_test.cpp
  )
  target_link_libraries(test_${PROJECT_NAME}_core ${PROJECT_NAME}_core gtest_main)
  target_compile_options(test_${PROJECT_NAME}_core PRIVATE ${LOCALIZER_WARNINGS})
endif()
