# meshsmooth_bench: Google Benchmark timings of the smoothing cycles (scripts/bench runs it and
# writes docs/performance.md). Built with -DMESHSMOOTH_BENCH=ON (make bench).
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/bench_studio.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/bench_python.cpp)
add_executable(meshsmooth_bench ${bench_sources})
target_link_libraries(meshsmooth_bench PRIVATE meshsmooth_core meshsmooth_generate benchmark::benchmark
                                               meshsmooth_warnings)
if(TARGET meshsmooth_cuda)
  target_compile_definitions(meshsmooth_bench PRIVATE MESHSMOOTH_HAVE_CUDA=1)
endif()
set_target_properties(meshsmooth_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                  ${PROJECT_BINARY_DIR}/bin)

# meshsmooth_bench_studio: the editor's frame and cycle times in a real window (scripts/bench-studio
# runs it under xvfb-run). Only with the editor; it compiles the editor's panels in.
if(TARGET meshsmooth-studio)
  add_executable(meshsmooth_bench_studio
                 ${CMAKE_CURRENT_SOURCE_DIR}/bench_studio.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench_meshes.cpp
                 ${PROJECT_SOURCE_DIR}/app/studio/panels.cpp
                 ${PROJECT_SOURCE_DIR}/app/studio/panels_quality.cpp)
  target_link_libraries(meshsmooth_bench_studio PRIVATE meshsmooth_studio_logic meshsmooth_render
                                                        meshsmooth_generate meshsmooth_core benchmark::benchmark
                                                        meshsmooth_warnings)
  set_target_properties(meshsmooth_bench_studio PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                           ${PROJECT_BINARY_DIR}/bin)
endif()

# meshsmooth_bench_python: meshsmooth.smooth() against the C++ call, on the Table 4 size mesh
# (scripts/bench runs it). Only with the Python module; an embedded interpreter imports it from
# build/python. It links the shared library the module uses, and the generators for the mesh.
if(TARGET meshsmooth_python)
  find_package(Python3 COMPONENTS Interpreter Development.Embed REQUIRED)
  find_package(pybind11 CONFIG REQUIRED)
  add_executable(meshsmooth_bench_python ${CMAKE_CURRENT_SOURCE_DIR}/bench_python.cpp
                                         ${CMAKE_CURRENT_SOURCE_DIR}/bench_meshes.cpp)
  target_link_libraries(meshsmooth_bench_python PRIVATE meshsmooth_shared meshsmooth_generate
                                                        pybind11::embed benchmark::benchmark
                                                        meshsmooth_warnings)
  target_compile_definitions(meshsmooth_bench_python PRIVATE
                             MESHSMOOTH_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
  add_dependencies(meshsmooth_bench_python meshsmooth_python)
  set_target_properties(meshsmooth_bench_python PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                           ${PROJECT_BINARY_DIR}/bin)
endif()
