#include "core/project/Project.h"

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "core/common/Error.h"
#include "core/common/JsonShape.h"
#include "core/project/ProjectLumen.h"

#include <opencv2/imgproc.hpp>

namespace wsi {
namespace {

namespace fs = std::filesystem;

std::string tmpDir() {
  const fs::path d = fs::path(WSI_TEST_TMP_DIR) / ("project-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d.string();
}

StackRegistration fakeRegistration(const std::vector<std::string>& files, const std::vector<RoiSpec>& rois) {
  StackRegistration reg;
  reg.reference = 1;
  reg.files = files;
  reg.rois = rois;
  reg.sizes0.assign(files.size(), cv::Size(1024, 1024));
  reg.sliceStatus.assign(files.size(), StageStatus::Ok);
  for (size_t i = 0; i < files.size(); ++i) reg.wholeToRef.push_back(rigid(0.1 * double(i), 3.0 * i, -2.0));
  reg.regionalToRef.assign(rois.size(), reg.wholeToRef);
  reg.finalToRef.assign(rois.size(), reg.wholeToRef);
  for (auto& t : reg.finalToRef[0]) t(0, 2) += 0.25;
  for (int m : {2, 0}) {
    PairReport p;
    p.fixed = 1;
    p.moving = m;
    p.whole.angleDeg = 12.5 * (m + 1);
    p.whole.status = m == 0 ? StageStatus::Fallback : StageStatus::Ok;
    p.message = "pair " + std::to_string(m);
    p.regional.resize(rois.size());
    for (auto& rr : p.regional) {
      rr.levels.resize(3);
      for (size_t l = 0; l < 3; ++l) rr.levels[l].matches = int(5 + l + m);
      rr.confidence = 0.75;
    }
    p.regional[0].levels[2].status = StageStatus::Fallback;
    p.fine.resize(rois.size());
    reg.pairs.push_back(p);
  }
  reg.seconds = 1.5;
  return reg;
}

Project sampleProject() {
  Project p;
  p.slices = {{"/data/a.tif", false}, {"/data/b.tif", true}, {"/data/c.tif", false}, {"/data/d.tif", false}};
  p.reference = 2;  // active index 1
  p.rois = {{"vessel 1", {100, 200, 300, 400}, "#12ab9F"}, {"v2", {5, 6, 7, 8}, "#000000"}};
  p.params.regional.levels = 3;
  p.params.regional.fit = FitModel::Similarity;
  p.params.regional.ratioTest = 0.7;
  p.params.fine.enabled = true;
  p.params.wholeTissue.search.coarseAngleStepDeg = 4.5;
  p.setResult(fakeRegistration(p.activeFiles(), p.roiSpecs()), {{0.9, std::nan("")}, {0.5, 1.0}});
  return p;
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Loads a file whose JSON is `j` with `edit` applied; returns the IoError message.
std::string loadError(const std::string& text) {
  const std::string path = tmpDir() + "/bad.wsiproj";
  writeText(path, text);
  try {
    loadProject(path);
  } catch (const IoError& e) {
    EXPECT_EQ(e.subject(), path);
    return e.what();
  }
  ADD_FAILURE() << "no IoError for: " << text.substr(0, 200);
  return {};
}

std::string editedError(const std::function<void(Json&)>& edit) {
  Json j = projectToJson(sampleProject());
  edit(j);
  return loadError(j.dump(2));
}

TEST(Project, RoundTripKeepsEverything) {
  const Project p = sampleProject();
  const std::string path = tmpDir() + "/round.wsiproj";
  saveProject(path, p);
  EXPECT_FALSE(fs::exists(path + ".part"));
  const Project q = loadProject(path);
  ASSERT_EQ(q.slices.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(q.slices[i].file, p.slices[i].file);
    EXPECT_EQ(q.slices[i].excluded, p.slices[i].excluded);
  }
  EXPECT_EQ(q.reference, 2);
  EXPECT_EQ(q.registrationParams().reference, 1);
  ASSERT_EQ(q.rois.size(), 2u);
  EXPECT_EQ(q.rois[0].name, "vessel 1");
  EXPECT_EQ(q.rois[0].box0, cv::Rect(100, 200, 300, 400));
  EXPECT_EQ(q.rois[0].colour, "#12ab9F");
  EXPECT_EQ(q.params.regional.levels, 3);
  EXPECT_EQ(q.params.regional.fit, FitModel::Similarity);
  EXPECT_DOUBLE_EQ(q.params.regional.ratioTest, 0.7);
  EXPECT_TRUE(q.params.fine.enabled);
  EXPECT_DOUBLE_EQ(q.params.wholeTissue.search.coarseAngleStepDeg, 4.5);
  ASSERT_TRUE(q.result.has_value());
  EXPECT_EQ(q.result->transforms, p.result->transforms);
  EXPECT_EQ(q.result->report, p.result->report);
  const StackTransforms& t = *q.result->registration;
  EXPECT_EQ(t.reference, 1);
  ASSERT_EQ(t.files.size(), 3u);
  EXPECT_EQ(t.files[2], "/data/d.tif");
  ASSERT_EQ(t.finalToRef.size(), 2u);
  EXPECT_NEAR(t.finalToRef[0][2](0, 2), p.result->registration->finalToRef[0][2](0, 2), 1e-12);
  EXPECT_NEAR(t.finalToRef[0][2](0, 2) - t.regionalToRef[0][2](0, 2), 0.25, 1e-12);
  // The registration itself comes back for the results panel.
  ASSERT_TRUE(q.result->registration);
  const StackRegistration& reg = *q.result->registration;
  ASSERT_EQ(reg.pairs.size(), 2u);
  EXPECT_EQ(reg.pairs[0].moving, 2);
  EXPECT_EQ(reg.pairs[1].moving, 0);
  EXPECT_EQ(reg.pairs[1].whole.status, StageStatus::Fallback);
  EXPECT_DOUBLE_EQ(reg.pairs[1].whole.angleDeg, 12.5);
  EXPECT_EQ(reg.pairs[1].message, "pair 0");
  ASSERT_EQ(reg.pairs[0].regional.size(), 2u);
  ASSERT_EQ(reg.pairs[0].regional[0].levels.size(), 3u);
  EXPECT_EQ(reg.pairs[0].regional[0].levels[1].matches, 8);
  EXPECT_EQ(reg.pairs[0].regional[0].levels[2].status, StageStatus::Fallback);
  EXPECT_EQ(reg.pairs[0].fine.at(1).status, StageStatus::Skipped);
  EXPECT_DOUBLE_EQ(reg.seconds, 1.5);
  EXPECT_EQ(reg.rois.at(1).name, "v2");
  ASSERT_EQ(q.result->dicePerRoi.size(), 2u);
  EXPECT_DOUBLE_EQ(q.result->dicePerRoi[0][0], 0.9);
  EXPECT_TRUE(std::isnan(q.result->dicePerRoi[0][1]));
  EXPECT_DOUBLE_EQ(q.result->dicePerRoi[1][1], 1.0);
  // Saving the loaded project again gives the same file.
  EXPECT_EQ(projectToJson(q), projectToJson(p));
}

TEST(Project, RelativePathsResolveAgainstTheProjectFolder) {
  Project p;
  p.slices = {{"slides/a.tif", false}, {"/abs/b.tif", false}};
  const std::string path = tmpDir() + "/rel.wsiproj";
  saveProject(path, p);
  const Project q = loadProject(path);
  EXPECT_EQ(q.slices[0].file, (fs::path(tmpDir()) / "slides/a.tif").string());
  EXPECT_EQ(q.slices[1].file, "/abs/b.tif");
  EXPECT_FALSE(q.result.has_value());
}

TEST(Project, SaveRefusesAnInvalidProject) {
  Project p = sampleProject();
  p.rois[1].colour = "blue";
  EXPECT_THROW(saveProject(tmpDir() + "/invalid.wsiproj", p), UsageError);
  p.rois[1].colour = "#00ff00";
  p.reference = 1;  // excluded
  EXPECT_THROW(saveProject(tmpDir() + "/invalid.wsiproj", p), UsageError);
}

TEST(Project, MissingAndTruncatedFiles) {
  EXPECT_THROW(loadProject(tmpDir() + "/nope.wsiproj"), IoError);
  const std::string full = projectToJson(sampleProject()).dump(2);
  EXPECT_NE(loadError(full.substr(0, full.size() / 2)).find("not valid JSON"), std::string::npos);
  EXPECT_NE(loadError("").find("not valid JSON"), std::string::npos);
  EXPECT_NE(loadError("[1, 2]").find("must be a JSON object"), std::string::npos);
}

TEST(Project, NonFiniteNumbersAreRejected) {
  EXPECT_NE(loadError(R"({"format": "wsistack-project", "format_version": 1, "slices": [], "reference": NaN})")
                .find("not valid JSON"),
            std::string::npos);
  // JSON has no NaN/inf literal; an overflowing number is refused by the parser. 123456.5 marks the spot.
  Json j = projectToJson(sampleProject());
  j["params"]["regional"]["ratioTest"] = 123456.5;
  std::string text = j.dump();
  text.replace(text.find("123456.5"), 8, "1e999");
  const std::string msg = loadError(text);
  EXPECT_NE(msg.find("not valid JSON"), std::string::npos) << msg;
  // NaN written by a careless writer becomes null: a type error naming the field.
  const std::string msg2 = editedError([](Json& k) { k["params"]["fine"]["stepA"] = std::nan(""); });
  EXPECT_NE(msg2.find("params.fine.stepA: must be a number, got null"), std::string::npos) << msg2;
  // In memory (projectFromJson) non-finite values are caught in parameters and transforms.
  const double inf = std::numeric_limits<double>::infinity();
  const auto fromJsonError = [](const Json& k) {
    try {
      projectFromJson(k, "mem");
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Json a = projectToJson(sampleProject());
  a["params"]["regional"]["siftSigma"] = inf;
  EXPECT_NE(fromJsonError(a).find("mem: params.regional.siftSigma: must be a finite number"), std::string::npos)
      << fromJsonError(a);
  Json b = projectToJson(sampleProject());
  b["result"]["transforms"]["slices"][0]["whole_tissue"][0][0] = inf;
  EXPECT_NE(fromJsonError(b).find("result.transforms.slices[0].whole_tissue: transform holds a non-finite number"),
            std::string::npos)
      << fromJsonError(b);
}

TEST(Project, WrongTypesNameTheField) {
  struct Case {
    std::function<void(Json&)> edit;
    std::string field;
  };
  const std::vector<Case> cases = {
      {[](Json& j) { j["reference"] = "0"; }, "reference: must be a whole number"},
      {[](Json& j) { j["slices"] = Json::object(); }, "slices: must be a list"},
      {[](Json& j) { j["slices"][1]["excluded"] = 1; }, "slices[1].excluded: must be true or false"},
      {[](Json& j) { j["slices"][0].erase("file"); }, "slices[0].file: missing"},
      {[](Json& j) {
         j["rois"][1]["box"] = {1, 2, "3", 4};
       },
       "rois[1].box"},
      {[](Json& j) { j["rois"][0]["colour"] = "red"; }, "rois[0].colour: must be \"#rrggbb\""},
      {[](Json& j) { j["rois"][0]["name"] = 7; }, "rois[0].name: must be a string"},
      {[](Json& j) { j["params"]["regional"]["levels"] = 2.5; }, "params.regional.levels: must be a whole number"},
      {[](Json& j) { j["params"]["regional"]["levels"] = 0; }, "params.regional.levels: must be in"},
      {[](Json& j) { j["params"]["fine"]["enabled"] = "yes"; }, "params.fine.enabled: must be true/false"},
      {[](Json& j) { j["params"]["regional"]["levls"] = 3; }, "params.regional.levls: unknown key"},
      {[](Json& j) { j["params"]["regional"]["fit"] = "affine"; }, "params.regional.fit: must be one of"},
      {[](Json& j) { j["reference"] = 1; }, "reference: slice 1 is excluded"},
      {[](Json& j) { j["reference"] = 9; }, "reference: must index a slice"},
      {[](Json& j) { j["extra"] = 1; }, "extra: unknown key"},
      {[](Json& j) { j["result"]["transforms"]["slices"][0]["rois"].erase(1); }, "different number of ROIs"},
      {[](Json& j) { j["result"].erase("transforms"); }, "result.transforms: missing"},
      {[](Json& j) { j["result"]["report"]["pairs"][0]["status"] = "great"; },
       "result.report.pairs[0].status: must be one of ok, fallback, failed, skipped, got \"great\""},
      {[](Json& j) { j["result"]["report"]["pairs"][1]["moving"] = 7; },
       "result.report.pairs[1]: slice index out of range"},
      {[](Json& j) { j["result"]["report"]["pairs"][0].erase("whole_tissue"); }, "result.report: malformed"},
      {[](Json& j) { j["result"]["dice"][1][0] = 1.5; }, "result.dice[1]: values must be numbers in [0, 1]"},
      {[](Json& j) { j["result"]["dice"].erase(1); }, "result.dice: must hold one list per ROI"},
      {[](Json& j) {
         j["result"]["dice"][0] = {0.1, 0.2, 0.3};
       },
       "result.dice[0]: more values than consecutive pairs"},
      {[](Json& j) { j["result"]["extra"] = 0; }, "result.extra: unknown key"},
  };
  for (const auto& c : cases) {
    const std::string msg = editedError(c.edit);
    EXPECT_NE(msg.find(c.field), std::string::npos) << "expected \"" << c.field << "\" in: " << msg;
    EXPECT_NE(msg.find("bad.wsiproj"), std::string::npos) << msg;
  }
}

TEST(Project, UnknownFormatVersionAndFormat) {
  const std::string v = editedError([](Json& j) { j["format_version"] = 3; });
  EXPECT_NE(v.find("format_version: unknown version 3"), std::string::npos) << v;
  const std::string f = editedError([](Json& j) { j["format"] = "wsistack-transforms"; });
  EXPECT_NE(f.find("format: must be \"wsistack-project\""), std::string::npos) << f;
  const std::string m = editedError([](Json& j) { j.erase("format_version"); });
  EXPECT_NE(m.find("format_version: missing"), std::string::npos) << m;
}

// The result's lumen masks: every pixel, the origin, the edited flag and the notes come back; the
// Dice written for readers is that of the masks.
TEST(Project, LumenMasksRoundTrip) {
  Project p = sampleProject();
  ProjectLumen l;
  l.masks.roiName = "vessel 1";
  l.masks.box0 = {100, 200, 300, 400};
  l.masks.downsample = 2;
  l.masks.mppX = l.masks.mppY = 0.25;
  cv::RNG rng(7);
  for (int k = 0; k < 3; ++k) {
    if (k == 1) {
      l.masks.sections.emplace_back();  // no mask for this section
      continue;
    }
    cv::Mat m(l.masks.maskSize(), CV_8UC1, cv::Scalar(0));
    cv::circle(m, {75 + 3 * k, 100}, 40, cv::Scalar(255), cv::FILLED);
    for (int n = 0; n < 200; ++n) m.at<uchar>(rng.uniform(0, m.rows), rng.uniform(0, m.cols)) = 255;
    l.masks.sections.push_back(m);
  }
  l.origin = "imported";
  l.edited = true;
  l.notes = {"matched a.png", "no file b.png", "matched d.png"};
  p.result->lumen = {l};
  const std::string path = tmpDir() + "/lumen.wsiproj";
  saveProject(path, p);
  const Json onDisk = readJsonFile(path);
  EXPECT_EQ(onDisk["format_version"], 2);
  ASSERT_TRUE(onDisk["result"]["lumen"][0]["sections"][1].is_null());
  EXPECT_TRUE(onDisk["result"]["lumen"][0]["dice"][0].is_null());  // section 2 has no mask
  const Project q = loadProject(path);
  ASSERT_EQ(q.result->lumen.size(), 1u);
  const ProjectLumen& b = q.result->lumen[0];
  EXPECT_EQ(b.masks.roiName, "vessel 1");
  EXPECT_EQ(b.masks.box0, l.masks.box0);
  EXPECT_DOUBLE_EQ(b.masks.downsample, 2);
  EXPECT_DOUBLE_EQ(b.masks.mppY, 0.25);
  EXPECT_EQ(b.origin, "imported");
  EXPECT_TRUE(b.edited);
  EXPECT_EQ(b.notes, l.notes);
  ASSERT_EQ(b.masks.sections.size(), 3u);
  EXPECT_TRUE(b.masks.sections[1].empty());
  for (int k : {0, 2}) EXPECT_EQ(cv::norm(b.masks.sections[size_t(k)], l.masks.sections[size_t(k)], cv::NORM_L1), 0.0);
  EXPECT_EQ(projectToJson(q), projectToJson(p));
  // Damaged entries name their field.
  const std::vector<std::pair<std::function<void(Json&)>, std::string>> cases = {
      {[](Json& j) { j["result"]["lumen"][0]["sections"].erase(0); }, "result.lumen[0].sections: must hold one entry"},
      {[](Json& j) { j["result"]["lumen"][0]["sections"][0] = "not base64!"; },
       "result.lumen[0].sections[0]: must be base64"},
      {[](Json& j) {
         j["result"]["lumen"][0]["sections"][0] = toBase64({1, 2, 3});
       },
       "sections[0]: not a readable PNG"},
      {[](Json& j) { j["result"]["lumen"][0]["downsample"] = 0; }, "result.lumen[0].downsample: must be a number > 0"},
      {[](Json& j) { j["result"]["lumen"][0]["origin"] = "guessed"; }, "result.lumen[0].origin"},
      {[](Json& j) {
         j["result"]["lumen"][0]["box"] = {1, 2, 3, 4};
       },
       "the ROI frame 2x2"},
  };
  for (const auto& [edit, field] : cases) {
    Json j = projectToJson(p);
    edit(j);
    const std::string msg = loadError(j.dump());
    EXPECT_NE(msg.find(field), std::string::npos) << "expected \"" << field << "\" in: " << msg;
  }
}

TEST(Project, Base64MatchesRfc4648) {
  const auto enc = [](const std::string& s) { return toBase64(std::vector<unsigned char>(s.begin(), s.end())); };
  EXPECT_EQ(enc(""), "");
  EXPECT_EQ(enc("f"), "Zg==");
  EXPECT_EQ(enc("fo"), "Zm8=");
  EXPECT_EQ(enc("foo"), "Zm9v");
  EXPECT_EQ(enc("foobar"), "Zm9vYmFy");
  std::vector<unsigned char> all(256), back;
  for (int i = 0; i < 256; ++i) all[size_t(i)] = static_cast<unsigned char>(i);
  ASSERT_TRUE(fromBase64(toBase64(all), back));
  EXPECT_EQ(back, all);
  for (const char* bad : {"Zg=", "Z===", "Zg=a", "Z*==", "Zm=9"}) EXPECT_FALSE(fromBase64(bad, back)) << bad;
}

// A version 1 file (before lumen masks) still opens; the result's parameters default to the project's.
TEST(Project, ReadsVersionOneAndTheResultsParameters) {
  Project p = sampleProject();
  RegistrationParams ran = p.registrationParams();
  ran.regional.levels = 2;  // the result was computed before the levels were changed
  p.setResult(*p.result->registration, p.result->dicePerRoi, ran);
  Json j = projectToJson(p);
  const std::string path = tmpDir() + "/params.wsiproj";
  writeText(path, j.dump());
  EXPECT_EQ(loadProject(path).result->params.regional.levels, 2);
  EXPECT_EQ(loadProject(path).params.regional.levels, 3);
  j["format_version"] = 1;
  j["result"]["transforms"].erase("params");
  writeText(path, j.dump());
  const Project old = loadProject(path);
  EXPECT_EQ(old.result->params.regional.levels, 3);
  EXPECT_EQ(old.result->params.reference, 1);
}

TEST(JsonShape, ReportsTypeMismatchesAndUnknownKeys) {
  const Json defaults = {{"a", 1}, {"b", 0.5}, {"c", {{"d", true}}}};
  EXPECT_TRUE(checkJsonShape(defaults, {{"a", 2}, {"b", 3}}, "p").empty());
  const auto problems = checkJsonShape(defaults, {{"a", 2.5}, {"c", {{"d", 1}, {"e", 0}}}}, "p");
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0], "p.a: must be a whole number, got 2.5");
  EXPECT_EQ(problems[1], "p.c.d: must be true/false, got 1");
  EXPECT_EQ(problems[2], "p.c.e: unknown key");
}

}  // namespace
}  // namespace wsi
