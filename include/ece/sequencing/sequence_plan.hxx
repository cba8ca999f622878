// ece/sequencing/sequence_plan.hxx — definitions of sequence_plan.hpp (templates).
#pragma once

#include "ece/policy/local_policy.hpp"
#include "ece/sequencing/sequence_plan.hpp"

namespace ece::sequencing {

namespace detail {

/// Appends the actions of edge `ei` from particle `p` (advanced through them); false when one
/// does not end as the edge says.
template <class Ctx, class Sensor>
bool realiseEdge(const Ctx& ctx, const Sensor& sensor, const EceGraph& g, int ei,
                 const SequencingTask<typename Ctx::Robot>& task,
                 belief::Particle<typename Ctx::Robot>& p, SequencePlan<typename Ctx::Robot>& sp,
                 belief::Rng& rng) {
  using R = typename Ctx::Robot;
  using Cfg = typename R::Configuration;
  const Edge& e = g.edges[static_cast<std::size_t>(ei)];
  const Node& to = g.nodes[static_cast<std::size_t>(e.to)];
  auto run = [&](policy::Action<R> u) {
    u.from = p.q;
    auto sim = policy::simulateParticle(ctx, p, u, rng);
    p = sim.particle;
    sp.actions.push_back(u);
    sp.events.push_back(sim.event);
    sp.observations.push_back(sensor.toJson(sensor.observe(p.contacts)));
    sp.action_edge.push_back(ei);
    return sim.event;
  };
  auto touching = [&](int k) {
    const int r = to.region[static_cast<std::size_t>(k)];
    return p.valid && belief::hasPair(p.contacts, to.body[static_cast<std::size_t>(k)],
                                      g.regions[static_cast<std::size_t>(r)].obstacle);
  };
  policy::Action<R> u;
  switch (e.policy) {
    case EdgePolicy::GuardedMove: {
      const Cfg qa = to.approach, qv = to.q;
      u.type = policy::ActionType::Connect;
      if (e.leavesManifold()) {  // off the source manifold along its normal, then through free
                                 // space
        u.target = Cfg(e.retreat);
        if (run(u) != policy::StopEvent::Target) return false;
      }
      u.target = qa;
      if (run(u) != policy::StopEvent::Target) return false;
      u.type = policy::ActionType::GuardedMove;
      u.target = qa + 3.0 * (qv - qa);  // the direction; the guard ends it
      return run(u) == policy::StopEvent::Contact && touching(0);
    }
    case EdgePolicy::GuardedSlide: {
      const Node& from = g.nodes[static_cast<std::size_t>(e.from)];
      const FaceRegion& fr = g.regions[static_cast<std::size_t>(e.slide_region)];
      const int body = from.body[0];
      const belief::ContactPoint* c = nullptr;
      for (const auto& x : p.contacts)
        if (x.body == body && x.obstacle == fr.obstacle) c = &x;
      if (c == nullptr) return false;
      u.type = policy::ActionType::GuardedSlide;
      policy::setSlideContact(ctx, p.q, *c, u);
      u.slide_surface = fr.surface;
      u.plane_normal = fr.normal;
      u.plane_point = fr.plane_point;
      const Cfg qe = to.q;
      u.target = p.q + 2.0 * (qe - p.q);
      return run(u) == policy::StopEvent::Contact && touching(0) && touching(1);
    }
    case EdgePolicy::Slide:
    case EdgePolicy::Connect: {
      if (e.policy == EdgePolicy::Slide) {
        const FaceRegion& fr = g.regions[static_cast<std::size_t>(e.slide_region)];
        const int body = g.nodes[static_cast<std::size_t>(e.from)].body[0];
        const belief::ContactPoint* c = nullptr;
        for (const auto& x : p.contacts)
          if (x.body == body && x.obstacle == fr.obstacle) c = &x;
        if (c == nullptr) return false;
        u.type = policy::ActionType::Slide;
        policy::setSlideContact(ctx, p.q, *c, u);
        u.slide_surface = fr.surface;
        u.plane_normal = fr.normal;
        u.plane_point = fr.plane_point;
      } else {
        u.type = policy::ActionType::Connect;
      }
      u.target = to.q;
      run(u);
      const double miss =
          (ctx.robot().toolPose(p.q).translation() - ctx.robot().toolPose(task.goal).translation())
              .norm();
      return p.valid && (e.to != EceGraph::kGoal || miss <= 0.75 * task.goal_tolerance);
    }
  }
  return false;
}

}  // namespace detail

template <class Ctx, class Sensor>
SequencePlan<typename Ctx::Robot> planSequence(const Ctx& ctx, const Sensor& sensor,
                                               const EceGraph& g,
                                               const SequencingTask<typename Ctx::Robot>& task,
                                               int max_searches) {
  SequencePlan<typename Ctx::Robot> sp;
  std::vector<char> disabled(g.edges.size(), 0);
  for (sp.searches = 1; sp.searches <= max_searches; ++sp.searches) {
    sp.pi = shortestSequence(g, disabled);
    sp.actions.clear();
    sp.events.clear();
    sp.observations.clear();
    sp.action_edge.clear();
    if (!sp.pi.found) return sp;
    belief::Rng rng(0);  // the nominal context draws nothing; the policies take a generator anyway
    belief::Particle<typename Ctx::Robot> p;
    p.q = task.start;
    ctx.detector().admit(p);
    int bad = -1;
    for (int ei : sp.pi.edges)
      if (!detail::realiseEdge(ctx, sensor, g, ei, task, p, sp, rng)) {
        bad = ei;
        break;
      }
    if (bad < 0) {
      sp.found = true;
      return sp;
    }
    disabled[static_cast<std::size_t>(bad)] = 1;
    sp.disabled.push_back(bad);
  }
  sp.pi.found = false;
  return sp;
}

template <robot::Robot R>
nlohmann::ordered_json sequencePlanJson(const SequencePlan<R>& sp, const EceGraph& g,
                                        const scene::Scene& scene,
                                        std::span<const robot::Body> bodies,
                                        const SequencingTask<R>& task) {
  using J = nlohmann::ordered_json;
  J j;
  j["schema_version"] = 1;
  j["status"] = sp.found ? "EXACT_SOLUTION" : "TIMEOUT";
  j["seed"] = 0;
  j["goal"] = {{"configuration", planning::vectorJson(task.goal)},
               {"tolerance", task.goal_tolerance}};
  j["start"] = {{"mean", planning::vectorJson(task.start)}};
  J steps = J::array();
  for (std::size_t i = 0; i < sp.actions.size(); ++i) {
    J s = planning::actionJson(sp.actions[i]);
    s["ends_with"] = std::string(policy::stopEventName(sp.events[i]));
    s["expected_observation"] = sp.observations[i];
    s["edge"] = sp.action_edge[i];
    steps.push_back(std::move(s));
  }
  j["steps"] = std::move(steps);
  J nodes = J::array(), policies = J::array();
  for (int v : sp.pi.nodes) nodes.push_back(nodeLabel(g, v, scene, bodies));
  for (int e : sp.pi.edges)
    policies.push_back(std::string(edgePolicyName(g.edges[static_cast<std::size_t>(e)].policy)));
  j["sequence"] = {{"nodes", std::move(nodes)},
                   {"node_ids", sp.pi.nodes},
                   {"policies", std::move(policies)},
                   {"edges", sp.pi.edges},
                   {"cost", sp.pi.cost},
                   {"disabled_edges", sp.disabled},
                   {"graph",
                    {{"nodes", g.nodes.size()},
                     {"edges", g.edges.size()},
                     {"regions", g.regions.size()},
                     {"concave_edges", g.concave.size()}}}};
  return j;
}

}  // namespace ece::sequencing
