# The installed package used from another project: tests/install/install_consume.sh.
set(python_for_test "")
if(TARGET meshsmooth_python)
  set(python_for_test ${MESHSMOOTH_PYTHON_EXECUTABLE})
endif()
add_test(NAME install_consume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consume.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} "${python_for_test}")
set_tests_properties(install_consume PROPERTIES LABELS slow)
add_test(NAME subproject COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/subproject.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(subproject PROPERTIES LABELS slow)
