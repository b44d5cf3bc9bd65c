// Fault injection through the core API: cancels at random moments, slides that vanish or are
// truncated while the stack runs, a full disk while the results are written.
#include <gtest/gtest.h>

#include <sys/mount.h>
#include <sys/resource.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <random>
#include <thread>

#include "core/common/Error.h"
#include "core/project/Project.h"
#include "core/register/RegistrationIo.h"
#include "core/register/StackRegistrar.h"
#include "tests/robust/BadCorpus.h"
#include "tests/robust/RobustUtil.h"

namespace wsi::robust {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The four tiny sections copied into `dir` (tests that damage files work on copies).
std::vector<std::string> copyTiny(const std::string& dir) {
  std::vector<std::string> out;
  for (int i = 1; i <= 4; ++i) {
    const std::string name = "section-0" + std::to_string(i) + ".tif";
    fs::copy_file(corpusPath("tiny/" + name), dir + "/" + name);
    out.push_back(dir + "/" + name);
  }
  return out;
}

std::vector<std::string> filesIn(const std::string& dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

bool anyPart(const std::string& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().string().find(".part") != std::string::npos) return true;
  return false;
}

const RoiSpec kRoi{"v1", cv::Rect(400, 400, 200, 200)};
const std::vector<std::string> kResultFiles = {"params.json", "report.csv", "report.json", "transforms.json"};

// What the CLI and the GUI do: register, then write the result folder. Cancelled before the write.
void registerAndWrite(const std::vector<std::string>& files, const std::string& out, const CancelToken& token) {
  Progress progress(nullptr, &token);
  const RegistrationParams params;
  const StackRegistration reg = registerStack(files, {kRoi}, params, progress);
  writeRegistration(out, reg, params);
}

TEST(FaultCancel, RandomMomentsLeaveEarlierResultsAndNoPartialFiles) {
  const std::string dir = scratchDir("cancel");
  const auto files = copyTiny(dir);
  // The earlier result and the project that holds it: must not change.
  const CancelToken never;
  const auto t0 = Clock::now();
  registerAndWrite(files, dir + "/earlier", never);
  const double full = seconds(t0);
  Project project;
  for (const auto& f : files) project.slices.push_back({f, false});
  project.rois = {{kRoi.name, kRoi.box0, "#ff0000"}};
  saveProject(dir + "/project.wsiproj", project);
  const std::string earlier = readBytes(dir + "/earlier/transforms.json");
  const std::string projectBytes = readBytes(dir + "/project.wsiproj");

  const unsigned seed = std::random_device{}();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> delay(0.0, 1.3 * full);  // now and then too late: finished
  int cancelled = 0, finished = 0;
  double worstLatency = 0;
  for (int k = 0; k < 6; ++k) {
    const std::string out = dir + "/out-" + std::to_string(k);
    fs::create_directories(out);  // as the CLI's prepareOutputDir does before the run
    CancelToken token;
    const double d = delay(rng);
    Clock::time_point cancelAt;
    std::thread canceller([&] {
      std::this_thread::sleep_for(std::chrono::duration<double>(d));
      cancelAt = Clock::now();
      token.cancel();
    });
    const std::string got = outcomeOf([&] { registerAndWrite(files, out, token); });
    const double latency = token.cancelled() ? seconds(cancelAt) : 0.0;
    canceller.join();
    if (got == "Cancelled") {
      ++cancelled;
      worstLatency = std::max(worstLatency, latency);
      EXPECT_TRUE(filesIn(out).empty()) << "files left after cancel at " << d << " s";
    } else {
      ++finished;
      EXPECT_EQ(got, "ok");
      EXPECT_EQ(filesIn(out), kResultFiles) << "after a finished run (cancel came at " << d << " s)";
    }
  }
  EXPECT_EQ(readBytes(dir + "/earlier/transforms.json"), earlier);
  EXPECT_EQ(readBytes(dir + "/project.wsiproj"), projectBytes);
  EXPECT_NO_THROW(loadProject(dir + "/project.wsiproj"));
  EXPECT_FALSE(anyPart(dir));
  EXPECT_LT(worstLatency, 5.0) << "a cancel took " << worstLatency << " s to take effect";
  recordCase("fault: cancel at 6 random moments (seed " + std::to_string(seed) + ")",
             std::to_string(cancelled) + " cancelled, " + std::to_string(finished) + " finished (full run " +
                 std::to_string(full) + " s); worst cancel latency " + std::to_string(worstLatency) +
                 " s; earlier result and project unchanged, no partial files");
}

// A sink that runs `action` once when the registration reports the pair of slice `slice` (1-based).
class OnSlice : public ProgressSink {
 public:
  OnSlice(int slice, std::function<void()> action)
      : m_tag("slice " + std::to_string(slice) + " of"), m_action(action) {}
  void report(ProgressStage stage, int, int, const std::string& detail) override {
    if (stage == ProgressStage::Register && detail.rfind(m_tag, 0) == 0 && m_action) std::exchange(m_action, nullptr)();
  }

 private:
  std::string m_tag;
  std::function<void()> m_action;
};

StackRegistration registerWith(const std::vector<std::string>& files, ProgressSink& sink) {
  Progress progress(&sink, nullptr);
  return registerStack(files, {kRoi}, RegistrationParams{}, progress);
}

// Slice 3 is truncated (then slice 4 deleted) just before its turn: that pair fails naming the file,
// the next slice registers onto the last readable one.
TEST(FaultSliceVanishes, TruncatedOrDeletedBeforeItsTurn) {
  const std::string dir = scratchDir("vanish");
  const auto files = copyTiny(dir);
  OnSlice truncate(3, [&] { fs::resize_file(files[2], 20000); });
  const StackRegistration reg = registerWith(files, truncate);
  ASSERT_EQ(reg.pairs.size(), 3u);
  EXPECT_EQ(reg.pairs[1].status, StageStatus::Failed);
  EXPECT_NE(reg.pairs[1].message.find(files[2] + ": cannot read the TIFF header"), std::string::npos)
      << reg.pairs[1].message;
  EXPECT_EQ(reg.pairs[2].fixed, 1);
  EXPECT_NE(reg.pairs[2].status, StageStatus::Failed) << reg.pairs[2].message;
  recordCase("fault: slice 3 truncated before its pair", "pair 2->3 " + std::string(toString(reg.pairs[1].status)) +
                                                             " (" + reg.pairs[1].message + "); pair 2->4 " +
                                                             toString(reg.pairs[2].status));

  const std::string dir2 = scratchDir("vanish2");
  const auto files2 = copyTiny(dir2);
  OnSlice remove(4, [&] { fs::remove(files2[3]); });
  const StackRegistration reg2 = registerWith(files2, remove);
  ASSERT_EQ(reg2.pairs.size(), 3u);
  EXPECT_EQ(reg2.pairs[2].status, StageStatus::Failed);
  EXPECT_NE(reg2.pairs[2].message.find(files2[3] + ": file not found"), std::string::npos) << reg2.pairs[2].message;
  EXPECT_EQ(reg2.sliceStatus[3], StageStatus::Failed);
  recordCase("fault: slice 4 deleted before its pair",
             "pair 3->4 " + std::string(toString(reg2.pairs[2].status)) + " (" + reg2.pairs[2].message + ")");
}

// Slice 3 is already open (the fixed slide of pair 3->4) when its file is truncated: reads that are
// not in OpenSlide's tile cache fail. Recorded as found; the stack must not abort.
TEST(FaultSliceVanishes, TruncatedWhileOpen) {
  const std::string dir = scratchDir("vanish-open");
  const auto files = copyTiny(dir);
  OnSlice truncate(4, [&] { fs::resize_file(files[2], 20000); });
  std::optional<StackRegistration> reg;
  const std::string got = outcomeOf([&] { reg = registerWith(files, truncate); });
  std::string row = got;
  if (reg) {
    row = "finished;";
    for (const auto& p : reg->pairs) row += " " + std::to_string(p.moving) + ":" + toString(p.status);
  }
  recordCase("fault: open slice 3 truncated during pair 3->4", row);
  ASSERT_TRUE(reg) << "the whole stack aborted: " << got;
  EXPECT_EQ(reg->pairs.size(), 3u);
}

// --- a full disk while writing the results ---

// A 64 KiB tmpfs mounted on `dir` (root only); unmounted on destruction.
class SmallTmpfs {
 public:
  explicit SmallTmpfs(std::string dir) : m_dir(std::move(dir)) {
    m_ok = ::mount("tmpfs", m_dir.c_str(), "tmpfs", 0, "size=64k") == 0;
  }
  ~SmallTmpfs() {
    if (m_ok) ::umount2(m_dir.c_str(), MNT_DETACH);
  }
  bool ok() const { return m_ok; }

 private:
  std::string m_dir;
  bool m_ok = false;
};

// The result files present are complete JSON/CSV; transforms.json (written last) only if all are.
void expectNothingHalfWritten(const std::string& out, const std::string& outcome) {
  EXPECT_FALSE(fs::exists(out) && anyPart(out)) << outcome;
  for (const auto& f : filesIn(out)) {
    if (f.size() > 5 && f.substr(f.size() - 5) == ".json") {
      EXPECT_NO_THROW(readJsonFile(out + "/" + f)) << f << " is half-written; " << outcome;
    }
  }
  if (fs::exists(out + "/transforms.json")) {
    EXPECT_EQ(filesIn(out), kResultFiles) << outcome;
  }
}

TEST(FaultDiskFull, WritingTheResultsIsAClearErrorWithNothingHalfWritten) {
  const std::string dir = scratchDir("diskfull");
  RegistrationParams params;
  params.regionalEnabled = false;
  const StackRegistration reg = registerStack(
      {corpusPath("tiny/section-01.tif"), corpusPath("tiny/section-02.tif"), corpusPath("tiny/section-03.tif")}, {kRoi},
      params, Progress::none());
  const std::string mnt = dir + "/small";
  fs::create_directories(mnt);
  SmallTmpfs tmpfs(mnt);
  if (!tmpfs.ok()) {
    recordCase("fault: disk full while writing (tmpfs 64k)", "skipped: cannot mount a tmpfs (not root)");
    GTEST_SKIP() << "cannot mount a 64k tmpfs here (needs root / CAP_SYS_ADMIN): disk-full case skipped";
  }
  // Free space left before the write: from nothing to enough for everything.
  int errors = 0, complete = 0;
  for (int freeKb : {0, 2, 6, 12, 20, 40, 60}) {
    fs::remove_all(mnt + "/fill"), fs::remove_all(mnt + "/out");
    const size_t fill = size_t(std::max(0, 60 - freeKb)) * 1024;
    if (fill > 0) writeBytes(mnt + "/fill", std::string(fill, 'x'));
    const std::string out = mnt + "/out";
    const std::string got = outcomeOf([&] { writeRegistration(out, reg, params); });
    recordCase("fault: disk full while writing, ~" + std::to_string(freeKb) + " KiB free", got);
    if (got == "ok") {
      ++complete;
      EXPECT_EQ(filesIn(out), kResultFiles);
    } else {
      ++errors;
      EXPECT_EQ(got.rfind("IoError: io: " + out, 0), 0u) << got;
      EXPECT_TRUE(got.find("disk full") != std::string::npos || got.find("cannot create") != std::string::npos) << got;
    }
    expectNothingHalfWritten(out, got);
  }
  EXPECT_GT(errors, 0) << "no write ever failed: the fill did not reach the limit";
  EXPECT_GT(complete, 0) << "no write ever succeeded: the space was never enough";
}

// Rewriting a result folder (register --force, a GUI re-run) on a disk that fills up: the folder
// keeps the earlier run whole (all four files are written as .part before any replaces its old
// version) or holds the new one; never the old transforms.json next to a new report.json.
TEST(FaultDiskFull, RewritingAResultFolderNeverMixesTwoRuns) {
  const std::string dir = scratchDir("diskfull-rewrite");
  RegistrationParams params;
  params.regionalEnabled = false;
  const auto f = [&](int i) { return corpusPath("tiny/section-0" + std::to_string(i) + ".tif"); };
  const StackRegistration a = registerStack({f(1), f(2), f(3)}, {kRoi}, params, Progress::none());
  const StackRegistration b = registerStack({f(1), f(3), f(4)}, {kRoi}, params, Progress::none());
  const std::string mnt = dir + "/small";
  fs::create_directories(mnt);
  SmallTmpfs tmpfs(mnt);
  if (!tmpfs.ok()) GTEST_SKIP() << "cannot mount a 64k tmpfs here: case skipped";
  int mixed = 0, failedRewrites = 0;
  for (int freeKb = 0; freeKb <= 24; freeKb += 4) {
    fs::remove_all(mnt + "/fill"), fs::remove_all(mnt + "/out");
    const std::string out = mnt + "/out";
    writeRegistration(out, a, params);
    const auto used = fs::space(mnt).capacity - fs::space(mnt).available;
    const int64_t fill = int64_t(64 * 1024) - int64_t(used) - freeKb * 1024;
    if (fill > 0) writeBytes(mnt + "/fill", std::string(size_t(fill), 'x'));
    const std::string got = outcomeOf([&] { writeRegistration(out, b, params); });
    if (got == "ok") continue;
    const StackTransforms t = readTransformsJson(out + "/transforms.json");
    const Json report = readJsonFile(out + "/report.json");
    const bool isA = t.files == a.files, reportIsB = report == Json::parse(reportToJson(b).dump(2));
    ++failedRewrites;
    EXPECT_TRUE(isA) << "a failed rewrite lost the earlier run: " << got;
    EXPECT_FALSE(anyPart(out)) << got;
    if (isA && reportIsB) {
      ++mixed;
      recordCase("fault: rewrite on a full disk, ~" + std::to_string(freeKb) + " KiB free",
                 got + "; old transforms.json kept next to the new report.json");
    }
  }
  EXPECT_EQ(mixed, 0) << "the folder mixed two runs";
  EXPECT_GT(failedRewrites, 0) << "no rewrite ever failed: the fill did not reach the limit";
}

}  // namespace
}  // namespace wsi::robust
