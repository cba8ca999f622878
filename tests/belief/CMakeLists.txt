ece_add_test(belief test_belief.cpp)
ece_add_test(belief_random test_random.cpp)
