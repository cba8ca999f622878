// ece/core/config.hpp — where the non-template code of ece is defined.
//
// Header-only (the default, target ece::ece): every function is defined in its header, so a
// program that includes ece/... needs no compiled library.
// Compiled (ECE_COMPILED_LIBRARY, set by the ece::core target and so by ece::app for everything
// that links it): the non-template bodies of geometry, scene, io, workspace, sequencing and
// granular are compiled once in src/core, and their headers only declare them. Each
// translation unit then skips parsing them and instantiating the Eigen and JSON code they use,
// which is most of the cost of including ece/planning/... (docs/building.md).
//
// Usage, in a header that declares such a function and keeps its body in detail/<name>_impl.hpp:
//   ECE_INLINE double clearance(const Scene& s, const Vec3& p);
//   ...
//   #ifndef ECE_COMPILED_LIBRARY
//   #include "ece/scene/detail/scene_impl.hpp"
//   #endif
#pragma once

#ifdef ECE_COMPILED_LIBRARY
#define ECE_INLINE
#else
#define ECE_INLINE inline
#endif
