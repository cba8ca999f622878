ece_add_bench(planning_cerrt bench_cerrt.cpp)
ece_add_bench(planning_guided bench_guided.cpp)
ece_add_bench(planning_variants bench_variants.cpp LIBS ece::viz)  # drawPolicy compiled there
ece_add_bench(planning_overshoot bench_overshoot.cpp)
ece_add_bench(planning_free_steps bench_free_steps.cpp)
ece_add_bench(planning_box_localisation bench_box_localisation.cpp)
ece_add_bench(planning_wam_speed bench_wam_speed.cpp)
