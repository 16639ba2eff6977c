// `mpirun -np 2 sievelab sweep ...` on this host: the two ranks share the cases (each runs some, none runs
// one twice) and rank 0 writes one table holding every case, the same as a sweep without MPI. Built only
// with SIEVELAB_ENABLE_MPI.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "sweep_test_util.hpp"

using namespace sievelab::sweep::test;

TEST(SweepMpi, TwoRanksShareTheCasesAndRankZeroWritesOneTable) {
  // CI runs as root, which Open MPI refuses unless told
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  const std::string dir = scratch_dir("mpi"), file = dir + "/sweep.toml", out = dir + "/out";
  write_text(file, sweep_text("[grid]\nwalls.floor.vibration.frequency = [8.0, 12.0]\n"
                              "classes.fines.diameter = [0.00117, 0.0014]\n"));
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", out, "--jobs", "1"}, dir + "/log",
                         {SIEVELAB_MPIEXEC, "-np", "2", "--oversubscribe"}),
            0)
      << read_text(dir + "/log");
  const std::string log = read_text(dir + "/log");
  EXPECT_NE(log.find("1 job per rank on 2 ranks"), std::string::npos) << log;

  const nlohmann::json m = read_json(out + "/sweep.json");
  ASSERT_EQ(m["cases"].size(), 4u);
  std::multiset<int> ranks;
  for (const auto& c : m["cases"]) {
    const std::string cd = out + "/cases/" + c["id"].get<std::string>();
    EXPECT_TRUE(fs::exists(cd + "/summary.json"));
    ranks.insert(read_json(cd + "/sweep_case.json")["rank"].get<int>());
  }
  EXPECT_EQ(ranks, (std::multiset<int>{0, 0, 1, 1}));  // round-robin over the 4 cases

  const Csv csv = read_csv(out + "/results.csv");
  ASSERT_EQ(csv.rows.size(), 4u);
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_EQ(csv.rows[r].at("case_id"), m["cases"][r]["id"]);
    EXPECT_EQ(csv.rows[r].at("status"), "done");
    const nlohmann::json s = read_json(out + "/cases/" + csv.rows[r].at("case_id") + "/summary.json");
    EXPECT_EQ(std::stod(csv.rows[r].at("vp")), s["vp"].get<double>());
  }

  // without MPI the same sweep makes the same table (wall-clock columns aside)
  const std::string plain = dir + "/plain";
  ASSERT_EQ(run_sievelab({"sweep", file, "--out", plain, "--jobs", "2", "--quiet"}, dir + "/log2"), 0);
  const Csv other = read_csv(plain + "/results.csv");
  ASSERT_EQ(other.header, csv.header);
  for (std::size_t r = 0; r < 4; ++r)
    for (const std::string& c : csv.header)
      if (c != "wall_time_s" && c != "particle_steps_per_s" && csv.rows[r].at("backend") == "Serial") {
        EXPECT_EQ(csv.rows[r].at(c), other.rows[r].at(c)) << c;
      }
}
