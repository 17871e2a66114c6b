cmake_minimum_required(VERSION 3.10)
project(ardrone_protocol)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(ARDRONE_PROTOCOL_WARNINGS -Wall -Wextra -Werror)

find_package(catkin REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CFG_EXTRAS ${PROJECT_NAME}-extras.cmake
)

# ROS-free protocol library, shared by the driver and the emulator: no catkin include directories,
# and a configure-time check that none of its files includes a ROS or message header.
set(ARDRONE_PROTOCOL_SOURCES
  src/ardrone1_camera.cpp
  src/at_commands.cpp
  src/config_keys.cpp
  src/navdata.cpp
  src/net.cpp
  src/pave.cpp
  src/uvlc_codec.cpp
  src/uvlc_video_server.cpp
)
set(ARDRONE_PROTOCOL_HEADERS
  include/${PROJECT_NAME}/ardrone1_camera.h
  include/${PROJECT_NAME}/at_commands.h
  include/${PROJECT_NAME}/config_keys.h
  include/${PROJECT_NAME}/little_endian.h
  include/${PROJECT_NAME}/navdata.h
  include/${PROJECT_NAME}/net.h
  include/${PROJECT_NAME}/pave.h
  include/${PROJECT_NAME}/uvlc_codec.h
  include/${PROJECT_NAME}/uvlc_video_server.h
)
foreach(f ${ARDRONE_PROTOCOL_SOURCES} ${ARDRONE_PROTOCOL_HEADERS})
  file(STRINGS ${f} ros_includes REGEX "#include [<\"](ros/|tf2|[a-z_]+_msgs/)")
  if(ros_includes)
    message(FATAL_ERROR "${f} is part of the ROS-free protocol core but includes: ${ros_includes}")
  endif()
endforeach()
add_library(${PROJECT_NAME}_core ${ARDRONE_PROTOCOL_SOURCES})
target_include_directories(${PROJECT_NAME}_core PUBLIC include)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${ARDRONE_PROTOCOL_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  set(ARDRONE_PROTOCOL_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  foreach(unit ardrone1_camera at_commands config_keys navdata)
    catkin_add_gtest(protocol_${unit}_test test/unit/${unit}_test.cpp)
    target_link_libraries(protocol_${unit}_test ${PROJECT_NAME}_core gtest_main)
    target_compile_options(protocol_${unit}_test PRIVATE ${ARDRONE_PROTOCOL_WARNINGS})
    target_compile_definitions(protocol_${unit}_test PRIVATE ARDRONE_PROTOCOL_TEST_DATA="${ARDRONE_PROTOCOL_TEST_DATA}")
  endforeach()
endif()
