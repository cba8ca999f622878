// ece_wavefront_svg [problem-dir] [out-dir]: writes docs/wavefront_<problem>.svg (top view for the
// planar gripper, side and front views for the WAM) and prints sphere counts.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "ece/viz/draw_spheres.hpp"
#include "problem_wavefront.hpp"

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : std::string(ECE_DATA_DIR) + "/problems";
  const std::string out = argc > 2 ? argv[2] : std::string(ECE_DATA_DIR) + "/../docs";
  int failures = 0;
  for (const char* name : {"gripper_maze", "gripper_large_maze", "wam_wall"}) {
    const auto pw = ece::test::wavefrontFor(dir + "/" + name + ".json");
    const auto& w = pw.result;
    std::size_t ecs = 0;
    for (const auto& s : w.sequence) ecs += s.surfaces.size();
    std::printf("%-20s %-8s spheres %5zu  |S| %3zu  EC entries %3zu  pops %6lld  children %7lld\n",
                name, std::string(ece::workspace::toString(w.status)).c_str(), w.tree.size(),
                w.sequence.size(), ecs, static_cast<long long>(w.iterations),
                static_cast<long long>(w.children));
    if (w.status != ece::workspace::WavefrontStatus::Solved) ++failures;
    std::vector<ece::viz::Canvas> panels;
    const auto view =
        w.planar ? pw.problem.scene.bounds() : ece::viz::wavefrontExtent(w, pw.problem.scene);
    const std::vector<ece::viz::View> views =
        w.planar ? std::vector{ece::viz::View::top()}
                 : std::vector{ece::viz::View::side(), ece::viz::View::front()};
    for (const auto& v : views) {
      auto c = ece::viz::Canvas::fit(v, view, w.planar ? 700 : 480);
      ece::viz::drawScene(c, pw.problem.scene);
      ece::viz::WavefrontStyle st;
      st.arrow_length = w.planar ? 0.3 : 0.08;
      st.label_px = w.planar ? 10 : 8;
      ece::viz::drawWavefront(c, w, &pw.problem.scene, st);
      panels.push_back(std::move(c));
    }
    const std::string caption = std::string(name) + ": " + std::to_string(w.tree.size()) +
                                " explored spheres, sequence S of " +
                                std::to_string(w.sequence.size()) +
                                " (numbered), arrows: outward normals of the ECs of S";
    const std::string file = out + "/wavefront_" + name + ".svg";
    std::ofstream(file) << ece::viz::document(panels, caption);
    std::printf("  wrote %s\n", file.c_str());
  }
  return failures;
}
