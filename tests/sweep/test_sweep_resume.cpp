// Resuming: a sweep killed with kill -9 after its first case, or stopped with Ctrl-C (SIGINT) while its
// cases run, is finished by a rerun of the same command; every case is there exactly once, and the table
// equals that of an uninterrupted sweep (on Serial bit for bit: `sievelab run --resume` continues exactly).
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "sweep_test_util.hpp"

using namespace sievelab::sweep::test;

namespace {

// The columns that depend on the wall clock, not on the simulation.
bool wall_clock(const std::string& column) {
  return column == "wall_time_s" || column == "particle_steps_per_s" || column == "batch.particle_steps_per_s";
}

void expect_same_results(const Csv& a, const Csv& b) {
  ASSERT_EQ(a.header, b.header);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t r = 0; r < a.rows.size(); ++r) {
    const bool serial = a.rows[r].at("backend") == "Serial";
    for (const std::string& c : a.header) {
      if (wall_clock(c)) continue;
      const std::string &x = a.rows[r].at(c), &y = b.rows[r].at(c);
      if (serial || x.empty() || y.empty()) {
        EXPECT_EQ(x, y) << "row " << r << ", column " << c;
        continue;
      }
      // threads and GPUs sum contacts in varying order: a resumed run differs by round-off there
      char* end = nullptr;
      const double dx = std::strtod(x.c_str(), &end);
      if (*end != '\0') {
        EXPECT_EQ(x, y) << "row " << r << ", column " << c;
      } else {
        EXPECT_NEAR(dx, std::stod(y), 1e-6 * (1 + std::abs(dx))) << "row " << r << ", column " << c;
      }
    }
  }
}

// Every case of the manifest has exactly its folder, with a summary, and its one row.
void expect_each_case_once(const std::string& out) {
  const nlohmann::json m = read_json(out + "/sweep.json");
  std::set<std::string> ids, folders;
  for (const auto& c : m["cases"]) ids.insert(c["id"].get<std::string>());
  for (const auto& e : fs::directory_iterator(out + "/cases")) folders.insert(e.path().filename().string());
  EXPECT_EQ(folders, ids);
  for (const std::string& id : ids) EXPECT_TRUE(fs::exists(out + "/cases/" + id + "/summary.json")) << id;
  const Csv csv = read_csv(out + "/results.csv");
  std::multiset<std::string> rows;
  for (const auto& r : csv.rows) {
    rows.insert(r.at("case_id"));
    EXPECT_EQ(r.at("status"), "done");
  }
  EXPECT_EQ(rows, std::multiset<std::string>(ids.begin(), ids.end()));
}

// Whether process `pid` is `sievelab <command>` (it has exec'd: between fork and exec it is a copy of the
// sweep, handlers included) and has its SIGINT handler in place (the SigCgt mask of /proc/<pid>/status).
bool run_catches_sigint(int pid, const std::string& command = "run") {
  const std::string proc = "/proc/" + std::to_string(pid);
  const std::string cmdline = read_text(proc + "/cmdline");
  const std::size_t first = cmdline.find('\0');
  const std::string word = command + std::string(1, '\0');
  if (first == std::string::npos || cmdline.compare(first + 1, word.size(), word) != 0) return false;
  std::ifstream in(proc + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (SIGINT - 1)) & 1;
  return false;
}

// How many cases of the sweep in `out` have a child (as their sweep_case.json names it) that is
// `sievelab <command>` with its SIGINT handler in place; the cases of one batch share their child.
int cases_whose_child_catches_sigint(const std::string& out, const std::string& command) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out + "/cases", ec)) {
    if (!fs::exists(e.path() / "sweep_case.json")) continue;
    n += run_catches_sigint(read_json((e.path() / "sweep_case.json").string())["pid"], command) ? 1 : 0;
  }
  return n;
}

}  // namespace

TEST(SweepResume, KillNineMidwayThenRerunEqualsAnUninterruptedSweep) {
  const std::string dir = scratch_dir("kill9"), file = dir + "/sweep.toml";
  write_text(file, sweep_text("[grid]\nwalls.floor.vibration.frequency = [8.0, 12.0]\n"
                              "classes.fines.diameter = [0.00117, 0.0014]\n"));
  const std::string whole = dir + "/whole", parts = dir + "/parts";
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", whole, "--jobs", "2", "--quiet"}, dir + "/log0"), 0)
      << read_text(dir + "/log0");

  // one case at a time; kill -9 the sweep while its second case runs
  const pid_t pid = start_sievelab({"sweep", file, "--out", parts, "--jobs", "1"}, dir + "/log1");
  ASSERT_TRUE(wait_for([&] { return done_cases(parts) >= 1; }, 120)) << read_text(dir + "/log1");
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  kill(pid, SIGKILL);
  EXPECT_EQ(wait_exit(pid), 128 + SIGKILL);
  const int done_at_kill = done_cases(parts);
  ASSERT_GE(done_at_kill, 1);
  ASSERT_LT(done_at_kill, 4) << "the sweep ended before it was killed: nothing was resumed";
  EXPECT_FALSE(fs::exists(parts + "/results.csv"));  // it never got to the table

  // the rerun waits for the killed sweep's child (sent SIGINT by the kernel) and finishes the rest
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", parts, "--jobs", "2"}, dir + "/log2"), 0) << read_text(dir + "/log2");
  // it found the cases done before the kill (and maybe the one the killed sweep's child was finishing)
  const std::string log2 = read_text(dir + "/log2");
  std::smatch found;
  ASSERT_TRUE(std::regex_search(log2, found, std::regex(R"(: (\d) done, (\d) to run)"))) << log2;
  EXPECT_GE(std::stoi(found[1]), done_at_kill) << log2;
  EXPECT_LT(std::stoi(found[1]), 4) << log2;
  EXPECT_EQ(std::stoi(found[1]) + std::stoi(found[2]), 4) << log2;
  expect_each_case_once(parts);
  expect_same_results(read_csv(whole + "/results.csv"), read_csv(parts + "/results.csv"));
}

TEST(SweepResume, CtrlCCheckpointsTheRunningCasesAndTheRerunResumesThem) {
  const std::string dir = scratch_dir("ctrlc"), file = dir + "/sweep.toml";
  // 1 s of simulated time per case (about a wall second), so that the interruption finds both running
  write_text(file, sweep_text("[fixed]\nscene.duration = 1.0\n"
                              "[grid]\nwalls.floor.vibration.frequency = [8.0, 12.0]\n"));
  const std::string whole = dir + "/whole", parts = dir + "/parts";
  const pid_t ref = start_sievelab({"sweep", file, "--out", whole, "--jobs", "2", "--quiet"}, dir + "/log0");

  const pid_t pid = start_sievelab({"sweep", file, "--out", parts, "--jobs", "2"}, dir + "/log1");
  // both children running, with their SIGINT handler in place (the checkpoint on Ctrl-C): /proc tells
  ASSERT_TRUE(wait_for([&] { return cases_whose_child_catches_sigint(parts, "run") == 2; }, 60)) << read_text(dir + "/log1");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130) << read_text(dir + "/log1");
  EXPECT_NE(read_text(dir + "/log1").find("interrupted; run the same command again"), std::string::npos);
  const Csv stopped = read_csv(parts + "/results.csv");
  ASSERT_EQ(stopped.rows.size(), 2u);
  for (const auto& r : stopped.rows) {
    EXPECT_EQ(r.at("status"), "interrupted");
    EXPECT_TRUE(fs::exists(parts + "/cases/" + r.at("case_id") + "/checkpoint.svl"));
  }

  ASSERT_EQ(run_sievelab({"sweep", file, "--out", parts, "--jobs", "2"}, dir + "/log2"), 0) << read_text(dir + "/log2");
  EXPECT_NE(read_text(dir + "/log2").find("2 to run (2 from their checkpoints)"), std::string::npos) << read_text(dir + "/log2");
  for (const auto& r : stopped.rows) {
    const nlohmann::json rec = read_json(parts + "/cases/" + r.at("case_id") + "/sweep_case.json");
    EXPECT_TRUE(rec["resumed"].get<bool>());
    EXPECT_EQ(rec["command"].back(), "--resume");
  }
  ASSERT_EQ(wait_exit(ref), 0) << read_text(dir + "/log0");
  expect_each_case_once(parts);
  expect_same_results(read_csv(whole + "/results.csv"), read_csv(parts + "/results.csv"));
}

// A batched sweep stopped with Ctrl-C while its batch runs: the batch checkpoints (in its first case's
// folder, with every case of the batch), and the rerun resumes the batch as it was (`sievelab batch
// --resume`): every case once, the table that of an uninterrupted batched sweep.
TEST(SweepResume, CtrlCCheckpointsARunningBatchAndTheRerunResumesIt) {
  const std::string dir = scratch_dir("ctrlc-batch"), file = dir + "/sweep.toml";
  write_text(file, sweep_text("[fixed]\nscene.duration = 1.0\n"
                              "[grid]\nwalls.floor.vibration.frequency = [8.0, 12.0]\n"));
  const std::string whole = dir + "/whole", parts = dir + "/parts";
  const pid_t ref = start_sievelab({"sweep", file, "--out", whole, "--batch", "2", "--quiet"}, dir + "/log0");

  const pid_t pid = start_sievelab({"sweep", file, "--out", parts, "--batch", "2"}, dir + "/log1");
  // the batch's one child running, with its SIGINT handler in place
  ASSERT_TRUE(wait_for([&] { return cases_whose_child_catches_sigint(parts, "batch") == 2; }, 60)) << read_text(dir + "/log1");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130) << read_text(dir + "/log1");
  const Csv stopped = read_csv(parts + "/results.csv");
  ASSERT_EQ(stopped.rows.size(), 2u);
  int checkpoints = 0;
  for (const auto& r : stopped.rows) {
    EXPECT_NE(r.at("status"), "done");
    checkpoints += fs::exists(parts + "/cases/" + r.at("case_id") + "/checkpoint.svl") ? 1 : 0;
  }
  ASSERT_EQ(checkpoints, 1);  // the batch's, in its first case's folder

  ASSERT_EQ(run_sievelab({"sweep", file, "--out", parts, "--batch", "2"}, dir + "/log2"), 0) << read_text(dir + "/log2");
  for (const auto& r : stopped.rows) {
    const nlohmann::json rec = read_json(parts + "/cases/" + r.at("case_id") + "/sweep_case.json");
    EXPECT_TRUE(rec["resumed"].get<bool>());
    EXPECT_EQ(rec["command"].at(1), "batch");
    EXPECT_EQ(rec["command"].back(), "--resume");
  }
  ASSERT_EQ(wait_exit(ref), 0) << read_text(dir + "/log0");
  expect_each_case_once(parts);
  expect_same_results(read_csv(whole + "/results.csv"), read_csv(parts + "/results.csv"));
}
