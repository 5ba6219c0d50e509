cmake_minimum_required(VERSION 3.20)
project(meshsmooth VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Built inside another project (add_subdirectory, FetchContent), the engine brings no tests and
# no -Werror: a newer compiler's warning must not break someone else's build.
string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" MESHSMOOTH_TOP_LEVEL)
option(MESHSMOOTH_BUILD_CLI "Build the command-line tool meshsmooth" ON)
option(MESHSMOOTH_BUILD_STUDIO "Build the editor (needs GLFW, Dear ImGui, GLM, libepoxy)" ON)
option(MESHSMOOTH_BUILD_TESTS "Build the tests (they need the command-line tool)"
       ${MESHSMOOTH_TOP_LEVEL})
option(MESHSMOOTH_BUILD_PYTHON "Build the Python module (needs pybind11, NumPy)" ON)
option(MESHSMOOTH_BENCH "Build the benchmarks" OFF)
option(MESHSMOOTH_WERROR "Treat warnings as errors" ${MESHSMOOTH_TOP_LEVEL})
if(MESHSMOOTH_BUILD_TESTS AND NOT MESHSMOOTH_BUILD_CLI)
  message(FATAL_ERROR "MESHSMOOTH_BUILD_TESTS needs MESHSMOOTH_BUILD_CLI (the tests run the tool)")
endif()
# Off until the one reformat commit is in (.git-blame-ignore-revs); then on, so CI keeps the format.
option(MESHSMOOTH_FORMAT_CHECK "Run the ctest test 'format' (scripts/format --check)" ON)
# AddressSanitizer and UBSan on every C++ target, any undefined behaviour fatal (make check).
option(MESHSMOOTH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(MESHSMOOTH_CUDA "Build the CUDA backend (core/cuda) when nvcc is found" ON)
option(MESHSMOOTH_OFFLINE_DEPS
       "Use only the header-only packages in third_party/offline (scripts/prepare-offline)" OFF)

# CUDA when a working nvcc is found (PATH, CUDACXX, or the default /usr/local/cuda); without one
# everything else builds as before. sm_90 code plus compute_90 PTX for later GPUs.
if(MESHSMOOTH_CUDA)
  include(CheckLanguage)
  if(NOT DEFINED CMAKE_CUDA_COMPILER AND NOT DEFINED ENV{CUDACXX}
     AND EXISTS /usr/local/cuda/bin/nvcc)
    set(ENV{CUDACXX} /usr/local/cuda/bin/nvcc)
  endif()
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90-real 90-virtual)
    endif()
    enable_language(CUDA)
  endif()
endif()

# CLI11, nlohmann_json and GoogleTest from third_party/offline where the system packages are
# absent (the GPU machine has none) or when MESHSMOOTH_OFFLINE_DEPS is on.
include(${PROJECT_SOURCE_DIR}/third_party/offline/offline.cmake)

if(MESHSMOOTH_SANITIZE)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fsanitize=address,undefined>
                      $<$<COMPILE_LANGUAGE:CXX>:-fno-sanitize-recover=undefined>
                      $<$<COMPILE_LANGUAGE:CXX>:-fno-omit-frame-pointer>)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 with the sanitizers' instrumentation at -O1 reports uninitialised values inside
  # libstdc++'s <regex> that are not there; the Release build keeps the warning.
  add_compile_options($<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU>>:-Wno-maybe-uninitialized>)
endif()

# Warnings on for the project's own code, through one interface target.
add_library(meshsmooth_warnings INTERFACE)
target_compile_options(meshsmooth_warnings INTERFACE -Wall -Wextra)
if(MESHSMOOTH_WERROR)
  target_compile_options(meshsmooth_warnings INTERFACE -Werror)
endif()

enable_testing()

add_subdirectory(core)
add_subdirectory(generate)
if(MESHSMOOTH_BUILD_STUDIO)
  add_subdirectory(render)
endif()
add_subdirectory(app)
# libmeshsmooth, its headers, the CMake package and pkg-config file (make install).
include(${PROJECT_SOURCE_DIR}/cmake/package.cmake)
if(MESHSMOOTH_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(MESHSMOOTH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MESHSMOOTH_BENCH)
  add_subdirectory(bench)
endif()
