ece_add_test(viz_campaign_plots test_campaign_plots.cpp LIBS ece::viz)
