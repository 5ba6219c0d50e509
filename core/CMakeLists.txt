# meshsmooth_core: the engine. No GL, window or GUI dependency.
# One folder per concern (CONTRIBUTING.md); headers under detail/ are internal.
set(core_folders mesh quality io planar baselines passes surface smoother volume detail)
set(core_sources)
foreach(folder ${core_folders})
  file(GLOB_RECURSE folder_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  list(APPEND core_sources ${folder_sources})
endforeach()
add_library(meshsmooth_core STATIC ${core_sources})
target_include_directories(meshsmooth_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(meshsmooth_core PRIVATE meshsmooth_warnings)
find_package(OpenMP)
if(OpenMP_CXX_FOUND)
  target_link_libraries(meshsmooth_core PUBLIC OpenMP::OpenMP_CXX)
endif()
# No fused multiply-add contraction (-march=native would allow it): the CUDA backend matches the
# CPU bit for bit only if neither side contracts (device code: -fmad=false).
target_compile_options(meshsmooth_core PUBLIC $<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)
# sqrt never sets errno here, so the compiler may use the vector square root in the lane
# kernels (core/planar/detail/triangle_lanes.cpp); results are the same correctly rounded values.
target_compile_options(meshsmooth_core PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno>)
# The lane kernels compute every branch of a select in every lane; with trapping math GCC may not
# evaluate an operation the scalar code would skip, so it would keep the branches and not
# vectorise below AVX-512. The values are the same IEEE results (tests/planar/test_triangle_lanes.cpp).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/planar/detail/triangle_lanes.cpp
                            PROPERTIES
                            COMPILE_OPTIONS -fno-trapping-math)
# zlib for compressed VTU data (core/io/vtu.cpp); without it such files are refused by name.
find_package(ZLIB)
if(ZLIB_FOUND)
  target_link_libraries(meshsmooth_core PRIVATE ZLIB::ZLIB)
  target_compile_definitions(meshsmooth_core PRIVATE MESHSMOOTH_HAVE_ZLIB)
endif()
if(CMAKE_CUDA_COMPILER)
  add_subdirectory(cuda)
endif()
if(MESHSMOOTH_USE_OFFLINE)
  # tinyobjloader (core/io/obj.cpp, header-only) from third_party/offline.
  target_include_directories(meshsmooth_core SYSTEM PRIVATE ${MESHSMOOTH_OFFLINE_DIR}/include)
endif()
