// Packing scenes (TOML) and the packing driver: unknown keys are errors naming the key, the shipped scenes parse,
// a small packing is reproducible per seed and plausible, and the validated-range policy decides the contact
// model of each pair type (exact solver with a warning outside the table's range, refusal outside the solver's).
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/superellipse/pack_scene.hpp"
#include "core/superellipse/packing.hpp"
#include "tests/common/backend.hpp"
#include "tests/common/source_paths.hpp"

namespace se = sievelab::superellipse;

namespace {

std::string error_of(const std::string& text) {
  try {
    se::parse_pack_scene(text, "scene.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

se::PackSpec small_spec(std::uint64_t seed) {
  se::PackSpec s;
  s.species = {se::PackSpecies{2.0, 1.5, 1.0}};
  s.seed = seed;
  s.width = 6.0;
  s.fill_height = 16.0;
  s.target_height = 6.0;
  s.dt = 2e-5;
  s.min_time = 0.1;
  s.max_time = 0.2;
  s.check_interval = 0.01;
  s.discard = 1.0;
  s.pixel = 0.02;
  return s;
}

std::string table_dir() {
  const auto d = std::filesystem::temp_directory_path() / "sievelab_se_pack_tables";
  std::filesystem::create_directories(d);
  return d.string();
}

}  // namespace

TEST(SuperellipsePackScene, UnknownKeyIsAnErrorNamingKeyAndLine) {
  const std::string e = error_of("[pack]\nmodel = \"table\"\n[box]\nheigth = 3\n");
  EXPECT_NE(e.find("scene.toml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("'box.heigth'"), std::string::npos) << e;
  const std::string top = error_of("[boxes]\nwidth = 3\n");
  EXPECT_NE(top.find("'boxes'"), std::string::npos) << top;
  const std::string shape = error_of("[[shape]]\neta = 2\nalfa = 1.5\n");
  EXPECT_NE(shape.find("'shape.alfa'"), std::string::npos) << shape;
}

TEST(SuperellipsePackScene, BadValuesNameTheirKey) {
  EXPECT_NE(error_of("[pack]\nmodel = \"fast\"\n").find("pack.model"), std::string::npos);
  EXPECT_NE(error_of("[[shape]]\neta = 0.8\n").find("shape.eta"), std::string::npos);
  EXPECT_NE(error_of("[material]\nmu = \"high\"\n").find("material.mu"), std::string::npos);
  EXPECT_NE(error_of("[[shape]]\neta = 2\nfraction = 0.4\n").find("shape.fraction"), std::string::npos);
  EXPECT_NE(error_of("[pack]\ntable_beyond_validated_range = \"yes\"\n").find("pack.table_beyond_validated_range"),
            std::string::npos);
  EXPECT_EQ(error_of("[material]\nmu = 0.5\n[[shape]]\neta = 2.5\nalpha = 2\n"), "");
  EXPECT_EQ(error_of("[pack]\ntable_beyond_validated_range = true\n"), "");
}

TEST(SuperellipsePackScene, ShippedScenesParse) {
  const std::string dir = std::string(SIEVELAB_SCENARIOS_DIR) + "/superellipse/";
  const se::PackSpec t = se::load_pack_scene(dir + "packing_table7_3.toml");
  EXPECT_DOUBLE_EQ(t.width, 30.0);
  EXPECT_DOUBLE_EQ(t.fill_height, 150.0);
  EXPECT_DOUBLE_EQ(t.youngs_modulus, 1e7);
  const se::PackSpec m = se::load_pack_scene(dir + "binary_mixture_fig7_15.toml");
  ASSERT_EQ(m.species.size(), 2u);
  EXPECT_DOUBLE_EQ(m.species[0].eta, 3.0);
  EXPECT_DOUBLE_EQ(m.species[1].alpha, 3.0);
  EXPECT_NO_THROW(se::load_pack_scene(dir + "packing_reduced.toml"));
}

TEST(SuperellipsePacking, GeneratedParticlesDoNotOverlap) {
  se::PackSpec s = small_spec(5);
  const se::Shape sh = se::physical_shape(s, 0);
  const auto ps = se::generate_particles(s, {sh}, {60});
  ASSERT_EQ(ps.size(), 60u);
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = i + 1; j < ps.size(); ++j) {
      const se::ContactGeometry g = se::solve_common_normal(se::Body{sh, {ps[i].x, ps[i].y}, ps[i].theta},
                                                            se::Body{sh, {ps[j].x, ps[j].y}, ps[j].theta});
      ASSERT_TRUE(g.ok());
      EXPECT_LT(g.depth, -0.99 * s.initial_gap * s.diameter);
    }
}

// Bit for bit, also with several threads: the cell sort keeps each cell's rows in index order on every host
// backend (CellBins, kokkos_kernels/neighbor_list.hpp), so every sum runs in the same order in every run.
// On a GPU the atomics' order varies, and the pour amplifies that round-off into another arrangement of the
// same bed (on an H200, 2026-12-21: particles moved by up to 5e-4 D, packing fraction 0.8251 against 0.8257,
// coordination 4.00 against 3.86, i.e. 2.5 of ~70 contacts): there the bulk numbers must agree within what
// one particle (1/36 of the area, 0.023 in packing fraction) and a few contacts change.
TEST(SuperellipsePacking, SmallPackingReproduciblePerSeed) {
  const se::PackResult a = se::run_packing(small_spec(3), table_dir(), nullptr);
  const se::PackResult b = se::run_packing(small_spec(3), table_dir(), nullptr);
  const se::PackResult c = se::run_packing(small_spec(4), table_dir(), nullptr);
  ASSERT_EQ(a.particles.size(), b.particles.size());
  if (sievelab::test::is_host_backend()) {
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
      EXPECT_EQ(a.particles[i].x, b.particles[i].x);
      EXPECT_EQ(a.particles[i].y, b.particles[i].y);
      EXPECT_EQ(a.particles[i].theta, b.particles[i].theta);
    }
    EXPECT_EQ(a.summary["packing_fraction"], b.summary["packing_fraction"]);
    EXPECT_EQ(a.summary["coordination_number"], b.summary["coordination_number"]);
  } else {
    EXPECT_NEAR(a.summary["packing_fraction"].get<double>(), b.summary["packing_fraction"].get<double>(), 0.023);
    EXPECT_NEAR(a.summary["coordination_number"].get<double>(), b.summary["coordination_number"].get<double>(), 0.5);
  }
  EXPECT_NE(a.particles[0].x, c.particles[0].x);
  // A settled bed: dense, connected, about the target height, no failed contacts, table used.
  const double phi = a.summary["packing_fraction"].get<double>();
  EXPECT_GT(phi, 0.65);
  EXPECT_LT(phi, 0.92);
  EXPECT_GT(a.summary["coordination_number"].get<double>(), 2.5);
  EXPECT_NEAR(a.summary["bed_height_D"].get<double>(), 6.0, 2.0);
  EXPECT_EQ(a.summary["solver_failures"].get<long>(), 0);
  EXPECT_EQ(a.summary["pair_models"]["AA"].get<std::string>().rfind("table", 0), 0u);
  // Every particle is inside the box.
  for (const se::Particle2D& p : a.particles) {
    EXPECT_GT(p.x, 0.0);
    EXPECT_LT(p.x, 6.0 * 0.005);
    EXPECT_GT(p.y, 0.0);
  }
}

TEST(SuperellipsePacking, OutsideTheTableRangeUsesTheExactSolverWithAWarning) {
  se::PackSpec s = small_spec(1);
  s.species = {se::PackSpecies{5.0, 1.5, 1.0}};
  s.width = 4.0;
  s.target_height = 3.0;
  s.fill_height = 10.0;
  s.discard = 0.5;
  s.min_time = 0.0;
  s.max_time = 0.02;
  const se::PackResult r = se::run_packing(s, table_dir(), nullptr);
  EXPECT_EQ(r.summary["pair_models"]["AA"].get<std::string>().rfind("exact", 0), 0u);
  ASSERT_EQ(r.summary["warnings"].size(), 1u);
  EXPECT_NE(r.summary["warnings"][0].get<std::string>().find("eta in [1.5, 3]"), std::string::npos);
}

// Asked for (pack.table_beyond_validated_range), the table is kept outside its range (here lambda = 0.05), and
// the warning and the pair's model say so.
TEST(SuperellipsePacking, TableBeyondItsRangeOnlyWhenAskedAndWithAWarning) {
  se::PackSpec s = small_spec(1);
  s.lambda = 0.05;
  s.min_time = 0.0;
  s.max_time = 0.02;
  const se::PackResult plain = se::run_packing(s, table_dir(), nullptr);
  EXPECT_EQ(plain.summary["pair_models"]["AA"].get<std::string>().rfind("exact", 0), 0u);
  s.table_beyond_validated_range = true;
  const se::PackResult r = se::run_packing(s, table_dir(), nullptr);
  const std::string model = r.summary["pair_models"]["AA"].get<std::string>();
  EXPECT_EQ(model.rfind("table", 0), 0u) << model;
  EXPECT_NE(model.find("outside the validated range"), std::string::npos) << model;
  ASSERT_EQ(r.summary["warnings"].size(), 1u);
  const std::string w = r.summary["warnings"][0].get<std::string>();
  EXPECT_NE(w.find("lambda = 0.05"), std::string::npos) << w;
  EXPECT_NE(w.find("uses the table all the same"), std::string::npos) << w;
}

TEST(SuperellipsePacking, OutsideTheSolverRangeIsRefused) {
  se::PackSpec s = small_spec(1);
  s.species = {se::PackSpecies{12.0, 1.5, 1.0}};
  try {
    se::run_packing(s, table_dir(), nullptr);
    FAIL() << "a shape outside the solver's validated range was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("eta in [1.2, 10]"), std::string::npos) << e.what();
  }
}
