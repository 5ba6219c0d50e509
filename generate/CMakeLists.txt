# meshsmooth_generate: the test-mesh generators (jittered grids, plates, mixed and surface meshes).
# A library of its own: the product links it only where it generates (`meshsmooth generate`, the
# tests, the benchmarks); the engine and the editor do not.
file(GLOB generate_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(meshsmooth_generate STATIC ${generate_sources})
target_link_libraries(meshsmooth_generate PUBLIC meshsmooth_core PRIVATE meshsmooth_warnings)
