# The Python module `meshsmooth`: python/meshsmooth/ (the documented API, meshio interop) over
# _meshsmooth (pybind11, python/src/module.cpp), which links libmeshsmooth. Built into
# build/python/meshsmooth/, where the tests import it (PYTHONPATH=build/python); installed into
# MESHSMOOTH_PYTHON_INSTALL_DIR under the prefix.
#
# Debian's python3-numpy, python3-meshio and python3-pytest are for /usr/bin/python3: prefer it
# to another python3 earlier on PATH (a pyenv shim), unless one is given.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "meshsmooth: no Python module (needs python3-dev and pybind11-dev: scripts/setup)")
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)

set(package_dir ${PROJECT_BINARY_DIR}/python/meshsmooth)
# The report and statistics are the CLI's own JSON (app/cli/json_report.cpp), compiled in here:
# the same schema by construction, and no second copy of the static core in the module.
pybind11_add_module(meshsmooth_python MODULE NO_EXTRAS src/module.cpp
                    ${PROJECT_SOURCE_DIR}/app/cli/json_report.cpp)
target_link_libraries(meshsmooth_python PRIVATE meshsmooth_shared nlohmann_json::nlohmann_json
                                                meshsmooth_warnings)
set(MESHSMOOTH_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "Where, under the install prefix, the meshsmooth package goes")
# Installed, the module finds libmeshsmooth relative to itself, wherever the prefix is.
file(RELATIVE_PATH module_to_lib ${CMAKE_INSTALL_PREFIX}/${MESHSMOOTH_PYTHON_INSTALL_DIR}/meshsmooth
     ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(meshsmooth_python PROPERTIES
  OUTPUT_NAME _meshsmooth LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  INSTALL_RPATH "$ORIGIN/${module_to_lib}")

set(python_sources meshsmooth/__init__.py)
foreach(source ${python_sources})
  configure_file(${source} ${PROJECT_BINARY_DIR}/python/${source} COPYONLY)
endforeach()
install(TARGETS meshsmooth_python LIBRARY DESTINATION ${MESHSMOOTH_PYTHON_INSTALL_DIR}/meshsmooth)
install(FILES ${python_sources} DESTINATION ${MESHSMOOTH_PYTHON_INSTALL_DIR}/meshsmooth)
# The interpreter the tests run the module with (tests/python, tests/install).
set(MESHSMOOTH_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")
