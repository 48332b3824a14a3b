# Compiles GLSL to SPIR-V at build time with glslangValidator. SPIR-V 1.5 (the vulkan1.2 target):
# glslang's vulkan1.3 target emits LocalSizeId, which needs the maintenance4 feature. The stage comes from the file
# name (<name>.<stage>.glsl); a depfile makes edits to included headers rebuild the shader.
function(lpv_compile_shaders target output_dir)
  set(spirv_files)
  foreach(source ${ARGN})
    get_filename_component(file_name ${source} NAME)
    string(REGEX REPLACE "\\.glsl$" "" base_name ${file_name})
    string(REGEX MATCH "[^.]+$" stage ${base_name})
    set(output ${output_dir}/${base_name}.spv)
    add_custom_command(
      OUTPUT ${output}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${output_dir}
      COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.2 -S ${stage}
              -I${CMAKE_SOURCE_DIR}/shaders -I${CMAKE_SOURCE_DIR}/shaders/shared
              --depfile ${output}.d -o ${output} ${source}
      DEPENDS ${source}
      DEPFILE ${output}.d
      COMMENT "GLSL ${file_name}"
      VERBATIM)
    list(APPEND spirv_files ${output})
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${spirv_files})
endfunction()
