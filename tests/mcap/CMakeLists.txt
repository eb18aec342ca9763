# tests/mcap: terrlab_mcap writer/reader tests.
terrlab_test(mcap_roundtrip_test SOURCES mcap_roundtrip_test.cc DEPS terrlab_mcap)
terrlab_test(mcap_recovery_test SOURCES mcap_recovery_test.cc DEPS terrlab_mcap)
terrlab_test(mcap_format_test SOURCES mcap_format_test.cc DEPS terrlab_mcap ZLIB::ZLIB)

# Optional: the official @mcap/core (npm, pinned in package.json) reads a file written by our Writer.
# Registered only when node and npm exist; skipped when the package cannot be installed.
find_program(TERRLAB_NODE node)
find_program(TERRLAB_NPM npm)
if(TERRLAB_NODE AND TERRLAB_NPM)
  terrlab_executable(mcap_write_sample SOURCES mcap_write_sample.cc DEPS terrlab_mcap)
  add_test(NAME mcap_js_check
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_mcap_js_check.sh $<TARGET_FILE:mcap_write_sample>
            ${CMAKE_CURRENT_BINARY_DIR}/mcap_js ${CMAKE_CURRENT_SOURCE_DIR} "/a=300,/b=200,/c=100")
  set_tests_properties(mcap_js_check PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400 LABELS "mcap;external")
endif()
