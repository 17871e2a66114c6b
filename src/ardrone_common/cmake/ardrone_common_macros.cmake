# Functions and macros of the suite's CMake extras (included by ardrone_common-extras.cmake and by this
# package's own CMakeLists.txt). ARDRONE_CHECK_CORE_SCRIPT must name scripts/check_core_isolation.

# The suite's compile settings: C++17, and the warning flags for our own targets (ARDRONE_WARNINGS).
macro(ardrone_compile_settings)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(ARDRONE_WARNINGS -Wall -Wextra -Werror)
endmacro()

# A gtest with the one main of the suite (gtest's own gtest_main) and the warning flags:
#   ardrone_add_gtest(<target> <sources>... [other catkin_add_gtest arguments])
function(ardrone_add_gtest target)
  catkin_add_gtest(${target} ${ARGN})
  if(TARGET ${target})
    target_link_libraries(${target} gtest_main)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  endif()
endfunction()

# Registers the test <pkg>/core_isolation_<target> (run by `catkin_make run_tests`): it fails if the ROS-free
# library <target> links a ROS library (in its shared-object dependencies or in its CMake link libraries), or if its sources or the package's public headers (include/<pkg>/, minus
# include/<pkg>/ros/) include a ROS, message or ros/-glue header.
function(ardrone_check_core target)
  if(NOT CATKIN_ENABLE_TESTING)
    return()
  endif()
  get_target_property(_sources ${target} SOURCES)
  get_target_property(_dir ${target} SOURCE_DIR)
  set(_files "")
  foreach(_s ${_sources})
    if(IS_ABSOLUTE ${_s})
      list(APPEND _files ${_s})
    else()
      list(APPEND _files ${_dir}/${_s})
    endif()
  endforeach()
  set(_xml core_isolation-${target}.xml)
  string(REPLACE ";" " " _files "${_files}")
  catkin_run_tests_target(core_isolation ${target} ${_xml}
    COMMAND "/usr/bin/python3 ${ARDRONE_CHECK_CORE_SCRIPT} --name ${target} --library $<TARGET_FILE:${target}> --link-libraries $<JOIN:$<TARGET_PROPERTY:${target},LINK_LIBRARIES>,,> --include-dir ${_dir}/include/${PROJECT_NAME} --exclude ${_dir}/include/${PROJECT_NAME}/ros --junit ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/${_xml} ${_files}"
    DEPENDENCIES ${target})
endfunction()
