#include "core/sweep/batch_jobs.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/io/atomic_write.hpp"
#include "core/io/paths.hpp"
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

// The batches a stopped `sievelab batch` left with a checkpoint, among `todo`: each as its cases in the
// batch's order (all marked resume; a case the batch took out before it stopped has no summary and no
// failure record yet, so it is in `todo` too). A batch some of whose cases are not in `todo` (another MPI
// rank has them, --limit cut the batch) cannot resume: its first case is then started afresh (resume
// cleared). `rest` gets the cases of no such batch.
std::vector<std::vector<JobCase>> stopped_batches(const Manifest& m, const SweepDir& d, const std::vector<JobCase>& todo,
                                                  std::vector<JobCase>& rest) {
  std::map<std::string, std::size_t> by_dir;  // todo position of a case's folder
  for (std::size_t i = 0; i < todo.size(); ++i)
    by_dir[absolute_normal_path(d.case_dir(m.cases.at(static_cast<std::size_t>(todo[i].index)).id).dir)] = i;
  std::vector<char> taken(todo.size(), 0), restart(todo.size(), 0);  // restart: cannot resume its batch
  std::vector<std::vector<JobCase>> out;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    if (!todo[i].resume || taken[i]) continue;
    const std::string list = d.case_dir(m.cases.at(static_cast<std::size_t>(todo[i].index)).id).dir + "/batch_checkpoint.json";
    if (!fs::exists(list)) continue;  // a case's own checkpoint
    std::vector<std::size_t> mine;  // the batch's cases as todo positions, in its order
    try {
      std::ifstream in(list);
      const nlohmann::json saved = nlohmann::json::parse(in);
      for (const auto& entry : saved.at("scenes")) {
        const auto it = by_dir.find(absolute_normal_path(entry.get<std::string>()));
        if (it == by_dir.end() || taken[it->second]) throw std::runtime_error("case not here");
        mine.push_back(it->second);
      }
    } catch (const std::exception&) {
      mine.clear();
    }
    if (mine.empty() || mine.front() != i) {
      restart[i] = 1;
      continue;
    }
    std::vector<JobCase> g;
    for (std::size_t k : mine) {
      taken[k] = 1;
      g.push_back({todo[k].index, true});
    }
    out.push_back(std::move(g));
  }
  for (std::size_t i = 0; i < todo.size(); ++i)
    if (!taken[i]) rest.push_back({todo[i].index, todo[i].resume && !restart[i]});
  return out;
}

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
  if (cases.front().resume) job.command.argv.push_back("--resume");  // a stopped batch (stopped_batches)
  job.command.exec_path = o.exec_path;
  job.command.log = dir + "/" + first + ".log";
  job.command.env = o.env;
  return job;
}

}  // namespace

std::vector<std::vector<JobCase>> batch_groups(const Manifest& m, const SweepDir& d, const std::vector<JobCase>& all,
                                               int batch, double size_spread) {
  std::vector<JobCase> todo;
  std::vector<std::vector<JobCase>> out = stopped_batches(m, d, all, todo);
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
  for (const std::vector<JobCase>& g : batch_groups(m, d, todo, batch, size_spread))
    jobs.push_back(g.size() == 1 ? single_case_job(m, d, g.front(), o) : batch_job(m, d, g, o));
  return jobs;
}

}  // namespace sievelab::sweep
