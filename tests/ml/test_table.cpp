// Table I/O: CSV and HDF5 columns, units, and the bad-input errors (missing column, non-numeric cell, NaN).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <string>

#include "ml/atomic_write.hpp"
#include "ml/error.hpp"
#include "ml/table.hpp"

using namespace sievelab::ml;

namespace {
std::string temp_file(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + "sievelab_ml_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << content;
  return path;
}
bool exists(const std::string& p) { return std::ifstream(p).good(); }
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const MlError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Table, ReadsCsvWithUnits) {
  const auto path = temp_file("a.csv", "A [mm], f [Hz],Vp\n1.5,20,0.25\n\n2,30,-1e-3\n");
  const Table t = read_csv(path);
  ASSERT_EQ(t.names, (std::vector<std::string>{"A", "f", "Vp"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"mm", "Hz", ""}));
  ASSERT_EQ(t.rows(), 2);
  // exact decimal values parsed by strtod
  EXPECT_EQ(t.values(1, 2), -1e-3);
  EXPECT_EQ(t.select({"Vp", "A"})(0, 1), 1.5);
}

TEST(Table, BadCsvCellsGiveErrorsNamingFileLineAndColumn) {
  const auto nonnum = temp_file("b.csv", "A,B\n1,2\n3,abc\n");
  EXPECT_NE(error_of([&] { read_csv(nonnum); }).find("line 3, column 'B': 'abc' is not a number"), std::string::npos);
  const auto nan = temp_file("c.csv", "A,B\n1,nan\n");
  EXPECT_NE(error_of([&] { read_csv(nan); }).find("not finite"), std::string::npos);
  const auto ragged = temp_file("d.csv", "A,B\n1,2,3\n");
  EXPECT_NE(error_of([&] { read_csv(ragged); }).find("3 cells, expected 2"), std::string::npos);
  const auto ok = temp_file("e.csv", "A,B\n1,2\n");
  const std::string missing = error_of([&] { read_csv(ok).select({"A", "C"}); });
  EXPECT_NE(missing.find("no column 'C'"), std::string::npos);
  EXPECT_NE(missing.find(ok), std::string::npos);
  EXPECT_NE(error_of([&] { read_csv("/nonexistent/x.csv"); }).find("cannot open"), std::string::npos);
}

// A sweep's results.csv (core/sweep/results_table.hpp) read for learning: only the named columns, its done
// rows only, text with commas in quotes, array elements named key[0] (not units), empty cells elsewhere.
TEST(Table, SweepResultsGiveTheDoneCasesOfTheNamedColumns) {
  const auto path = temp_file("sweep.csv",
                              "case_index,status,error,param.A,vp,hist[0],hist[1],description\n"
                              "0,done,,1.5,0.25,3,4,\"bed, vibrated\"\n"
                              "1,failed,\"overlap, 40 %\",2.5,,,,\"bed, vibrated\"\n"
                              "2,done,,3.5,0.5,5,6,\"say \"\"hi\"\"\"\n");
  const Table t = read_table(path, {"param.A", "vp", "hist[1]"});
  ASSERT_EQ(t.rows(), 2);
  EXPECT_EQ(t.skipped_rows, 1u);
  EXPECT_EQ(t.names, (std::vector<std::string>{"param.A", "vp", "hist[1]"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"", "", ""}));
  EXPECT_EQ(t.values(1, 0), 3.5);
  EXPECT_EQ(t.values(1, 2), 6.0);
  EXPECT_NE(error_of([&] { read_table(path, {"param.B"}); }).find("no column 'param.B'"), std::string::npos);
  // a table without a status column keeps every row, strictly numeric in the named columns
  const auto plain = temp_file("plain.csv", "A [mm],B,C\n1,2,x\n3,4,y\n");
  const Table p = read_table(plain, {"B", "A"});
  EXPECT_EQ(p.rows(), 2);
  EXPECT_EQ(p.units, (std::vector<std::string>{"", "mm"}));
  EXPECT_NE(error_of([&] { read_table(plain, {"C"}); }).find("'x' is not a number"), std::string::npos);
}

TEST(Table, Hdf5RoundTripKeepsValuesAndUnits) {
  Table t;
  t.names = {"d", "P1"};
  t.units = {"mm", "1/s"};
  t.values.resize(3, 2);
  t.values << 1.1, 10.0, 1.2, 20.5, 1.25, -3.0;
  const std::string path = ::testing::TempDir() + "sievelab_ml_rt_" + std::to_string(::getpid()) + ".h5";
  write_hdf5(path, t);
  const Table r = read_table(path);
  ASSERT_EQ(r.names, t.names);  // creation order is tracked by write_hdf5
  EXPECT_EQ(r.units, t.units);
  EXPECT_EQ(r.values, t.values);  // doubles stored bit for bit
  EXPECT_FALSE(exists(path + ".tmp." + std::to_string(::getpid())));
  std::remove(path.c_str());
}

TEST(Table, CsvRoundTripIsExactAt17Digits) {
  Table t;
  t.names = {"x", "y"};
  t.units = {"m", ""};
  t.values.resize(2, 2);
  t.values << 0.1, 1.0 / 3.0, -2.5e-7, 123456.789;
  const std::string path = ::testing::TempDir() + "sievelab_ml_rt_" + std::to_string(::getpid()) + ".csv";
  write_csv(path, t);
  const Table r = read_csv(path);
  EXPECT_EQ(r.values, t.values);
  EXPECT_EQ(r.units, t.units);
  std::remove(path.c_str());
}

TEST(AtomicWrite, AFailingWriterLeavesNoFile) {
  const std::string path = ::testing::TempDir() + "sievelab_ml_atomic_" + std::to_string(::getpid()) + ".csv";
  std::remove(path.c_str());
  EXPECT_THROW(write_file_atomically(path, [](std::ostream& o) {
                 o << "half,";
                 throw MlError("writer failed");
               }),
               MlError);
  EXPECT_FALSE(exists(path));
  EXPECT_FALSE(exists(path + ".tmp." + std::to_string(::getpid())));
  write_file_atomically(path, [](std::ostream& o) { o << "a\n1\n"; });
  EXPECT_EQ(read_csv(path).values(0, 0), 1.0);
  std::remove(path.c_str());
}
