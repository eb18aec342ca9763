# The DDS contract: IDL -> C++ by fastddsgen at build time, into the build tree (never committed).
set(TERRLAB_IDL_FILES
  common.idl
  vehicle_truth.idl
  nav_solution.idl
  bathy_ping.idl
  sensor_info.idl
  position_fix.idl
  filter_snapshot.idl
  clock.idl
  participant_status.idl
  scenario_config.idl)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/terrlab_msgs)
terrlab_fastddsgen(gen_sources ${CMAKE_CURRENT_SOURCE_DIR} ${gen_dir} ${TERRLAB_IDL_FILES})

# The IDL text is embedded so the recorder can store it as each channel's omgidl schema.
set(idl_text_cc ${CMAKE_CURRENT_BINARY_DIR}/generated/idl_text.cc)
set(idl_paths "")
foreach(idl ${TERRLAB_IDL_FILES})
  list(APPEND idl_paths ${CMAKE_CURRENT_SOURCE_DIR}/${idl})
endforeach()
add_custom_command(
  OUTPUT ${idl_text_cc}
  COMMAND ${CMAKE_COMMAND} -DOUT=${idl_text_cc} "-DFILES=${idl_paths}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedIdl.cmake
  DEPENDS ${idl_paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedIdl.cmake
  COMMENT "Embedding the IDL text"
  VERBATIM)

add_library(terrlab_msgs STATIC ${gen_sources} ${idl_text_cc})
# Generated code is not ours: its headers come in as SYSTEM so our warnings stay meaningful.
target_include_directories(terrlab_msgs SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(terrlab_msgs PRIVATE ${gen_dir} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(terrlab_msgs PUBLIC fastcdr fastrtps)
target_compile_options(terrlab_msgs PRIVATE -w)
set_target_properties(terrlab_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)
