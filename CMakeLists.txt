cmake_minimum_required(VERSION 3.25)
project(lpv_renderer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # Debian's libimgui-dev, with its GLFW and Vulkan backends
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

include(cmake/Shaders.cmake)

# ---- shaders: shaders/<pass>.<stage>.glsl -> build/shaders/<pass>.<stage>.spv
file(GLOB LPV_SHADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
lpv_compile_shaders(lpv_shaders ${CMAKE_BINARY_DIR}/shaders ${LPV_SHADER_SOURCES})

# ---- sanitizers and fuzzing (docs/RELIABILITY.md; scripts/test_sanitized.sh, scripts/fuzz.sh)
option(LPV_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LPV_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang; implies LPV_SANITIZE)" OFF)
if(LPV_SANITIZE OR LPV_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LPV_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage feedback from the code under test
endif()

# ---- core library: everything in src/ except the executable's entry point
file(GLOB LPV_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*/*.cpp)
list(FILTER LPV_CORE_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
add_library(lpv_core STATIC ${LPV_CORE_SOURCES})
target_include_directories(lpv_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/shaders/shared)
target_compile_definitions(lpv_core PUBLIC
  LPV_SHADER_DIR="${CMAKE_BINARY_DIR}/shaders"
  LPV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
# Designated initialisers zero the members they omit, which is the point: no warning for that.
set(LPV_WARNINGS -Wall -Wextra -Wno-missing-field-initializers)
target_compile_options(lpv_core PRIVATE ${LPV_WARNINGS})
target_link_libraries(lpv_core PUBLIC Vulkan::Vulkan glm::glm TinyGLTF::TinyGLTF OpenEXR::OpenEXR nlohmann_json::nlohmann_json
  glfw PkgConfig::IMGUI)
add_dependencies(lpv_core lpv_shaders)

add_executable(lpv src/app/main.cpp)
target_compile_options(lpv PRIVATE ${LPV_WARNINGS})
target_link_libraries(lpv PRIVATE lpv_core)

if(LPV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

option(LPV_BUILD_TESTS "Build the test suite" ON)
if(LPV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
