ece_add_test(granular_contact test_contact.cpp)
ece_add_test(granular_validation test_validation.cpp)
ece_add_test(granular_study test_study.cpp)
ece_add_test(granular_neighbors test_neighbors.cpp)
