// Uses the installed headers: a sphere resting on a box touches it, and a gap separates them.
#include <cstdio>
#include <ece/geometry/collision.hpp>

int main() {
  using namespace ece::geometry;
  Pose box = Pose::Identity();
  Pose ball = Pose::Identity();
  ball.translation() << 0, 0, 1.1;
  CollisionRequest req;
  req.enable_contact = true;
  CollisionResult res;
  const bool touching = collide(Sphere{0.2}, ball, Box{{1, 1, 1}}, box, req, res);
  DistanceResult d;
  ball.translation() << 0, 0, 1.5;
  distance(Sphere{0.2}, ball, Box{{1, 1, 1}}, box, DistanceRequest{}, d);
  std::printf("touching=%d depth=%.3f gap=%.3f\n", touching, res.contact.penetration_depth,
              d.distance);
  return (touching && d.distance > 0.29 && d.distance < 0.31) ? 0 : 1;
}
