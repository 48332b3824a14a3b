find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB LPV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(lpv_tests ${LPV_TEST_SOURCES})
target_compile_options(lpv_tests PRIVATE ${LPV_WARNINGS})
target_compile_definitions(lpv_tests PRIVATE
  LPV_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LPV_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes"
  LPV_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(lpv_tests PRIVATE lpv_core GTest::gtest GTest::gtest_main)
add_dependencies(lpv_tests lpv)  # the CLI tests run the real build/lpv
# Tests that run the GPU share one device: run them one at a time (lavapipe uses all cores).
gtest_discover_tests(lpv_tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)

# The Python accuracy toolkit's tests (scripts/lpvlab) run under ctest too, in the venv that
# scripts/setup_python.sh creates (scripts/test.sh always creates it before configuring).
set(LPV_VENV_PYTHON ${CMAKE_SOURCE_DIR}/.venv/bin/python)
if(EXISTS ${LPV_VENV_PYTHON})
  add_test(NAME python_toolkit
           COMMAND ${LPV_VENV_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(python_toolkit PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/scripts" RUN_SERIAL TRUE)
else()
  message(WARNING "no ${LPV_VENV_PYTHON}: run scripts/setup_python.sh to include the Python tests")
endif()
