cmake_minimum_required(VERSION 3.22)
project(adultsim VERSION 0.1.0 LANGUAGES CXX)

# Release unless asked otherwise: the simulator is only useful fast.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(PkgConfig REQUIRED)
# Debian ships Bullet twice; the float64 build defines BT_USE_DOUBLE_PRECISION for us.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Data files (robot descriptions, match files) are read from the source tree.
set(ADULTSIM_DATA_DIR ${CMAKE_SOURCE_DIR})

add_subdirectory(robots)
add_subdirectory(world)
# ADULTSIM_SKIP_LAYERS lets a developer build while another layer is mid-change.
set(ADULTSIM_SKIP_LAYERS "" CACHE STRING "Layers not to build (list)")
foreach(layer referee render agent)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${layer}/CMakeLists.txt AND NOT layer IN_LIST ADULTSIM_SKIP_LAYERS)
    add_subdirectory(${layer})
  endif()
endforeach()
add_subdirectory(matches)
add_subdirectory(bench)
# the vision evaluation renders frames and runs the robot's vision on them
if(TARGET render AND TARGET agent_vision)
  add_subdirectory(tools/vision_eval)
endif()
# gait tools need the robot software
if(TARGET agent AND EXISTS ${CMAKE_SOURCE_DIR}/tools/gait/CMakeLists.txt)
  add_subdirectory(tools/gait)
endif()
# localization logs are replayed through the robot's localization
if(TARGET agent_soccer)
  add_subdirectory(tools/localization_replay)
endif()
# the get-up viewer runs the robot software and renders side views
if(TARGET agent AND TARGET render_io AND EXISTS ${CMAKE_SOURCE_DIR}/tools/getup/CMakeLists.txt)
  add_subdirectory(tools/getup)
endif()

option(ADULTSIM_BUILD_TESTS "Build the tests" ON)
if(ADULTSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
