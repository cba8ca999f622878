ece_add_test(stats test_stats.cpp)
