ece_add_test(scene test_scene.cpp)
ece_add_test(scene_data test_scene_data.cpp)
ece_add_test(auto_surfaces test_auto_surfaces.cpp)
