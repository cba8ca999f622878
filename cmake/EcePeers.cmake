# Imported targets for the optional peers, papering over Debian 12's packaging:
#  - OMPL 1.5.2 exports variables only, and OMPL_LIBRARIES names boost .so files
#    the package does not depend on, so we link libompl alone.
#  - Bullet's config gives include paths relative to its root.
if(ECE_HAVE_OMPL AND NOT TARGET ece_peer_ompl)
  add_library(ece_peer_ompl INTERFACE)
  list(GET OMPL_LIBRARIES 0 _ece_ompl_lib)
  target_include_directories(ece_peer_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(ece_peer_ompl INTERFACE ${_ece_ompl_lib})
endif()
if(ECE_HAVE_BULLET AND NOT TARGET ece_peer_bullet)
  # find_package(Bullet) resolves to CMake's FindBullet module on Debian, which sets
  # BULLET_INCLUDE_DIRS and BULLET_LIBRARIES (absolute); BulletConfig.cmake would instead give
  # paths relative to BULLET_ROOT_DIR. Accept both.
  add_library(ece_peer_bullet INTERFACE)
  if(BULLET_ROOT_DIR)
    target_include_directories(ece_peer_bullet SYSTEM INTERFACE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
    foreach(_lib BulletDynamics BulletCollision LinearMath)
      target_link_libraries(ece_peer_bullet INTERFACE ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS}/lib${_lib}.so)
    endforeach()
  else()
    target_include_directories(ece_peer_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
    target_link_libraries(ece_peer_bullet INTERFACE ${BULLET_LIBRARIES})
  endif()
endif()
if(ECE_HAVE_FCL AND NOT TARGET ece_peer_fcl)
  add_library(ece_peer_fcl INTERFACE)
  target_link_libraries(ece_peer_fcl INTERFACE fcl)
endif()
