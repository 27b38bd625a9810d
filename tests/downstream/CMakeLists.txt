# A project outside discoverage that uses its installed CMake package (see check.sh).
cmake_minimum_required(VERSION 3.25)
project(discoverage_downstream LANGUAGES CXX)

find_package(discoverage 0.1 CONFIG REQUIRED)
foreach(layer core explore control sim study maps io render)
  if(NOT TARGET discoverage::${layer})
    message(FATAL_ERROR "discoverage::${layer} is not defined by the installed package")
  endif()
endforeach()

add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE discoverage::io discoverage::render discoverage::sim)
