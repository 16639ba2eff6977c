// Whole sweeps through the sievelab executable over the tiny test scene: the results table (rows, columns,
// values against each case's summary.json, CSV and HDF5 alike), a rerun that finds everything done, the
// manifest refusing a changed sweep, --collect-only, and a failed case that is recorded and stops nothing.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <algorithm>
#include <map>
#include <set>
#include <optional>
#include <chrono>
#include <thread>

#include "core/io/hdf5_util.hpp"
#include "core/sweep/child_process.hpp"
#include "sweep_test_util.hpp"

using namespace sievelab::sweep::test;
namespace hdf5 = sievelab::hdf5;

namespace {

std::vector<double> h5_numbers(const std::string& file, const std::string& name) {
  hdf5::QuietErrors quiet;
  const hdf5::Handle f = hdf5::open_file_readonly(file);
  const hdf5::Handle ds = hdf5::open_dataset(f.get(), name);
  std::vector<double> v(static_cast<std::size_t>(hdf5::dataset_shape(ds.get()).at(0)));
  hdf5::read_dataset(ds.get(), v.data());
  return v;
}

std::vector<std::string> h5_text(const std::string& file, const std::string& name) {
  hdf5::QuietErrors quiet;
  const hdf5::Handle f = hdf5::open_file_readonly(file);
  const hdf5::Handle ds = hdf5::open_dataset(f.get(), name);
  const std::size_t n = static_cast<std::size_t>(hdf5::dataset_shape(ds.get()).at(0));
  std::vector<char*> p(n, nullptr);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  EXPECT_GE(H5Dread(ds.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()), 0) << name;
  std::vector<std::string> out;
  for (char* s : p) out.push_back(s ? s : "");
  const hid_t space = H5Dget_space(ds.get());
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, p.data());
  H5Sclose(space);
  H5Tclose(type);
  return out;
}

std::vector<fs::file_time_type> summary_times(const std::string& out, const nlohmann::json& manifest) {
  std::vector<fs::file_time_type> t;
  for (const auto& c : manifest["cases"]) t.push_back(fs::last_write_time(out + "/cases/" + c["id"].get<std::string>() + "/summary.json"));
  return t;
}

}  // namespace

TEST(SweepRun, TableHasOneRowPerCaseWithParametersAndResults) {
  const std::string dir = scratch_dir("table"), file = dir + "/sweep.toml", out = dir + "/out";
  const std::string body =
      "[grid]\nwalls.floor.vibration.frequency = [10.0, 20.0]\n"
      "[[case]]\nlabel = \"fine\"\n"
      "[[case]]\nlabel = \"coarser\"\nclasses.fines.diameter = 0.0015\n";
  write_text(file, sweep_text(body));
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", out, "--jobs", "2", "--quiet"}, dir + "/log1"), 0) << read_text(dir + "/log1");

  const nlohmann::json manifest = read_json(out + "/sweep.json");
  ASSERT_EQ(manifest["cases"].size(), 4u);
  const Csv csv = read_csv(out + "/results.csv");
  const std::vector<std::string> first = {"case_index", "case_id", "repeat", "status", "error",
                                          "param.walls.floor.vibration.frequency", "param.label",
                                          "param.classes.fines.diameter"};
  ASSERT_GE(csv.header.size(), first.size());
  EXPECT_EQ(std::vector<std::string>(csv.header.begin(), csv.header.begin() + 8), first);
  const std::set<std::string> columns(csv.header.begin(), csv.header.end());
  for (const char* key : {"vp", "n_passed", "fraction_passed", "steps", "er_cm2_per_s", "residence_time_s.mean",
                          "classes.fines", "backend"})
    EXPECT_TRUE(columns.count(key)) << key;
  for (const std::string& c : csv.header) {
    EXPECT_NE(c.rfind("parameters.", 0), 0u) << c;  // the whole scene is not a column
    EXPECT_NE(c.rfind("outputs.", 0), 0u) << c;
  }
  ASSERT_EQ(csv.rows.size(), 4u);
  const std::vector<double> h5_vp = h5_numbers(out + "/results.h5", "table/vp");
  const std::vector<std::string> h5_ids = h5_text(out + "/results.h5", "text/case_id");
  const std::vector<double> h5_freq = h5_numbers(out + "/results.h5", "table/param.walls.floor.vibration.frequency");
  ASSERT_EQ(h5_vp.size(), 4u);
  const std::vector<std::string> labels = {"fine", "coarser", "fine", "coarser"};
  const std::vector<double> freq = {10, 10, 20, 20}, dfine = {0.00117, 0.0015, 0.00117, 0.0015};
  std::set<double> vps;
  for (std::size_t r = 0; r < 4; ++r) {
    const auto& row = csv.rows[r];
    const std::string id = manifest["cases"][r]["id"];
    EXPECT_EQ(row.at("case_id"), id);
    EXPECT_EQ(h5_ids[r], id);
    EXPECT_EQ(row.at("case_index"), std::to_string(r));
    EXPECT_EQ(row.at("status"), "done");
    EXPECT_EQ(row.at("param.label"), labels[r]);
    EXPECT_EQ(std::stod(row.at("param.walls.floor.vibration.frequency")), freq[r]);
    EXPECT_EQ(h5_freq[r], freq[r]);
    EXPECT_EQ(std::stod(row.at("param.classes.fines.diameter")), dfine[r]);  // base value where not given
    const nlohmann::json summary = read_json(out + "/cases/" + id + "/summary.json");
    // the overrides reached the case's scene
    EXPECT_EQ(summary["parameters"]["walls"]["floor"]["vibration"]["frequency"].get<double>(), freq[r]);
    EXPECT_EQ(summary["parameters"]["classes"]["fines"]["diameter"].get<double>(), dfine[r]);
    // the table holds the summary's values exactly
    EXPECT_EQ(std::stod(row.at("vp")), summary["vp"].get<double>());
    EXPECT_EQ(h5_vp[r], summary["vp"].get<double>());
    EXPECT_EQ(row.at("n_passed"), summary["n_passed"].dump());
    EXPECT_EQ(std::stod(row.at("residence_time_s.mean")), summary["residence_time_s"]["mean"].get<double>());
    vps.insert(summary["vp"].get<double>());
  }
  EXPECT_GT(vps.size(), 1u);  // the parameters change the result: the cases are not one run four times

  // a rerun finds every case done and runs nothing
  const auto times = summary_times(out, manifest);
  const std::string table = read_text(out + "/results.csv");
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", out, "--quiet"}, dir + "/log2"), 0) << read_text(dir + "/log2");
  EXPECT_EQ(summary_times(out, manifest), times);
  EXPECT_EQ(read_text(out + "/results.csv"), table);

  // --collect-only rebuilds the same table
  fs::remove(out + "/results.csv");
  fs::remove(out + "/results.h5");
  ASSERT_EQ(run_sievelab({"sweep", "--collect-only", out}, dir + "/log3"), 0) << read_text(dir + "/log3");
  EXPECT_EQ(read_text(out + "/results.csv"), table);
  EXPECT_EQ(h5_numbers(out + "/results.h5", "table/vp"), h5_vp);

  // a sweep file changed in its comments only is the same sweep; changed cases are refused, untouched
  write_text(file, "# the same cases\n" + sweep_text(body));
  EXPECT_EQ(run_sievelab({"sweep", file, "--out", out, "--quiet"}, dir + "/log4"), 0) << read_text(dir + "/log4");
  const std::string manifest_text = read_text(out + "/sweep.json");
  std::string changed = body;
  changed.replace(changed.find("20.0"), 4, "25.0");
  write_text(file, sweep_text(changed));
  EXPECT_EQ(run_sievelab({"sweep", file, "--out", out, "--quiet"}, dir + "/log5"), 1);
  const std::string refused = read_text(dir + "/log5");
  EXPECT_NE(refused.find("holds the sweep of " + file + ", whose case " + manifest["cases"][2]["id"].get<std::string>()),
            std::string::npos)
      << refused;
  EXPECT_NE(refused.find("give the changed sweep a new --out"), std::string::npos) << refused;
  EXPECT_EQ(read_text(out + "/sweep.json"), manifest_text);
  EXPECT_EQ(summary_times(out, manifest), times);
}

TEST(SweepRun, DryRunPrintsTheCasesAndWritesNothing) {
  const std::string dir = scratch_dir("dry"), file = dir + "/sweep.toml", out = dir + "/out";
  write_text(file, sweep_text("[grid]\nA_over_D = [0.05, 0.1]\n[derived]\n"
                              "walls.floor.vibration.amplitude = \"A_over_D * classes.bed.diameter\"\n"));
  ASSERT_EQ(run_sievelab({"sweep", file, "--dry-run", "--out", out}, dir + "/log"), 0);
  const std::string log = read_text(dir + "/log");
  EXPECT_NE(log.find("2 cases = (grid 2)"), std::string::npos) << log;
  EXPECT_NE(log.find("  A_over_D=0.1, walls.floor.vibration.amplitude=0.00117\n"), std::string::npos) << log;
  EXPECT_NE(log.find("the scenes of all 2 cases load; nothing was run (--dry-run)"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
  // a bad sweep: a clear error, exit 1, no folder
  write_text(file, sweep_text("[grid]\nwalls.floor.vibration.amplitud = [0.001]\n"));
  EXPECT_EQ(run_sievelab({"sweep", file, "--out", out}, dir + "/log2"), 1);
  EXPECT_NE(read_text(dir + "/log2").find("sievelab: error: " + file + ":6: grid.walls.floor.vibration.amplitud[0]: case 0000-"),
            std::string::npos)
      << read_text(dir + "/log2");
  EXPECT_FALSE(fs::exists(out));
}

TEST(SweepRun, AFailedCaseIsRecordedAndDoesNotStopTheOthers) {
  const std::string dir = scratch_dir("failed"), file = dir + "/sweep.toml", out = dir + "/out";
  // 5000 fines do not fit their insertion region: `sievelab run` fails at the start of that case
  write_text(file, sweep_text("[[case]]\nlabel = \"a\"\n"
                              "[[case]]\nlabel = \"too many fines\"\nclasses.fines.count = 5000\n"
                              "[[case]]\nlabel = \"c\"\nwalls.floor.vibration.frequency = 20.0\n"));
  // one process a case (--batch 1: a GPU build batches by default; the batched sweep is checked below)
  EXPECT_EQ(run_sievelab({"sweep", file, "--out", out, "--jobs", "1", "--batch", "1", "--quiet"}, dir + "/log1"), 3)
      << read_text(dir + "/log1");
  const Csv csv = read_csv(out + "/results.csv");
  ASSERT_EQ(csv.rows.size(), 3u);
  EXPECT_EQ(csv.rows[0].at("status"), "done");
  EXPECT_EQ(csv.rows[1].at("status"), "failed");
  EXPECT_EQ(csv.rows[2].at("status"), "done");  // ran after the failure
  EXPECT_NE(csv.rows[1].at("error").find("insert.fines.region: placed"), std::string::npos) << csv.rows[1].at("error");
  EXPECT_NE(csv.rows[1].at("error").find("found no free place"), std::string::npos);
  EXPECT_EQ(csv.rows[1].at("vp"), "");
  EXPECT_NE(csv.rows[2].at("vp"), "");
  const nlohmann::json failed = read_json(out + "/failed.json");
  ASSERT_EQ(failed.size(), 1u);
  const std::string id = failed[0]["id"];
  EXPECT_EQ(id, csv.rows[1].at("case_id"));
  EXPECT_EQ(failed[0]["exit_code"], 1);
  EXPECT_EQ(failed[0]["params"]["classes.fines.count"], 5000);
  EXPECT_NE(failed[0]["log_tail"].get<std::string>().find("sievelab: error:"), std::string::npos);

  // a rerun leaves it alone; --retry-failed runs it again from an empty folder
  const std::string marker = out + "/cases/" + id + "/marker";
  write_text(marker, "x");
  EXPECT_EQ(run_sievelab({"sweep", file, "--out", out, "--batch", "1", "--quiet"}, dir + "/log2"), 3);
  EXPECT_TRUE(fs::exists(marker));
  EXPECT_EQ(run_sievelab({"sweep", file, "--out", out, "--batch", "1", "--quiet", "--retry-failed"}, dir + "/log3"), 3);
  EXPECT_FALSE(fs::exists(marker));
  EXPECT_TRUE(fs::exists(out + "/cases/" + id + "/case_failed.json"));
  EXPECT_EQ(read_csv(out + "/results.csv").rows[1].at("status"), "failed");

  // batched (a GPU build's default): the case that cannot be set up is taken out of its batch before the
  // start, and its batch-mates run
  const std::string outb = dir + "/out_batched";
  EXPECT_EQ(run_sievelab({"sweep", file, "--out", outb, "--batch", "3", "--quiet"}, dir + "/log4"), 3) << read_text(dir + "/log4");
  const Csv batched = read_csv(outb + "/results.csv");
  ASSERT_EQ(batched.rows.size(), 3u);
  EXPECT_EQ(batched.rows[0].at("status"), "done");
  EXPECT_EQ(batched.rows[1].at("status"), "failed");
  EXPECT_EQ(batched.rows[2].at("status"), "done");
  EXPECT_NE(batched.rows[1].at("error").find("before the start"), std::string::npos) << batched.rows[1].at("error");
  EXPECT_NE(batched.rows[1].at("error").find("found no free place"), std::string::npos) << batched.rows[1].at("error");
  const nlohmann::json failed_b = read_json(outb + "/failed.json");
  ASSERT_EQ(failed_b.size(), 1u);
  EXPECT_NE(failed_b[0]["log_tail"].get<std::string>().find("sievelab batch: case 1 failed"), std::string::npos)
      << failed_b[0]["log_tail"];  // the batch's log
}

TEST(SweepFile, BaseSceneIsRelativeToTheSweepFile) {
  const std::string dir = scratch_dir("relative");
  fs::create_directories(dir + "/sweeps");
  fs::copy_file(tiny_scene(), dir + "/base.toml");
  write_text(dir + "/sweeps/s.toml", "[sweep]\nbase = \"../base.toml\"\n[grid]\nwalls.floor.vibration.frequency = [10.0]\n");
  const std::string log = dir + "/log";
  // run from another folder: the base is found next to the sweep file, not in the working folder
  ASSERT_EQ(run_sievelab({"sweep", dir + "/sweeps/s.toml", "--dry-run"}, log), 0) << read_text(log);
  EXPECT_NE(read_text(log).find("base scene: " + dir + "/base.toml"), std::string::npos) << read_text(log);
}

// --batch: cases that can share a world run batched in one `sievelab batch` process (docs/batching.md),
// cases that cannot (another fines size: another time step) in other jobs; the table is the same as
// that of the cases run one by one, bit for bit on Serial (the backend column says which ran).
TEST(SweepRun, BatchedCasesGiveTheTableOfCasesRunOneByOne) {
  const std::string dir = scratch_dir("batched"), file = dir + "/sweep.toml";
  const std::string body =
      "[grid]\nwalls.floor.vibration.frequency = [10.0, 15.0, 20.0]\nclasses.fines.diameter = [0.00117, 0.0015]\n";
  write_text(file, sweep_text(body));
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", dir + "/one", "--batch", "1", "--quiet"}, dir + "/log1"), 0)
      << read_text(dir + "/log1");
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", dir + "/batched", "--batch", "8", "--jobs", "1", "--quiet"}, dir + "/log2"), 0)
      << read_text(dir + "/log2");
  // two batches of three (one per fines size), no case run alone
  int lists = 0;
  for (const auto& e : fs::directory_iterator(dir + "/batched/batches")) {
    if (e.path().extension() != ".cases") continue;
    ++lists;
    std::istringstream in(read_text(e.path().string()));
    std::string line;
    int n = 0;
    while (std::getline(in, line)) ++n;
    EXPECT_EQ(n, 3) << e.path();
  }
  EXPECT_EQ(lists, 2);
  const Csv a = read_csv(dir + "/one/results.csv"), b = read_csv(dir + "/batched/results.csv");
  ASSERT_EQ(a.rows.size(), 6u);
  ASSERT_EQ(b.rows.size(), 6u);
  for (std::size_t r = 0; r < 6; ++r) {
    EXPECT_EQ(b.rows[r].at("status"), "done");
    EXPECT_EQ(b.rows[r].at("batch.scenes"), "3");
    for (const char* key : {"case_id", "param.walls.floor.vibration.frequency", "param.classes.fines.diameter", "steps",
                            "n_inserted", "dt_s"})
      EXPECT_EQ(a.rows[r].at(key), b.rows[r].at(key)) << key << " row " << r;
    if (a.rows[r].at("backend") != "Serial") continue;  // elsewhere: round-off in the trajectories
    for (const char* key : {"vp", "fraction_passed", "n_passed", "n_removed", "er_cm2_per_s", "kinetic_energy_J"})
      EXPECT_EQ(a.rows[r].at(key), b.rows[r].at(key)) << key << " row " << r;
  }
}

// Cases that differ only in the fines size share a batch when the sizes are within --batch-size-spread
// (sorted by size, largest first): 1.9 mm alone (1.9/1.3 = 1.46 > 1.2), 1.3 mm with 1.17 mm (1.11); the
// shared batch runs at the time step of its smallest fines.
TEST(SweepRun, NearbySizesShareABatch) {
  const std::string dir = scratch_dir("size_spread"), file = dir + "/sweep.toml", out = dir + "/out";
  const std::string body =
      "[grid]\nwalls.floor.vibration.frequency = [10.0, 15.0]\nclasses.fines.diameter = [0.0019, 0.0013, 0.00117]\n";
  write_text(file, sweep_text(body));
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", out, "--batch", "8", "--batch-size-spread", "1.2", "--jobs", "1",
                          "--quiet"}, dir + "/log"), 0)
      << read_text(dir + "/log");
  std::vector<int> lines;
  for (const auto& e : fs::directory_iterator(out + "/batches")) {
    if (e.path().extension() != ".cases") continue;
    std::istringstream in(read_text(e.path().string()));
    std::string line;
    int n = 0;
    while (std::getline(in, line)) ++n;
    lines.push_back(n);
  }
  std::sort(lines.begin(), lines.end());
  EXPECT_EQ(lines, (std::vector<int>{2, 4}));
  const Csv t = read_csv(out + "/results.csv");
  ASSERT_EQ(t.rows.size(), 6u);
  std::map<std::string, std::set<std::string>> dt_by_size;
  for (const auto& r : t.rows) {
    EXPECT_EQ(r.at("status"), "done");
    dt_by_size[r.at("param.classes.fines.diameter")].insert(r.at("dt_s"));
  }
  ASSERT_EQ(dt_by_size.size(), 3u);
  for (const auto& [size, dts] : dt_by_size) EXPECT_EQ(dts.size(), 1u) << size;
  // 1.3 mm ran with 1.17 mm, at its step; 1.9 mm at its own, larger one
  EXPECT_EQ(*dt_by_size["0.0013"].begin(), *dt_by_size["0.00117"].begin());
  EXPECT_GT(std::stod(*dt_by_size["0.0019"].begin()), std::stod(*dt_by_size["0.00117"].begin()));
}

// --limit runs a chunk of the cases still to run (in case order); the next run finishes the rest.
TEST(SweepRun, LimitRunsAChunkAndTheRerunTheRest) {
  const std::string dir = scratch_dir("limit"), file = dir + "/sweep.toml", out = dir + "/out";
  write_text(file, sweep_text("[grid]\nwalls.floor.vibration.frequency = [10.0, 15.0, 20.0]\n"));
  auto done = [&]() {
    int n = 0;
    for (const auto& r : read_csv(out + "/results.csv").rows) n += r.at("status") == "done";
    return n;
  };
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", out, "--limit", "2", "--quiet"}, dir + "/log1"), 0) << read_text(dir + "/log1");
  EXPECT_EQ(done(), 2);
  EXPECT_EQ(read_csv(out + "/results.csv").rows.size(), 3u);
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", out, "--quiet"}, dir + "/log2"), 0) << read_text(dir + "/log2");
  EXPECT_EQ(done(), 3);
}

// A chunk of a batched sweep runs whole batches: the grid puts the two fines sizes in alternate cases, and
// --limit 2 --batch 2 runs the two cases of one size together (one batch) rather than one case of each
// size (two runs, neither filling anything).
TEST(SweepRun, ALimitedChunkRunsWholeBatches) {
  const std::string dir = scratch_dir("limit-batches"), file = dir + "/sweep.toml", out = dir + "/out";
  write_text(file, sweep_text("[grid]\nwalls.floor.vibration.frequency = [10.0, 15.0]\nclasses.fines.diameter = [0.00117, 0.0015]\n"));
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", out, "--batch", "2", "--jobs", "1", "--limit", "2", "--quiet"}, dir + "/log1"), 0)
      << read_text(dir + "/log1");
  const Csv csv = read_csv(out + "/results.csv");
  ASSERT_EQ(csv.rows.size(), 4u);
  ASSERT_NE(csv.rows[0].at("param.classes.fines.diameter"), csv.rows[1].at("param.classes.fines.diameter"));
  std::set<std::string> sizes;
  int done = 0;
  for (const auto& r : csv.rows) {
    if (r.at("status") != "done") continue;
    ++done;
    sizes.insert(r.at("param.classes.fines.diameter"));
    EXPECT_EQ(r.at("batch.scenes"), "2");
  }
  EXPECT_EQ(done, 2);
  EXPECT_EQ(sizes.size(), 1u);
}

// --active runs the design in rounds: a maximin start of --initial cases, then --per-round cases a round
// chosen by the GPR, until --max-cases; the rounds are logged in DIR/active.json, the table has every case
// (the others not run), and a rerun continues from the cases done instead of starting over.
TEST(SweepRun, ActiveRoundsRunTheChosenCasesOnly) {
  const std::string dir = scratch_dir("active"), file = dir + "/sweep.toml", out = dir + "/out";
  write_text(file, sweep_text("[grid]\nwalls.floor.vibration.frequency = [10.0, 12.0, 15.0, 18.0]\n"
                              "walls.floor.vibration.amplitude = [0.0005, 0.00075, 0.001]\n"));
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", out, "--active", "kinetic_energy_J", "--initial", "4", "--per-round", "2",
                          "--max-cases", "8", "--quiet"},
                         dir + "/log1"),
            0)
      << read_text(dir + "/log1");
  auto done = [&]() {
    int n = 0;
    for (const auto& r : read_csv(out + "/results.csv").rows) n += r.at("status") == "done";
    return n;
  };
  EXPECT_EQ(read_csv(out + "/results.csv").rows.size(), 12u);
  EXPECT_EQ(done(), 8);
  const nlohmann::json log = read_json(out + "/active.json");
  ASSERT_EQ(log["rounds"].size(), 4u);  // 4 (maximin), 2, 2, then the stop
  EXPECT_EQ(log["rounds"][0]["design"], "maximin");
  EXPECT_EQ(log["rounds"][0]["picked"].size(), 4u);
  EXPECT_EQ(log["rounds"][1]["design"], "active");
  EXPECT_EQ(log["rounds"][1]["picked"].size(), 2u);
  EXPECT_TRUE(log["rounds"][1].contains("estimate"));
  EXPECT_EQ(log["stopped"], "--max-cases reached");
  EXPECT_EQ(log["features"].size(), 2u);
  // a rerun with a larger budget continues: two more cases, not eight
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", out, "--active", "kinetic_energy_J", "--initial", "4", "--per-round", "2",
                          "--max-cases", "10", "--quiet"},
                         dir + "/log2"),
            0)
      << read_text(dir + "/log2");
  EXPECT_EQ(done(), 10);
  EXPECT_EQ(read_json(out + "/active.json")["rounds"][0]["cases_done"], 8);
  // a key the summaries lack is an error naming it
  EXPECT_NE(run_sievelab({"sweep", file, "--out", out, "--active", "no_such_key", "--max-cases", "11", "--quiet"}, dir + "/log3"), 0);
  EXPECT_NE(read_text(dir + "/log3").find("no key 'no_such_key'"), std::string::npos) << read_text(dir + "/log3");
}

// A sweep's children execute the binary the sweep started with (/proc/self/exe), whatever file now has its
// name: a rebuild during a sweep used to make every later case fail ("cannot execute ... (deleted)").
TEST(ChildProcess, ExecPathRunsThisBinaryWhateverArgv0Says) {
  namespace sw = sievelab::sweep;
  sw::ChildCommand c;
  c.argv = {"/nonexistent/sievelab", "--gtest_list_tests", "--gtest_filter=ChildProcess.*"};
  c.exec_path = "/proc/self/exe";
  c.log = scratch_dir("exec-self") + "/log";
  const pid_t pid = sw::spawn(c);
  std::optional<sw::ExitStatus> st;
  for (int k = 0; k < 600 && !st; ++k) {
    st = sw::poll(pid);
    if (!st) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(st.has_value());
  EXPECT_TRUE(st->ok()) << st->str() << ": " << read_text(c.log);
  EXPECT_NE(read_text(c.log).find("ExecPathRunsThisBinaryWhateverArgv0Says"), std::string::npos) << read_text(c.log);
}
