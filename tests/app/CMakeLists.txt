ece_add_test(app_problem_settings test_problem_settings.cpp)
ece_add_test(app_interrupt test_interrupt.cpp)
ece_add_test(app_plan_from_json test_plan_from_json.cpp)
ece_add_test(app_campaign test_campaign.cpp COST 20)
