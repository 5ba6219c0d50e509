# meshsmooth_render: draws meshes with OpenGL 3.3 core through libepoxy. Knows no smoothing.
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# Colour maps and display triangulation need no GL: a library of their own, so the editor's
# logic and its tests link them without a GL context.
set(render_cpu_sources ${CMAKE_CURRENT_SOURCE_DIR}/colormap.cpp
                       ${CMAKE_CURRENT_SOURCE_DIR}/triangulate.cpp
                       ${CMAKE_CURRENT_SOURCE_DIR}/vertex_clustering.cpp
                       ${CMAKE_CURRENT_SOURCE_DIR}/view_culling.cpp)
add_library(meshsmooth_render_cpu STATIC ${render_cpu_sources})
target_include_directories(meshsmooth_render_cpu PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(meshsmooth_render_cpu PUBLIC meshsmooth_core PRIVATE meshsmooth_warnings)

file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM render_sources ${render_cpu_sources})
add_library(meshsmooth_render STATIC ${render_sources})
target_include_directories(meshsmooth_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(meshsmooth_render PUBLIC meshsmooth_render_cpu meshsmooth_core glfw glm::glm PkgConfig::EPOXY
                                               PkgConfig::IMGUI
                                        PRIVATE meshsmooth_warnings)
