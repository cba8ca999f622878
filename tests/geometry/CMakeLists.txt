ece_add_test(geometry_collision_random test_collision_random.cpp)
ece_add_test(geometry_collision_properties test_collision_properties.cpp)
if(ECE_SANITIZE)
  # The reference search is ~10x slower under ASan; a quarter of the poses keeps it minutes.
  target_compile_definitions(test_geometry_collision_random PRIVATE ECE_GEOMETRY_TEST_SCALE=25000)
endif()
if(ECE_HAVE_FCL)
  ece_add_test(geometry_collision_fcl test_collision_fcl.cpp LIBS ece_peer_fcl)
endif()
