# terrlab_fastddsgen(OUT_SOURCES IDL_DIR OUT_DIR idl1 idl2 ...): generate C++ from IDL with fastddsgen
# into the build tree at build time. The output folder is created first (fastddsgen needs it).
# No -typeobject: with sequences of structs it crashes discovery (TOOLCHAIN.md).
function(terrlab_fastddsgen out_sources idl_dir out_dir)
  set(sources "")
  foreach(idl ${ARGN})
    get_filename_component(base ${idl} NAME_WE)
    set(outputs
      ${out_dir}/${base}.h ${out_dir}/${base}.cxx
      ${out_dir}/${base}PubSubTypes.h ${out_dir}/${base}PubSubTypes.cxx)
    # fastddsgen regenerates every included file too; depend on all IDL so edits propagate.
    file(GLOB all_idl CONFIGURE_DEPENDS ${idl_dir}/*.idl)
    add_custom_command(
      OUTPUT ${outputs}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
      COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -cs -d ${out_dir} -I ${idl_dir} ${idl_dir}/${idl}
      DEPENDS ${idl_dir}/${idl} ${all_idl}
      COMMENT "fastddsgen ${idl}"
      VERBATIM)
    list(APPEND sources ${out_dir}/${base}.cxx ${out_dir}/${base}PubSubTypes.cxx)
  endforeach()
  set(${out_sources} ${sources} PARENT_SCOPE)
endfunction()
