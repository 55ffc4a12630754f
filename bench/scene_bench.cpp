// The scene half of a frame: each demo's build_scene(params, time) at its defaults, the time
// advancing 1/60 s a pass through its loop (what the viewer and `render --frames` rebuild every
// frame). Rows: scene/<demo>/build, ns per frame. The OpenGL half (drawing the figure) is
// measured by `quatviz render --timing` on a machine with a context.

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "quatviz/demos/demo.hpp"

namespace {

void build_scene_frames(benchmark::State& state, const qv::demos::Demo& demo) {
  const qv::demos::Params params = demo.default_params();
  std::int64_t frame = 0;
  for (auto _ : state) {
    const double time = demo.duration > 0 ? std::fmod(double(frame) / 60.0, demo.duration) : demo.gallery_time;
    const qv::Figure figure = qv::demos::build_scene(demo, params, time);
    benchmark::DoNotOptimize(figure.panels.data());
    ++frame;
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

// Registered in main, not at static initialization: the demos' tables are other translation
// units' statics.
int main(int argc, char** argv) {
  for (const qv::demos::Demo& demo : qv::demos::all_demos())
    benchmark::RegisterBenchmark(("scene/" + demo.name + "/build").c_str(), build_scene_frames, demo)
        ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}