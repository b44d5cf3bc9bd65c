#include <gtest/gtest.h>

#include "core/common/Error.h"
#include "core/field/MergedField.h"
#include "core/field/PointsCsv.h"

using namespace wsi;

namespace {

const cv::Rect2d kFrame(0, 0, 4000, 3000);

Eigen::Vector2d at(const Transform& t, double x, double y) { return apply(t, Eigen::Vector2d(x, y)); }

// A section turned 2° about (2000, 1500) and shifted: the whole-tissue estimate.
Transform whole() { return rigidAbout(0.035, 2000, 1500, 40, -25); }

// The ROI's own transform differs from the whole-tissue one by a few px and 1°.
Transform local(double cx, double cy, double dx, double dy, double dtheta = 0.017) {
  return compose(rigidAbout(dtheta, cx, cy, dx, dy), whole());
}

double maxErrorOverBox(const SectionField& f, const Transform& roi, const cv::Rect2d& b) {
  double worst = 0;
  const Transform inv = roi.inverse();
  for (int a = 0; a <= 20; ++a)
    for (int c = 0; c <= 20; ++c) {
      const Eigen::Vector2d y(b.x + b.width * a / 20, b.y + b.height * c / 20);
      worst = std::max(worst, (f.toSection(y) - apply(inv, y)).norm());
    }
  return worst;
}

}  // namespace

TEST(MergedField, EqualsTheRoiTransformOverItsBoxAndTheWholeTissueFarAway) {
  const cv::Rect2d box(1000, 800, 400, 400);
  const Transform roi = local(1200, 1000, 6, -4);
  FieldParams p;
  p.reachPx = 600;
  const SectionField f(whole(), {{"v1", box, roi, 1.0}}, kFrame, p);
  // At the edge the whole-tissue transform keeps a share (ρ/reach)² ≈ 0.02 % of the 7 px between them.
  EXPECT_LT(maxErrorOverBox(f, roi, box), 0.05);
  // The two transforms are 7 px apart at the box: the field must follow the ROI there…
  EXPECT_GT((at(roi.inverse(), 1200, 1000) - at(whole().inverse(), 1200, 1000)).norm(), 5);
  // …and the whole-tissue transform 2500 px away (pull (600/2500)² ≈ 6 % of the box's residual).
  const Eigen::Vector2d far(3900, 2900);
  EXPECT_LT((f.toSection(far) - at(whole().inverse(), 3900, 2900)).norm(), 1.0);
  // Halfway: in between (a blend, not either one).
  const Eigen::Vector2d mid(1700, 1000);
  const double toWhole = (f.toSection(mid) - at(whole().inverse(), 1700, 1000)).norm();
  const double toRoi = (f.toSection(mid) - apply(Transform(roi.inverse()), mid)).norm();
  EXPECT_GT(toWhole, 1.0);
  EXPECT_GT(toRoi, 1.0);
  EXPECT_GT(f.minJacobian(), 0.9);
  EXPECT_TRUE(f.notes().empty());
}

TEST(MergedField, NearbyBoxesDisagreeingGentlyAreSmoothedNotDropped) {
  // 30 px apart, squeezing the gap by 25 px: too steep for an 8 px hand-over, fine for a wider one.
  const cv::Rect2d a(1000, 1000, 300, 300), b(1330, 1000, 300, 300);
  const SectionField f(whole(),
                       {{"a", a, local(1150, 1150, -12, 0, 0), 0.9}, {"b", b, local(1480, 1150, 13, 0, 0), 0.4}},
                       kFrame, FieldParams{});
  EXPECT_EQ(f.pulls().size(), 2u);
  ASSERT_FALSE(f.notes().empty());
  EXPECT_NE(f.notes()[0].find("edge width raised"), std::string::npos) << f.notes()[0];
  EXPECT_GE(f.minJacobian(), FieldParams{}.minJacobian);
}

TEST(MergedField, ToReferenceInvertsToSection) {
  FieldParams p;
  const SectionField f(whole(),
                       {{"v1", {1000, 800, 400, 400}, local(1200, 1000, 6, -4), 1.0},
                        {"v2", {2600, 1600, 500, 300}, local(2850, 1750, -5, 8, -0.02), 0.6}},
                       kFrame, p);
  for (const Eigen::Vector2d& y : {Eigen::Vector2d(1200, 1000), Eigen::Vector2d(1900, 1300),
                                   Eigen::Vector2d(2700, 1650), Eigen::Vector2d(100, 2900)}) {
    bool ok = false;
    const Eigen::Vector2d x = f.toSection(y);
    EXPECT_LT((f.toReference(x, &ok) - y).norm(), 1e-2);
    EXPECT_TRUE(ok);
  }
}

TEST(MergedField, WithoutPullsItIsTheWholeTissueTransform) {
  const SectionField f(whole(), {}, kFrame, FieldParams{});
  for (const Eigen::Vector2d& y : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1234.5, 2222), Eigen::Vector2d(-50, 5000)})
    EXPECT_LT((f.toSection(y) - apply(Transform(whole().inverse()), y)).norm(), 1e-9);
  EXPECT_TRUE(f.residual().empty());  // nothing stored
}

TEST(MergedField, TheMoreConfidentRoiPullsHarderBetweenTwoBoxes) {
  const cv::Rect2d a(800, 1300, 300, 300), b(2900, 1300, 300, 300);
  const Transform ta = local(950, 1450, 10, 0, 0), tb = local(3050, 1450, -10, 0, 0);
  FieldParams p;
  p.reachPx = 5000;
  const Eigen::Vector2d mid(2000, 1450);
  const auto shiftAt = [&](double ca, double cb) {
    const SectionField f(whole(), {{"a", a, ta, ca}, {"b", b, tb, cb}}, kFrame, p);
    return (f.toSection(mid) - apply(Transform(whole().inverse()), mid)).x();
  };
  // a moves the section by +10 px in x (its inverse by −10), b by −10: equal confidence cancels.
  EXPECT_NEAR(shiftAt(1, 1), 0, 0.2);
  EXPECT_LT(shiftAt(1, 0.2), -4);  // a dominates
  EXPECT_GT(shiftAt(0.2, 1), 4);
}

TEST(MergedField, AFieldThatWouldFoldLetsTheLessConfidentRoiGo) {
  // Two boxes 40 px apart pulling 150 px towards each other: the part of the section between them
  // would have to be squeezed to less than nothing, so the map must fold.
  const cv::Rect2d a(1000, 1000, 300, 300), b(1340, 1000, 300, 300);
  FieldParams p;
  const SectionField f(
      whole(), {{"a", a, local(1150, 1150, -150, 0, 0), 0.9}, {"b", b, local(1490, 1150, 150, 0, 0), 0.4}}, kFrame, p);
  ASSERT_FALSE(f.notes().empty());
  EXPECT_NE(f.notes().back().find("ROI b let go"), std::string::npos) << f.notes().back();
  ASSERT_EQ(f.pulls().size(), 1u);
  EXPECT_EQ(f.pulls()[0].roi, "a");
  EXPECT_GE(f.minJacobian(), p.minJacobian);
  // The same pair 1500 px apart needs no relaxation.
  const SectionField g(
      whole(),
      {{"a", a, local(1150, 1150, -150, 0, 0), 0.9}, {"b", {2800, 1000, 300, 300}, local(2950, 1150, 150, 0, 0), 0.4}},
      kFrame, p);
  EXPECT_TRUE(g.notes().empty());
  EXPECT_EQ(g.pulls().size(), 2u);
  EXPECT_GT(g.minJacobian(), p.minJacobian);
}

TEST(MergedField, FlaggedPlacementsAndLeftOutRoisDoNotPull) {
  StackTransforms t;
  t.reference = 0;
  t.files = {"a.tif", "b.tif"};
  t.wholeToRef = {identity(), whole()};
  t.rois = {{"v1", {1000, 800, 400, 400}}, {"v2", {2600, 1600, 400, 400}}};
  t.finalToRef = {{identity(), local(1200, 1000, 6, -4)}, {identity(), local(2800, 1800, -6, 4)}};
  t.regionalToRef = t.finalToRef;
  t.roiOk = {{true, true}, {true, false}};
  t.roiConfidence = {{1, 0.8}, {1, 0.9}};
  const cv::Size size(4000, 3000);
  const SectionField f = mergedField(t, 1, size, FieldParams{});
  ASSERT_EQ(f.pulls().size(), 1u);
  EXPECT_EQ(f.pulls()[0].roi, "v1");
  const SectionField g = mergedField(t, 1, size, FieldParams{}, {"v1"});
  EXPECT_TRUE(g.pulls().empty());
  EXPECT_TRUE(mergedField(t, 0, size, FieldParams{}).pulls().empty());  // the reference
  EXPECT_THROW(mergedFields(t, size, FieldParams{}, {"v9"}), UsageError);
  FieldParams bad;
  bad.gridStepPx = 0;
  EXPECT_THROW(mergedField(t, 1, size, bad), UsageError);
}

TEST(PointsCsv, ReadsWhatItWritesAndNamesTheBadLine) {
  const std::vector<Eigen::Vector2d> pts = {{1.5, 2}, {-3, 4.25}, {1e5, 7}};
  const auto back = pointsFromCsv(pointsToCsv(pts), "pts.csv");
  ASSERT_EQ(back.size(), pts.size());
  for (size_t k = 0; k < pts.size(); ++k) EXPECT_LT((back[k] - pts[k]).norm(), 1e-3);
  EXPECT_EQ(pointsFromCsv("\"x\",\"y\"\r\n10,20\r\n\r\n", "q.csv").size(), 1u);
  try {
    pointsFromCsv("x,y\n1,2\n3,abc\n", "pts.csv");
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("pts.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(pointsFromCsv("1,2\n", "pts.csv"), IoError);         // no header
  EXPECT_THROW(pointsFromCsv("", "pts.csv"), IoError);              // empty
  EXPECT_THROW(pointsFromCsv("x,y\n1,2,3\n", "pts.csv"), IoError);  // three columns
  EXPECT_THROW(pointsFromCsv("x,y\nnan,2\n", "pts.csv"), IoError);  // not finite
  EXPECT_THROW(readPointsCsv("/nonexistent/pts.csv"), IoError);
}
