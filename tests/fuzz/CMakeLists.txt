# libFuzzer targets (docs/RELIABILITY.md), built only with -DLPV_FUZZ=ON and clang
# (scripts/fuzz.sh configures that build in build-fuzz/).
foreach(target gltf config exr)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE lpv_core)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
