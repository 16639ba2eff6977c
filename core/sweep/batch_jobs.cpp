#include "core/sweep/batch_jobs.hpp"

#include <filesystem>
#include <map>
#include <sstream>

#include "core/io/atomic_write.hpp"
#include "core/scene/scene_file.hpp"

namespace sievelab::sweep {

namespace fs = std::filesystem;

std::string batch_key(const Manifest& m, const ManifestCase& c) {
  const SceneSpec s = load_scene(m.base, c.set);
  std::ostringstream k;
  k.precision(17);
  for (int a = 0; a < 3; ++a) k << s.lo[a] << ' ' << s.hi[a] << ' ' << s.periodic[a] << ' ';
  k << s.duration << ' ' << s.outputs.observer_interval << ' ' << s.dt << ' ' << s.skin << ' ' << s.lock_rotation << ';';
  for (const auto& cl : s.classes) k << cl.material << ' ' << cl.diameter_min << ' ' << cl.diameter_max << ';';
  for (const auto& mat : s.materials) k << mat.name << ' ' << mat.density << ' ' << mat.youngs_modulus << ' ' << mat.poisson << ';';
  return k.str();
}

namespace {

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
                           const RunnerOptions& o, int batch) {
  std::vector<Job> jobs;
  if (batch <= 1) {
    for (const JobCase& c : todo) jobs.push_back(single_case_job(m, d, c, o));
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
