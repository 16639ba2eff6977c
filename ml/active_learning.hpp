#pragma once
// Active learning over a pool of candidate cases (issue 8 §4): start from a small space-filling design,
// fit the GPR (ml/gpr.hpp), and run next the candidates where the surrogate is least sure:
//   regression (Vp): the largest predictive variance;
//   classification (choking, labels ±1 regressed by the GPR): the "straddle" score of Bryan et al.
//   (2005), 1.96 σ(x) − |μ(x)|, largest where the boundary μ = 0 is within the 95 % band.
// Several picks per round (a GPU batch) are chosen one after the other, each conditioning the next: the
// GPR's variance depends only on where the cases are, so a pick's variance is exact with the earlier
// picks added at their predicted means (the "kriging believer"; their labels are not known yet).
//
// The study (`sievelab learn active`) replays the loop on a labelled table, revealing a label only when
// the loop picks its row, and scores every round on held-out rows; it compares the learning curve with
// space-filling (maximin) designs and random designs of the same sizes: what the thesis's grids are.
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "ml/gpr.hpp"

namespace sievelab::ml {

enum class ActiveTask { regression, classification };

// Greedy maximin (farthest-point) design: `n` rows of `X` (standardised features), the first the row
// nearest the centroid, each next one the row farthest from those taken. Rows in `taken` stay taken.
std::vector<int> maximin_design(const Eigen::MatrixXd& X, int n, std::vector<int> taken = {});

// The acquisition score of every row of `candidates` under `gpr` (fitted): variance for regression,
// straddle for classification.
Eigen::VectorXd acquisition(const GaussianProcessRegressor& gpr, const Eigen::MatrixXd& candidates, ActiveTask task);

// The next `k` rows of `pool` to run, none of `labelled`, picked one after the other as described above.
// `gpr` was fitted on the labelled rows (X_l, y_l); its hyperparameters stay fixed within the round.
// `failed`: pool rows whose runs failed (a blow-up, an overlap limit). They teach the GPR nothing, so
// their region would keep its large variance and draw pick after pick; a candidate nearer to a failed
// case than to any labelled one is skipped (a nearest-neighbour guess at where runs fail), unless no
// other candidate is left.
std::vector<int> next_cases(const GaussianProcessRegressor& gpr, const Eigen::MatrixXd& X_l, const Eigen::VectorXd& y_l,
                            const Eigen::MatrixXd& pool, const std::vector<int>& labelled, int k, ActiveTask task,
                            const std::vector<int>& failed = {});

struct ActiveStudyOptions {
  ActiveTask task = ActiveTask::regression;
  int initial = 8;     // the first design (maximin)
  int per_round = 4;   // cases added per round
  int max_cases = 0;   // 0: the whole pool
  double test_fraction = 0.3;
  int repeats = 5;     // random designs averaged per size
  std::uint64_t seed = 1;
  GprOptions gpr;
};

// One point of a learning curve: the held-out score (RMSE, or accuracy for classification) of the GPR
// trained on the `n` cases the strategy had run.
struct CurvePoint {
  int n = 0;
  double active = 0, maximin = 0, random_mean = 0, random_min = 0, random_max = 0;
};

struct ActiveStudy {
  std::vector<CurvePoint> curve;
  std::vector<int> order;  // pool rows (indices into the table) in the order the active loop ran them
  std::vector<int> test_rows;
  int pool_size = 0;
};

// X: raw features (standardised inside on the pool's statistics); y: the response (classification:
// labels, any two values, mapped to −1 / +1 with the larger as +1).
ActiveStudy run_active_study(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const ActiveStudyOptions& o);

// The first n of the curve where a strategy's score reaches `target` (RMSE at or below, accuracy at or
// above) and stays there for the rest of the curve; 0 when it never does.
int cases_to_reach(const std::vector<CurvePoint>& curve, double CurvePoint::*strategy, double target, ActiveTask task);

}  // namespace sievelab::ml
