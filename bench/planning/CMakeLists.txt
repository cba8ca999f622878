ece_add_bench(planning_cerrt bench_cerrt.cpp)
ece_add_bench(planning_guided bench_guided.cpp)
ece_add_bench(planning_variants bench_variants.cpp)
