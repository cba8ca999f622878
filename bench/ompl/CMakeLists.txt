# ece's plain RRT against OMPL's geometric RRT, our collision checker behind both.
if(ECE_HAVE_OMPL)
  ece_add_bench(vs_ompl bench_vs_ompl.cpp LIBS ece_peer_ompl)
else()
  message(STATUS "bench_vs_ompl skipped: OMPL not found")
endif()
