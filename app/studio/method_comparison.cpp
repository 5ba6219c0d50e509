#include "app/studio/method_comparison.h"

#include <chrono>
#include <exception>

namespace meshsmooth::studio {

std::vector<MethodOutcome> compare_methods(const Mesh& start, const SmoothOptions& options,
                                           Metric metric, const std::atomic<bool>& cancel,
                                           std::atomic<int>& methods_done) {
  std::vector<MethodOutcome> out;
  for (SmoothMethod method : kComparedMethods) {
    if (cancel.load()) break;
    MethodOutcome o;
    o.method = method;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      SmoothOptions opt = options;
      opt.method = method;
      opt.keep_history = false;
      Smoother engine(start, opt);
      const RunReport r = engine.run({}, &cancel);
      if (r.stop_reason == "cancelled") break;
      o.cycles = r.cycles;
      o.points = engine.mesh().points;
      o.quality = element_qualities(engine.mesh(), metric);
      o.stats = quality_stats(engine.mesh(), o.quality);
    } catch (const std::exception& e) {
      o.error = e.what();
    }
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.push_back(std::move(o));
    methods_done.fetch_add(1);
  }
  return out;
}

}  // namespace meshsmooth::studio
