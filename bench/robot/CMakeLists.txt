ece_add_bench(robot_urdf bench_urdf.cpp)
