#include "renderer/integrator/path_trace.hpp"

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <utility>

namespace glint::render::path_trace {

namespace {

std::mutex g_mutex;
std::map<std::string, ClassTotal> g_totals;

struct Sample {
  std::string path;                                   // vertices so far
  std::vector<std::pair<std::string, double>> lights; // class, light
};
thread_local Sample t_sample;

}  // namespace

std::atomic<bool> detail::on{false};

void enable(bool on) { detail::on.store(on, std::memory_order_relaxed); }

void reset() {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_totals.clear();
}

void detail::begin_sample() {
  t_sample.path.clear();
  t_sample.lights.clear();
}

void detail::vertex(unsigned part, bool wrinkled) {
  t_sample.path += std::to_string(part);
  if (wrinkled) t_sample.path += 'w';
  t_sample.path += '/';
}

void detail::technique(char t) { t_sample.path += t; }

void detail::light(char event, int depth, double value) {
  if (value == 0.0) return;
  t_sample.lights.emplace_back(t_sample.path + event + std::to_string(depth), value);
}

void detail::end_sample(double scale) {
  if (t_sample.lights.empty()) return;
  // one sample may carry several events of one class (not on a path, but keep it exact)
  std::sort(t_sample.lights.begin(), t_sample.lights.end());
  std::lock_guard<std::mutex> lock(g_mutex);
  for (size_t i = 0; i < t_sample.lights.size();) {
    double v = 0.0;
    size_t j = i;
    for (; j < t_sample.lights.size() && t_sample.lights[j].first == t_sample.lights[i].first; ++j)
      v += t_sample.lights[j].second;
    ClassTotal& c = g_totals[t_sample.lights[i].first];
    c.path = t_sample.lights[i].first;
    const double y = v * scale;
    c.sum += y, c.sum2 += y * y, ++c.samples;
    i = j;
  }
}

std::vector<ClassTotal> classes() {
  std::vector<ClassTotal> out;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    for (const auto& kv : g_totals) out.push_back(kv.second);
  }
  std::sort(out.begin(), out.end(), [](const ClassTotal& a, const ClassTotal& b) { return a.sum2 > b.sum2; });
  return out;
}

void print(std::FILE* out, int n) {
  const std::vector<ClassTotal> all = classes();
  double s = 0.0, s2 = 0.0;
  for (const ClassTotal& c : all) s += c.sum, s2 += c.sum2;
  if (!(s2 > 0.0)) return;
  for (int i = 0; i < n && i < static_cast<int>(all.size()); ++i)
    std::fprintf(out, "    %-28s second moment %6.2f%%  light %6.2f%%  samples %lld\n", all[static_cast<size_t>(i)].path.c_str(),
                 100.0 * all[static_cast<size_t>(i)].sum2 / s2, s != 0.0 ? 100.0 * all[static_cast<size_t>(i)].sum / s : 0.0,
                 all[static_cast<size_t>(i)].samples);
}

}  // namespace glint::render::path_trace
