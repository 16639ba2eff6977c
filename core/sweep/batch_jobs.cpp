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

// One key's cases (in index order) cut into groups of at most `batch`. With spread > 1 (sizes free in the
// key) they are sorted by smallest diameter, largest first, and also cut where the diameters of a group
// would span more than `spread`.
void cut_group(const Manifest& m, const std::vector<JobCase>& group, int batch, double spread,
               std::vector<std::vector<JobCase>>& out) {
  std::vector<std::pair<double, JobCase>> cases;
  for (const JobCase& c : group)
    cases.push_back({spread > 1 ? smallest_diameter(m, m.cases.at(static_cast<std::size_t>(c.index))) : 0.0, c});
  if (spread > 1)
    std::stable_sort(cases.begin(), cases.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<JobCase> cur;
  double first = 0;
  for (const auto& [size, c] : cases) {
    if (!cur.empty() && (static_cast<int>(cur.size()) == batch || (spread > 1 && first > spread * size)))
      out.push_back(std::move(cur)), cur.clear();
    if (cur.empty()) first = size;
    cur.push_back(c);
  }
  if (!cur.empty()) out.push_back(std::move(cur));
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
  job.command.exec_path = o.exec_path;
  job.command.log = dir + "/" + first + ".log";
  job.command.env = o.env;
  return job;
}

}  // namespace

std::vector<std::vector<JobCase>> batch_groups(const Manifest& m, const std::vector<JobCase>& todo, int batch,
                                               double size_spread) {
  std::vector<std::vector<JobCase>> out;
  if (batch <= 1) {
    for (const JobCase& c : todo) out.push_back({c});
    return out;
  }
  std::map<std::string, std::vector<JobCase>> groups;  // cases per key, in index order
  std::vector<std::string> order;                      // keys in the order their first case came
  for (const JobCase& c : todo) {
    if (c.resume) {
      out.push_back({c});
      continue;
    }
    const std::string key = batch_key(m, m.cases.at(static_cast<std::size_t>(c.index)), size_spread <= 1);
    if (groups[key].empty()) order.push_back(key);
    groups[key].push_back(c);
  }
  for (const std::string& key : order) cut_group(m, groups[key], batch, size_spread, out);
  return out;
}

std::vector<Job> make_jobs(const Manifest& m, const SweepDir& d, const std::vector<JobCase>& todo,
                           const RunnerOptions& o, int batch, double size_spread) {
  std::vector<Job> jobs;
  for (const std::vector<JobCase>& g : batch_groups(m, todo, batch, size_spread))
    jobs.push_back(g.size() == 1 ? single_case_job(m, d, g.front(), o) : batch_job(m, d, g, o));
  return jobs;
}

}  // namespace sievelab::sweep
