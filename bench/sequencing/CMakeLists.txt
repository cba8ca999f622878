ece_add_bench(sequencing bench_sequencing.cpp)
