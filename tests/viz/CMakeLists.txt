ece_add_test(viz_campaign_plots test_campaign_plots.cpp LIBS ece::viz)
ece_add_test(viz_draw_policy test_draw_policy.cpp LIBS ece::viz)
ece_add_test(viz_policy_layout test_policy_layout.cpp LIBS ece::viz)
# The ConCERRT policies of tests/viz/data (see policy_json.hpp).
foreach(t test_viz_draw_policy test_viz_policy_layout)
  target_compile_definitions(${t} PRIVATE ECE_VIZ_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
endforeach()
