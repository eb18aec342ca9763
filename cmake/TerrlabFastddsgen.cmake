# terrlab_fastddsgen(OUT_SOURCES IDL_DIR OUT_DIR idl1 idl2 ...): generate C++ from IDL with fastddsgen
# into the build tree at build time. One invocation for all files: each run also regenerates the
# included files, so per-file rules would generate common.* twice. The output folder must exist first.
# No -typeobject: with sequences of structs it crashes discovery (TOOLCHAIN.md).
function(terrlab_fastddsgen out_sources idl_dir out_dir)
  set(outputs "")
  set(sources "")
  set(inputs "")
  foreach(idl ${ARGN})
    get_filename_component(base ${idl} NAME_WE)
    list(APPEND outputs
      ${out_dir}/${base}.h ${out_dir}/${base}.cxx
      ${out_dir}/${base}PubSubTypes.h ${out_dir}/${base}PubSubTypes.cxx)
    list(APPEND sources ${out_dir}/${base}.cxx ${out_dir}/${base}PubSubTypes.cxx)
    list(APPEND inputs ${idl_dir}/${idl})
  endforeach()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -cs -d ${out_dir} -I ${idl_dir} ${inputs}
    DEPENDS ${inputs}
    COMMENT "fastddsgen: generating the DDS contract"
    VERBATIM)
  set(${out_sources} ${sources} PARENT_SCOPE)
endfunction()
