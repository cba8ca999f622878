// ece/planning/variants.hpp — every planner variant as a tag, for type lists in tests and benches.
//
// Usage:
//   using All = ece::planning::VariantList<ece::planning::CerrtVariant,
//                                          ece::planning::ConCerrtVariant>;   // one word each
//   ece::planning::forEachVariant(All{}, [&]<class V>() {
//     typename V::template Planner<T> planner(robot, scene, sensor, noise, problem, settings);
//     std::printf("%s %s\n", V::kName, statusName(planner.solve(ptc)).data());
//   });
//
// All variants are the one Planner<Traits, Expand, Partition> template (planner.hpp); a tag only
// names the Expand × Partition pair, so a bench over a list stays one loop.
#pragma once

#include "ece/planning/guided.hpp"
#include "ece/planning/planner.hpp"

namespace ece::planning {

template <class... Vs>
struct VariantList {};

#define ECE_PLANNER_VARIANT(Tag, Alias, Name)  \
  struct Tag {                                 \
    template <class T>                         \
    using Planner = Alias<T>;                  \
    static constexpr const char* kName = Name; \
  }

ECE_PLANNER_VARIANT(CerrtVariant, Cerrt, "cerrt");           // §4, Alg. 1
ECE_PLANNER_VARIANT(ConCerrtVariant, ConCerrt, "concerrt");  // §5, Alg. 2
ECE_PLANNER_VARIANT(ConCerrtStrictVariant, ConCerrtStrict, "concerrt_strict");
ECE_PLANNER_VARIANT(CetVariant, Cet, "cet");     // §6.3
ECE_PLANNER_VARIANT(CeetVariant, Ceet, "ceet");  // §6.3, Alg. 3
ECE_PLANNER_VARIANT(ConCetVariant, ConCet, "concet");
ECE_PLANNER_VARIANT(ConCeetVariant, ConCeet, "conceet");
#undef ECE_PLANNER_VARIANT

/// Call f.template operator()<V>() for every V of the list.
template <class... Vs, class F>
void forEachVariant(VariantList<Vs...>, F&& f) {
  (f.template operator()<Vs>(), ...);
}

}  // namespace ece::planning
