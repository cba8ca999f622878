ece_add_test(io test_problem_io.cpp test_bounded_read.cpp test_atomic_write.cpp test_value_bounds.cpp)
ece_add_test(io_cylinder test_scene_cylinder.cpp)
