ece_add_bench(scene_load bench_scene_load.cpp)
