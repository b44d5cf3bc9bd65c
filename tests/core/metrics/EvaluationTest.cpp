// core/metrics/Evaluation: a registration's pairs counted against the true rigid transforms'.
#include <gtest/gtest.h>

#include <limits>

#include "core/metrics/Evaluation.h"

namespace wsi {
namespace {

VariantScore withPairTre(std::vector<double> t) {
  VariantScore s;
  s.pairTre = std::move(t);
  return s;
}

// A large pair TRE that the truth shares is tissue deformed within the box, not a wrong pair; one
// well above the truth's is; pairs without a value on either side are not counted.
TEST(Evaluation, PairsWorseThanTheTrueRigidTransforms) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const VariantScore truth = withPairTre({3.0, 25.0, 1.0, nan, 2.0});
  const VariantScore ours = withPairTre({0.5, 24.0, 6.0, 9.0, 4.5});
  EXPECT_EQ(pairsWorseThanTruth(ours, truth, 2.0), 2);  // pairs 2 (6 vs 1) and 4 (4.5 vs 2)
  EXPECT_EQ(pairsWorseThanTruth(ours, truth, 3.0), 1);
  EXPECT_EQ(pairsWorseThanTruth(truth, truth, 0.0), 0);
  EXPECT_EQ(pairsWorseThanTruth(ours, withPairTre({}), 2.0), 0);
}

}  // namespace
}  // namespace wsi
