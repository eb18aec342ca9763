terrlab_benchmark(ins_step_bench SOURCES ins_step_bench.cc DEPS terrlab_ins)
