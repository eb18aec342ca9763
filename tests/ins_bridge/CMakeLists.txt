# ins_bridge tests (ctest label ins_bridge).
add_library(terrlab_ins_test_trajectory STATIC trajectory.cc)
target_include_directories(terrlab_ins_test_trajectory PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(terrlab_ins_test_trajectory PRIVATE ${TERRLAB_WARNINGS})
target_link_libraries(terrlab_ins_test_trajectory PUBLIC terrlab_ins)

terrlab_test(ins_strapdown_test SOURCES strapdown_test.cc DEPS terrlab_ins_test_trajectory LABELS ins_bridge)
