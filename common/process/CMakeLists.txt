# terrlab_process: run a helper program from an argv (no shell), or exec one in place.
terrlab_library(terrlab_process
  SOURCES run_process.cc)
