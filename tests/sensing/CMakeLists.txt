ece_add_test(sensing test_sensors.cpp)
ece_add_test(sensing_admit test_admit.cpp)
ece_add_test(sensing_free_steps test_free_steps.cpp)
