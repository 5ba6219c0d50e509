# The Python module's tests (pytest): tests/python/test_*.py, against build/python.
if(TARGET meshsmooth_python)
  add_test(NAME python_module
           COMMAND ${MESHSMOOTH_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_module PROPERTIES
    LABELS slow
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MESHSMOOTH_CLI=$<TARGET_FILE:meshsmooth>;MESHSMOOTH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
