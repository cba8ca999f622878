# Shapes and poses come from the test generators so bench and tests see the same mix.
if(ECE_HAVE_FCL)
  ece_add_bench(geometry_collision bench_collision.cpp LIBS ece_peer_fcl)
  target_compile_definitions(bench_geometry_collision PRIVATE ECE_HAVE_FCL=1)
else()
  ece_add_bench(geometry_collision bench_collision.cpp)
endif()
target_include_directories(bench_geometry_collision PRIVATE ${PROJECT_SOURCE_DIR}/tests/geometry)
