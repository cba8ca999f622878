ece_add_test(policy_noise test_noise.cpp)
ece_add_test(policy_local test_local_policies.cpp)
