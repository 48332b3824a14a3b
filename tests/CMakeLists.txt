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
# Tests that run the GPU share one device: run them one at a time (lavapipe uses all cores).
gtest_discover_tests(lpv_tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)
