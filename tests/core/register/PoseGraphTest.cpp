#include <gtest/gtest.h>

#include <random>

#include "core/register/PoseGraph.h"

using namespace wsi;

namespace {

const std::vector<cv::Point2d> kBox = {{4000, 3000}, {4600, 3000}, {4000, 3600}, {4600, 3600}, {4300, 3300}};

double errorAt(const Transform& a, const Transform& b, cv::Point2d p) { return cv::norm(apply(a, p) - apply(b, p)); }

// A stack of 8 slices with known placements (rigid, a few degrees and up to 300 px apart).
std::vector<Transform> truthPlacements(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-0.08, 0.08), shift(-300, 300);
  std::vector<Transform> t(8, Transform::Identity());
  for (size_t i = 1; i < t.size(); ++i) t[i] = rigidAbout(angle(rng), 4300, 3300, shift(rng), shift(rng));
  return t;
}

PoseEdge edge(const std::vector<Transform>& truth, int f, int m, const Transform& error = Transform::Identity()) {
  return {f, m, Transform(error * truth[f].inverse() * truth[m]), 1.0};
}

// The placement the chain of consecutive edges gives.
std::vector<Transform> chained(const std::vector<PoseEdge>& chain, size_t n) {
  std::vector<Transform> t(n, Transform::Identity());
  for (const auto& e : chain) t[e.moving] = t[e.fixed] * e.movingToFixed;
  return t;
}

// The consecutive pairs of `truth`, pair 3 → 4 off by 25 px and 0.01 rad (edges 0–6), then the
// exact skip pairs i → i + 2; `initial`: the chain's placements, carrying that error onwards.
std::vector<PoseEdge> badPairAndSkipPairs(const std::vector<Transform>& truth, std::vector<Transform>& initial) {
  std::vector<PoseEdge> edges;
  for (int i = 0; i + 1 < 8; ++i)
    edges.push_back(edge(truth, i, i + 1, i == 3 ? rigid(0.01, 25, -10) : Transform::Identity()));
  initial = chained(edges, 8);
  for (int i = 0; i + 2 < 8; ++i) edges.push_back(edge(truth, i, i + 2));
  return edges;
}

}  // namespace

// One consecutive pair 25 px off: the chain carries the error to every later slice; the skip pairs
// around it outvote it, the solution is within 0.5 px of the truth everywhere, and the bad edge is
// the one left with a large residual.
TEST(PoseGraph, SkipPairsBridgeABadPair) {
  const auto truth = truthPlacements(3);
  std::vector<Transform> initial;
  const std::vector<PoseEdge> edges = badPairAndSkipPairs(truth, initial);
  EXPECT_GT(errorAt(initial[7], truth[7], kBox[4]), 20.0);  // the chain is off after the bad pair
  const PoseGraphResult r = solvePoseGraph(initial, 0, edges, kBox, 2.0);
  for (int i = 0; i < 8; ++i)
    for (const auto& p : kBox) EXPECT_LT(errorAt(r.toRef[i], truth[i], p), 0.5) << "slice " << i;
  for (size_t k = 0; k < edges.size(); ++k) {
    if (k == 3) EXPECT_GT(r.edgeResidual[k], 15.0);
    else EXPECT_LT(r.edgeResidual[k], 0.5) << "edge " << k;
  }
  EXPECT_LT(r.edgeWeight[3], 0.05);
}

// Noise on every edge: the joint solution drifts less from the truth at the far end than the chain.
TEST(PoseGraph, SkipPairsReduceTheChainsDrift) {
  const auto truth = truthPlacements(5);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 1.0);
  double chainErr = 0, graphErr = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<PoseEdge> edges;
    for (int i = 0; i + 1 < 8; ++i) edges.push_back(edge(truth, i, i + 1, rigid(0, noise(rng), noise(rng))));
    const auto initial = chained(edges, 8);
    for (int i = 0; i + 2 < 8; ++i) edges.push_back(edge(truth, i, i + 2, rigid(0, noise(rng), noise(rng))));
    const PoseGraphResult r = solvePoseGraph(initial, 0, edges, kBox, 3.0);
    chainErr += errorAt(initial[7], truth[7], kBox[4]);
    graphErr += errorAt(r.toRef[7], truth[7], kBox[4]);
  }
  EXPECT_LT(graphErr, 0.8 * chainErr);
}

// A chain alone has one placement that fits every edge: the chain's own.
TEST(PoseGraph, AChainAloneIsKeptAndNoEdgeChangesNothing) {
  const auto truth = truthPlacements(7);
  std::vector<PoseEdge> edges;
  for (int i = 0; i + 1 < 8; ++i) edges.push_back(edge(truth, i, i + 1, rigid(0.002, 1.5, -0.5)));
  const auto initial = chained(edges, 8);
  const PoseGraphResult r = solvePoseGraph(initial, 0, edges, kBox, 2.0);
  for (int i = 0; i < 8; ++i) EXPECT_LT(errorAt(r.toRef[i], initial[i], kBox[0]), 1e-6);
  const PoseGraphResult none = solvePoseGraph(initial, 0, {}, kBox, 2.0);
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(none.toRef[i].isApprox(initial[i]));
  // The reference slice may be any: a chain outwards from slice 4.
  std::vector<PoseEdge> both;
  for (int i = 4; i + 1 < 8; ++i) both.push_back(edge(truth, i, i + 1));
  for (int i = 4; i > 0; --i) both.push_back(edge(truth, i, i - 1));
  std::vector<Transform> start = truth;
  for (auto& t : start) t = t * rigid(0, 3, 3);  // a wrong start: the edges alone decide
  start[4] = truth[4];
  const PoseGraphResult fromMiddle = solvePoseGraph(start, 4, both, kBox, 2.0);
  for (int i = 0; i < 8; ++i)
    EXPECT_LT(errorAt(fromMiddle.toRef[i], truth[i], kBox[4]), 1e-3) << i;  // the prior: ~1e-5
}

// The fine stage's placements are affine (each slice's tissue stretched a little): with
// PoseModel::Affine the joint solution keeps the stretch and bridges a bad pair as the rigid one
// does; PoseModel::Rigid on the same edges cannot follow the stretch.
TEST(PoseGraph, AffinePlacementsAreSolvedAndStayAffine) {
  auto truth = truthPlacements(9);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> strain(-0.02, 0.02);
  for (size_t i = 1; i < truth.size(); ++i) {
    Transform s = Transform::Identity();
    s(0, 0) += strain(rng), s(0, 1) += strain(rng), s(1, 0) += strain(rng), s(1, 1) += strain(rng);
    truth[i] = truth[i] * rigid(0, 4300, 3300) * s * rigid(0, -4300, -3300);  // stretched about the box centre
  }
  std::vector<Transform> initial;
  const std::vector<PoseEdge> edges = badPairAndSkipPairs(truth, initial);
  EXPECT_GT(errorAt(initial[7], truth[7], kBox[4]), 20.0);
  const PoseGraphResult r = solvePoseGraph(initial, 0, edges, kBox, 2.0, 10, PoseModel::Affine);
  const PoseGraphResult rigidOnly = solvePoseGraph(initial, 0, edges, kBox, 2.0, 10, PoseModel::Rigid);
  double worstRigid = 0;
  for (int i = 0; i < 8; ++i)
    for (const auto& p : kBox) {
      EXPECT_LT(errorAt(r.toRef[i], truth[i], p), 0.5) << "slice " << i;
      worstRigid = std::max(worstRigid, errorAt(rigidOnly.toRef[i], truth[i], p));
    }
  EXPECT_GT(worstRigid, 2.0);  // a ±2 % stretch over a 600 px box is several px at its corners
  EXPECT_GT(r.edgeResidual[3], 15.0);
  EXPECT_LT(r.edgeWeight[3], 0.05);
}
