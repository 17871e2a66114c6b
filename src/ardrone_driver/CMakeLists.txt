cmake_minimum_required(VERSION 3.10)
project(ardrone_driver)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(ARDRONE_DRIVER_WARNINGS -Wall -Wextra -Werror)

find_package(catkin REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavutil libswscale)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
)

# ROS-free protocol library: no catkin include directories on purpose.
add_library(${PROJECT_NAME}_core
  src/at_commands.cpp
  src/navdata.cpp
  src/pave.cpp
  src/video_decoder.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)
target_link_libraries(${PROJECT_NAME}_core PRIVATE PkgConfig::LIBAV)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${ARDRONE_DRIVER_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  set(ARDRONE_DRIVER_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/test/data")

  catkin_add_gtest(at_commands_test test/unit/at_commands_test.cpp)
  target_link_libraries(at_commands_test ${PROJECT_NAME}_core gtest_main)
  target_compile_options(at_commands_test PRIVATE ${ARDRONE_DRIVER_WARNINGS})

  catkin_add_gtest(navdata_test test/unit/navdata_test.cpp)
  target_link_libraries(navdata_test ${PROJECT_NAME}_core gtest_main)
  target_compile_options(navdata_test PRIVATE ${ARDRONE_DRIVER_WARNINGS})
  target_compile_definitions(navdata_test PRIVATE ARDRONE_DRIVER_TEST_DATA="${ARDRONE_DRIVER_TEST_DATA}")

  catkin_add_gtest(pave_video_test test/unit/pave_video_test.cpp)
  target_link_libraries(pave_video_test ${PROJECT_NAME}_core PkgConfig::LIBAV gtest_main)
  target_compile_options(pave_video_test PRIVATE ${ARDRONE_DRIVER_WARNINGS})
  target_compile_definitions(pave_video_test PRIVATE ARDRONE_DRIVER_TEST_DATA="${ARDRONE_DRIVER_TEST_DATA}")
endif()
