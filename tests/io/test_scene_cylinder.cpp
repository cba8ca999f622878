// The "cylinder" obstacle of scene files (issue 18): radius and length (full, as a capsule's),
// bounded like every size (io/detail/value_bounds.hpp), placed by centre and rpy; the scene's point
// clearance (scene/detail/scene_impl.hpp) is the exact distance to it.
#include <catch2/catch.hpp>
#include <string>

#include "ece/geometry/collision.hpp"
#include "ece/io/scene_io.hpp"

using namespace ece;

namespace {

std::string sceneText(const std::string& cylinder) {
  return R"({"obstacles": [{"name": "post", "type": "cylinder", "center": [1, 0, 0.5])" + cylinder +
         "}]}";
}

std::string error(const std::string& cylinder) {
  try {
    io::parseSceneText(sceneText(cylinder), "mem/scene.json");
  } catch (const io::LoadError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("a cylinder obstacle loads with its radius, half length and pose", "[io][cylinder]") {
  const scene::Scene s = io::parseSceneText(
      sceneText(R"(, "radius": 0.1, "length": 1.0, "rpy": [1.5707963267948966, 0, 0])"),
      "mem/scene.json");
  REQUIRE(s.obstacles().size() == 1);
  const auto* c = std::get_if<geometry::Cylinder>(&s.obstacles()[0].shape);
  REQUIRE(c != nullptr);
  CHECK(c->radius == 0.1);
  CHECK(c->half_length == 0.5);
  CHECK(geometry::kindName(s.obstacles()[0].shape) == "cylinder");
  // Rolled by 90 degrees: the axis lies along -y, so the cylinder spans y in [-0.5, 0.5].
  const geometry::Aabb b = geometry::aabb(s.obstacles()[0].shape, s.obstacles()[0].pose);
  CHECK(b.min.isApprox(geometry::Vec3(0.9, -0.5, 0.4), 1e-12));
  CHECK(b.max.isApprox(geometry::Vec3(1.1, 0.5, 0.6), 1e-12));
  // Clearance: beside the side, beyond a cap, past a rim, inside.
  CHECK(s.clearance({1.3, 0, 0.5}) == Approx(0.2));
  CHECK(s.clearance({1, 0.8, 0.5}) == Approx(0.3));
  CHECK(s.clearance({1.4, 0.9, 0.5}) == Approx(0.5));
  CHECK(s.clearance({1, 0.45, 0.5}) == Approx(-0.05));
  CHECK(s.clearance({1.02, 0, 0.5}) == Approx(-0.08));
}

TEST_CASE("bad cylinder fields are LoadErrors naming the field", "[io][errors][cylinder]") {
  // A missing field is named at its object's pointer.
  CHECK_THAT(error(R"(, "radius": 0.1)"), Catch::Contains("/obstacles/0") &&
                                              Catch::Contains("missing required field \"length\""));
  CHECK_THAT(error(R"(, "length": 0.1)"), Catch::Contains("/obstacles/0") &&
                                              Catch::Contains("missing required field \"radius\""));
  CHECK_THAT(error(R"(, "radius": 0.1, "length": 0)"), Catch::Contains("/length"));
  CHECK_THAT(error(R"(, "radius": -0.1, "length": 0.4)"), Catch::Contains("/radius"));
  CHECK_THAT(error(R"(, "radius": 0.1, "length": 1e9)"),
             Catch::Contains("/length") && Catch::Contains("1000"));
  CHECK_THAT(error(R"(, "radius": 1e-9, "length": 0.4)"),
             Catch::Contains("/radius") && Catch::Contains("1e-06"));
  // The shape's half_length is not a file field: refused, not silently ignored.
  CHECK_THAT(error(R"(, "radius": 0.1, "length": 0.4, "half_length": 0.2)"),
             Catch::Contains("half_length"));
  CHECK_THAT(error(R"(, "radius": 0.1, "length": 0.4)"), Catch::Equals("no error"));
}
