# COST: the contingent cases run minutes under the sanitizers; ctest starts them first.
ece_add_test(planning_components test_components.cpp test_concepts.cpp)
ece_add_test(planning_cerrt test_cerrt.cpp)
ece_add_test(planning_guided test_guided.cpp COST 50)
ece_add_test(planning_variants test_variants.cpp)
ece_add_test(planning_execute test_execute.cpp)
# ece::viz: the policy drawing is compiled there (viz/draw_policy.hpp), not in the test.
ece_add_test(planning_concerrt test_concerrt.cpp LIBS ece::viz COST 100)
ece_add_test(planning_guided_contingent test_guided_contingent.cpp COST 100)
