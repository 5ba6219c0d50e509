# The installable library: libmeshsmooth.so, the public headers under include/meshsmooth/, the
# CMake package meshsmoothConfig.cmake (imported target meshsmooth::core) and meshsmooth.pc.
#
# libmeshsmooth is a shared library holding the whole static core (and the CUDA backend when it is
# built), so that everything the core links privately stays inside it: a consumer links one
# library, needs no -lcudart, no -fopenmp, and inherits none of the core's own compile options
# (-ffp-contract=off, the warnings). The in-tree tools keep linking the static core.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Position-independent code so the static core can go into the shared library; without semantic
# interposition GCC still inlines and clones the core's own functions as it does without -fPIC.
set_target_properties(meshsmooth_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(meshsmooth_core PRIVATE
                       $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU>>:-fno-semantic-interposition>)
if(TARGET meshsmooth_cuda)
  set_target_properties(meshsmooth_cuda PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

add_library(meshsmooth_shared SHARED ${PROJECT_SOURCE_DIR}/include/meshsmooth/meshsmooth.cpp)
add_library(meshsmooth::core ALIAS meshsmooth_shared)
set_target_properties(meshsmooth_shared PROPERTIES
  OUTPUT_NAME meshsmooth EXPORT_NAME core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
target_compile_definitions(meshsmooth_shared PRIVATE MESHSMOOTH_VERSION="${PROJECT_VERSION}")
# Every object of the core, not only those the one source here needs. (Not
# $<LINK_LIBRARY:WHOLE_ARCHIVE>: the CUDA backend links the core again, which that refuses.)
target_link_libraries(meshsmooth_shared PRIVATE -Wl,--whole-archive meshsmooth_core
                                                -Wl,--no-whole-archive meshsmooth_warnings)
target_include_directories(meshsmooth_shared PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/meshsmooth>)
target_compile_features(meshsmooth_shared PUBLIC cxx_std_17)
# The headers use no OpenMP or CUDA: a consumer compiles them with a plain C++17 compiler.
install(TARGETS meshsmooth_shared EXPORT meshsmoothTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# Public headers: every core header but the internal ones (detail/: kernels, scratch, lanes,
# formats; cuda/: the device backend), keeping their paths, so that their own includes
# ("core/mesh/mesh.h") resolve under include/meshsmooth/; and the one header that includes them.
file(GLOB_RECURSE meshsmooth_public_headers RELATIVE ${PROJECT_SOURCE_DIR}
     CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.h)
list(FILTER meshsmooth_public_headers EXCLUDE REGEX "(^|/)(detail|cuda)/")
foreach(header ${meshsmooth_public_headers})
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshsmooth/${folder})
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/include/meshsmooth/meshsmooth.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshsmooth)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/meshsmooth)

set(meshsmooth_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/meshsmooth)
install(EXPORT meshsmoothTargets NAMESPACE meshsmooth:: DESTINATION ${meshsmooth_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/meshsmoothConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/meshsmoothConfig.cmake
                              INSTALL_DESTINATION ${meshsmooth_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/meshsmoothConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/meshsmoothConfig.cmake
              ${PROJECT_BINARY_DIR}/meshsmoothConfigVersion.cmake
        DESTINATION ${meshsmooth_cmake_dir})

# pkg-config: every path relative to the file's own folder, so the package works wherever it is
# installed (cmake --install --prefix, a moved prefix).
file(RELATIVE_PATH meshsmooth_pc_prefix ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig
     ${CMAKE_INSTALL_PREFIX})
file(RELATIVE_PATH meshsmooth_pc_libdir ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_LIBDIR})
file(RELATIVE_PATH meshsmooth_pc_includedir ${CMAKE_INSTALL_PREFIX}
     ${CMAKE_INSTALL_FULL_INCLUDEDIR})
configure_file(${PROJECT_SOURCE_DIR}/cmake/meshsmooth.pc.in ${PROJECT_BINARY_DIR}/meshsmooth.pc
               @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/meshsmooth.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The command-line tool beside the library.
if(TARGET meshsmooth)
  install(TARGETS meshsmooth RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
