#include "task_profile.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace sphs {

TaskProfile::TaskProfile() : epoch_ns_(steady_ns()) {}

void TaskProfile::reset_epoch() {
  epoch_ns_ = steady_ns();
}

void TaskProfile::ensure_threads(int threads) {
  if (per_thread_.size() < static_cast<std::size_t>(threads))
    per_thread_.resize(static_cast<std::size_t>(threads));
}

std::size_t TaskProfile::size() const {
  std::size_t n = 0;
  for (const auto& v : per_thread_) n += v.size();
  return n;
}

std::vector<TaskRecord> TaskProfile::records() const {
  std::vector<TaskRecord> all;
  all.reserve(size());
  for (const auto& v : per_thread_) all.insert(all.end(), v.begin(), v.end());
  std::sort(all.begin(), all.end(), [](const TaskRecord& a, const TaskRecord& b) {
    if (a.step != b.step) return a.step < b.step;
    if (a.start_ns != b.start_ns) return a.start_ns < b.start_ns;
    return a.thread < b.thread;
  });
  return all;
}

void TaskProfile::clear() {
  for (auto& v : per_thread_) v.clear();
  completions_.clear();
}

void TaskProfile::write_csv(std::ostream& out, const TaskNames& names, bool header) const {
  if (header) out << csv_header << '\n';
  for (const TaskRecord& r : records())
    out << r.step << ',' << names.type(r.type) << ',' << names.subtype(r.subtype) << ',' << r.ci
        << ',' << r.cj << ',' << r.thread << ',' << r.start_ns << ',' << r.end_ns << '\n';
}

void TaskProfile::append_csv(const std::filesystem::path& path, const TaskNames& names) {
  std::error_code ec;
  const bool fresh =
      !std::filesystem::exists(path, ec) || std::filesystem::file_size(path, ec) == 0;
  std::ofstream out(path, std::ios::app);
  if (!out) throw std::runtime_error("cannot write task profile " + path.string());
  write_csv(out, names, fresh);
  out.flush();
  if (!out) throw std::runtime_error("error while writing task profile " + path.string());
  clear();
}

TaskTypeStatistics RunStatistics::of_type(int type) const {
  TaskTypeStatistics sum;
  for (int s = 0; s < subtype_count; ++s) {
    const auto& k = of(type, s);
    sum.count += k.count;
    sum.total_ns += k.total_ns;
    sum.pending += k.pending;
    sum.pending_ns += k.pending_ns;
  }
  return sum;
}

std::int64_t RunStatistics::total_busy_ns() const {
  return std::accumulate(busy_ns.begin(), busy_ns.end(), std::int64_t{0});
}
std::int64_t RunStatistics::total_overhead_ns() const {
  return std::accumulate(overhead_ns.begin(), overhead_ns.end(), std::int64_t{0});
}
std::int64_t RunStatistics::total_idle_ns() const {
  return std::accumulate(idle_ns.begin(), idle_ns.end(), std::int64_t{0});
}

double RunStatistics::overhead_per_task_ns() const {
  return executed > 0 ? static_cast<double>(total_overhead_ns()) / static_cast<double>(executed)
                      : 0.0;
}

void RunStatistics::merge(const RunStatistics& o) {
  if (runs == 0) {
    *this = o;
    return;
  }
  auto add = [](std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b) {
    if (a.size() < b.size()) a.resize(b.size(), 0);
    for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
  };
  threads = std::max(threads, o.threads);
  runs += o.runs;
  wall_ns += o.wall_ns;
  executed += o.executed;
  skipped += o.skipped;
  setup_ns += o.setup_ns;
  add(busy_ns, o.busy_ns);
  add(overhead_ns, o.overhead_ns);
  add(idle_ns, o.idle_ns);
  if (o.type_count != type_count || o.subtype_count != subtype_count) {
    // A different name table: keep the larger shape, re-indexing the smaller one.
    const int nt = std::max(type_count, o.type_count),
              ns = std::max(subtype_count, o.subtype_count);
    std::vector<TaskTypeStatistics> merged(static_cast<std::size_t>(nt * ns));
    for (const RunStatistics* r : {static_cast<const RunStatistics*>(this), &o})
      for (int t = 0; t < r->type_count; ++t)
        for (int s = 0; s < r->subtype_count; ++s) {
          auto& m = merged[static_cast<std::size_t>(t * ns + s)];
          m.count += r->of(t, s).count;
          m.total_ns += r->of(t, s).total_ns;
          m.pending += r->of(t, s).pending;
          m.pending_ns += r->of(t, s).pending_ns;
        }
    by_kind = std::move(merged);
    type_count = nt;
    subtype_count = ns;
    return;
  }
  for (std::size_t i = 0; i < by_kind.size(); ++i) {
    by_kind[i].count += o.by_kind[i].count;
    by_kind[i].total_ns += o.by_kind[i].total_ns;
    by_kind[i].pending += o.by_kind[i].pending;
    by_kind[i].pending_ns += o.by_kind[i].pending_ns;
  }
}

std::string RunStatistics::summary(const TaskNames& names) const {
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line, "tasks: %lld runs, %lld executed, %lld skipped, wall %.3f ms\n",
                static_cast<long long>(runs), static_cast<long long>(executed),
                static_cast<long long>(skipped), 1e-6 * static_cast<double>(wall_ns));
  out << line;
  out << "  type/subtype            count     total_ms   mean_us\n";
  for (int t = 0; t < type_count; ++t)
    for (int s = 0; s < subtype_count; ++s) {
      const auto& k = of(t, s);
      if (k.count == 0) continue;
      std::string name(names.type(t));
      if (!names.subtype(s).empty()) name.append("/").append(names.subtype(s));
      std::snprintf(line, sizeof line, "  %-20s %9lld %12.3f %9.2f\n", name.c_str(),
                    static_cast<long long>(k.count), 1e-6 * static_cast<double>(k.total_ns),
                    1e-3 * static_cast<double>(k.total_ns) / static_cast<double>(k.count));
      out << line;
      if (k.pending > 0) {
        std::snprintf(line, sizeof line, "  %-20s %9lld pending, mean %.2f us to their end\n", "",
                      static_cast<long long>(k.pending),
                      1e-3 * static_cast<double>(k.pending_ns) / static_cast<double>(k.pending));
        out << line;
      }
    }
  out << "  thread   busy_ms  overhead_ms   idle_ms\n";
  for (std::size_t i = 0; i < busy_ns.size(); ++i) {
    std::snprintf(
        line, sizeof line, "  %6zu %9.3f %12.3f %9.3f\n", i, 1e-6 * static_cast<double>(busy_ns[i]),
        1e-6 * static_cast<double>(overhead_ns[i]), 1e-6 * static_cast<double>(idle_ns[i]));
    out << line;
  }
  std::snprintf(line, sizeof line,
                "  scheduler time outside bodies: %.3f ms (%.0f ns per task), setup %.3f ms\n",
                1e-6 * static_cast<double>(total_overhead_ns()), overhead_per_task_ns(),
                1e-6 * static_cast<double>(setup_ns));
  out << line;
  return out.str();
}

}  // namespace sphs
