find_package(GTest REQUIRED)
include(GoogleTest)
# The tests mirror the source folders: tests/<folder>/test_*.cpp.
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
file(GLOB studio_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studio/test_*.cpp)
if(studio_test_sources)
  list(REMOVE_ITEM test_sources ${studio_test_sources})
endif()
add_executable(meshsmooth_tests ${test_sources})
target_link_libraries(meshsmooth_tests PRIVATE meshsmooth_core meshsmooth_generate meshsmooth_cli_support GTest::gtest
                                               GTest::gtest_main meshsmooth_warnings)
target_compile_definitions(meshsmooth_tests PRIVATE
  MESHSMOOTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MESHSMOOTH_CLI="$<TARGET_FILE:meshsmooth>")
add_dependencies(meshsmooth_tests meshsmooth)
# The tests that take about 2 s or more in Release on one core carry the label `slow`, so that
# `ctest -LE slow` (and make check, under the sanitizers) runs the rest in seconds.
set(slow_tests
    CliVtuEncoding.SmoothAndConvertKeepTheInputsDataFormatAndCompression
    FinishPass.CurvedQuadMinimumAtLeastGetme
    FinishPass.FinishAndPolishNeverLowerMinimumNorInvalidate
    GetmeFaithfulness.GearPlate
    IoObjChunks.RandomFilesGiveTheSameMeshInAnyNumberOfChunks
    SmootherDevice.TangledCyclesRunOnTheCpuThenTheDevice
    SmootherSso.FixedBoundaryAndPinnedNodesAreBitIdentical
    SmootherSso.GuardNeverMakesAValidMeshInvalid
    SmootherSso.SlideKeepsBoundaryOnOriginalPolylineAndCornersFixed
    SsoBlocks.CycleBitIdenticalToPlainCycle
    SurfaceDefault.NoFlipErrorWithinToleranceMinNeverFalls
    SurfaceDefault.SliverSphereMinimumExceeds09
    SurfaceDefault.TheMinimumRisesOnEverySurfaceWithFreeNodes
    SurfaceSso.PinnedNodesAreBitIdenticalAndNoElementFlips
    Threads.MixedMeshSameBytesFor124Threads
    Threads.TriangleMeshSameBytesFor124Threads)
list(JOIN slow_tests ":" slow_filter)
if(CMAKE_VERSION VERSION_LESS 3.22)  # no TEST_FILTER yet: every test found, none labelled
  gtest_discover_tests(meshsmooth_tests DISCOVERY_TIMEOUT 60)
else()
  # Two discoveries of one executable: all tests but the slow ones, then the slow ones, labelled.
  gtest_discover_tests(meshsmooth_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-${slow_filter}")
  gtest_discover_tests(meshsmooth_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${slow_filter}"
                       PROPERTIES LABELS slow)
endif()

# The editor's GL-free logic (document, commands, script parser, colour maps, triangulation).
if(TARGET meshsmooth_studio_logic AND studio_test_sources)
  add_executable(studio_logic_tests ${studio_test_sources})
  target_link_libraries(studio_logic_tests PRIVATE meshsmooth_studio_logic meshsmooth_generate GTest::gtest
                                                   GTest::gtest_main meshsmooth_warnings)
  target_compile_definitions(studio_logic_tests PRIVATE
    MESHSMOOTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(studio_logic_tests DISCOVERY_TIMEOUT 60)
endif()

# Shell-level tests of the tools (exit codes, files written): tests/cli/*.sh, tests/studio/*.sh
file(GLOB shell_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
if(TARGET meshsmooth-studio)  # the editor's scripted runs need the editor
  file(GLOB studio_shell_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.sh)
  list(APPEND shell_tests ${studio_shell_tests})
endif()
foreach(t ${shell_tests})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME sh_${name} COMMAND bash ${t} ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
  # Whole runs of the tools: 2 to 45 s each in Release (sh_assets_reproducible 0.6 s, but 16 s
  # under the sanitizers); make check builds no editor for the studio ones.
  set_tests_properties(sh_${name} PROPERTIES LABELS slow)
endforeach()

# The library as installed (CMake package, pkg-config, Python) and the Python module.
add_subdirectory(install)
add_subdirectory(python)

# The source files as clang-format 14 lays them out (scripts/format --check lists those that differ).
# ctest lists it as disabled until MESHSMOOTH_FORMAT_CHECK is on.
add_test(NAME format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/format --check)
if(NOT MESHSMOOTH_FORMAT_CHECK)
  set_tests_properties(format PROPERTIES DISABLED TRUE)
endif()
