#include "core/sweep/batch_jobs.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/io/atomic_write.hpp"
#include "core/scene/scene_file.hpp"

namespace sievelab::sweep {

namespace fs = std::filesystem;

std::string batch_key(const Manifest& m, const ManifestCase& c, bool with_sizes) {
  const SceneSpec s = load_scene(m.base, c.set);
  std::ostringstream k;
  k.precision(17);
  for (int a = 0; a < 3; ++a) k << s.lo[a] << ' ' << s.hi[a] << ' ' << s.periodic[a] << ' ';
  k << s.duration << ' ' << s.outputs.observer_interval << ' ' << s.dt << ' ' << s.skin << ' ' << s.lock_rotation << ';';
  for (const auto& cl : s.classes) {
    k << cl.material;
    if (with_sizes) k << ' ' << cl.diameter_min << ' ' << cl.diameter_max;
    k << ';';
  }
  for (const auto& mat : s.materials) k << mat.name << ' ' << mat.density << ' ' << mat.youngs_modulus << ' ' << mat.poisson << ';';
  return k.str();
}

namespace {

Job batch_job(const Manifest& m, const SweepDir& d, const std::vector<JobCase>& cases, const RunnerOptions& o);

double smallest_diameter(const Manifest& m, const ManifestCase& c) {
  const SceneSpec s = load_scene(m.base, c.set);
  double d = 0;
  for (const auto& cl : s.classes) d = d == 0 ? cl.diameter_min : std::min(d, cl.diameter_min);
  return d;
}

// Cases of one key (sizes free), largest smallest-diameter first, cut into batches of at most `batch`
// whose diameters span at most `spread`.
void size_spread_jobs(const Manifest& m, const SweepDir& d, std::vector<JobCase> group, const RunnerOptions& o,
                      int batch, double spread, std::vector<Job>& jobs) {
  std::vector<std::pair<double, JobCase>> by_size;
  for (const JobCase& c : group) by_size.push_back({smallest_diameter(m, m.cases.at(static_cast<std::size_t>(c.index))), c});
  std::stable_sort(by_size.begin(), by_size.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<JobCase> cur;
  double first = 0;
  auto flush = [&]() {
    if (cur.size() == 1) jobs.push_back(single_case_job(m, d, cur.front(), o));
    else if (cur.size() > 1) jobs.push_back(batch_job(m, d, cur, o));
    cur.clear();
  };
  for (const auto& [size, c] : by_size) {
    if (!cur.empty() && (static_cast<int>(cur.size()) == batch || first > spread * size)) flush();
    if (cur.empty()) first = size;
    cur.push_back(c);
  }
  flush();
}

Job batch_job(const Manifest& m, const SweepDir& d, const std::vector<JobCase>& cases, const RunnerOptions& o) {
  const std::string dir = d.dir + "/batches";
  fs::create_directories(dir);
  const std::string first = m.cases.at(static_cast<std::size_t>(cases.front().index)).id;
  std::ostringstream list;  // one case per line, tab-separated (an override's value may hold spaces)
  for (const JobCase& c : cases) {
    const ManifestCase& mc = m.cases.at(static_cast<std::size_t>(c.index));
    list << "out=" << d.case_dir(mc.id).dir;
    for (const std::string& s : mc.set) list << '\t' << s;
    list << '\n';
  }
  const std::string file = dir + "/" + first + ".cases";
  write_file_atomic(file, list.str());
  Job job;
  job.cases = cases;
  job.command.argv = {o.exe, "batch", m.base, "--cases", file, "--out", dir, "--quiet"};
  job.command.log = dir + "/" + first + ".log";
  job.command.env = o.env;
  return job;
}

}  // namespace

std::vector<Job> make_jobs(const Manifest& m, const SweepDir& d, const std::vector<JobCase>& todo,
                           const RunnerOptions& o, int batch, double size_spread) {
  std::vector<Job> jobs;
  if (batch <= 1) {
    for (const JobCase& c : todo) jobs.push_back(single_case_job(m, d, c, o));
    return jobs;
  }
  if (size_spread > 1) {
    std::map<std::string, std::vector<JobCase>> groups;
    std::vector<std::string> order;
    for (const JobCase& c : todo) {
      if (c.resume) {
        jobs.push_back(single_case_job(m, d, c, o));
        continue;
      }
      const std::string key = batch_key(m, m.cases.at(static_cast<std::size_t>(c.index)), false);
      if (groups[key].empty()) order.push_back(key);
      groups[key].push_back(c);
    }
    for (const std::string& key : order) size_spread_jobs(m, d, groups[key], o, batch, size_spread, jobs);
    return jobs;
  }
  std::map<std::string, std::vector<JobCase>> open;  // cases gathered per key, not yet a job
  std::vector<std::string> order;                    // keys in the order their first case came
  for (const JobCase& c : todo) {
    if (c.resume) {
      jobs.push_back(single_case_job(m, d, c, o));
      continue;
    }
    const std::string key = batch_key(m, m.cases.at(static_cast<std::size_t>(c.index)));
    auto& group = open[key];
    if (group.empty()) order.push_back(key);
    group.push_back(c);
    if (static_cast<int>(group.size()) == batch) {
      jobs.push_back(batch_job(m, d, group, o));
      group.clear();
    }
  }
  for (const std::string& key : order) {
    auto& group = open[key];
    if (group.size() == 1) jobs.push_back(single_case_job(m, d, group.front(), o));
    else if (group.size() > 1) jobs.push_back(batch_job(m, d, group, o));
    group.clear();
  }
  return jobs;
}

}  // namespace sievelab::sweep
