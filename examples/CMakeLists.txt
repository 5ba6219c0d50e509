# The examples as a project of their own, built against an installed meshsmooth:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/usr/local && cmake --build build-examples
cmake_minimum_required(VERSION 3.20)
project(meshsmooth_examples LANGUAGES CXX)
find_package(meshsmooth 0.1 REQUIRED)
foreach(example smooth_file from_arrays)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE meshsmooth::core)
endforeach()
