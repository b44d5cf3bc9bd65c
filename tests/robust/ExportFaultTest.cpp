// Fault injection for exports (core/export): a cancel at random moments and a full disk leave
// nothing of the export behind, and the registration it reads stays as it was.
#include <gtest/gtest.h>

#include <sys/mount.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "core/export/Export.h"
#include "core/register/RegistrationIo.h"
#include "tests/robust/BadCorpus.h"
#include "tests/robust/RobustUtil.h"

namespace wsi::robust {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::vector<std::string> filesUnder(const std::string& dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path().string());
  return out;
}

// A whole-tissue registration of the four tiny sections, written to `dir`.
std::string registration(const std::string& dir) {
  std::vector<std::string> files;
  for (int i = 1; i <= 4; ++i) files.push_back(corpusPath("tiny/section-0" + std::to_string(i) + ".tif"));
  RegistrationParams p;
  p.regionalEnabled = false;
  const StackRegistration reg = registerStack(files, {{"v1", cv::Rect(300, 300, 400, 400)}}, p, Progress::none());
  writeRegistration(dir + "/reg", reg, p);
  return dir + "/reg";
}

TEST(FaultExport, CancelAtRandomMomentsLeavesNothing) {
  const std::string dir = scratchDir("export-cancel");
  const std::string reg = registration(dir);
  const std::string transforms = readBytes(reg + "/transforms.json");
  const ExportInput input = exportInputFromFolder(reg);
  ExportParams params;
  params.kind = ExportKind::WholeStack;
  const auto t0 = Clock::now();
  runExport(input, params, dir + "/full", Progress::none());
  const double full = std::chrono::duration<double>(Clock::now() - t0).count();
  const unsigned seed = std::random_device{}();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> delay(0.0, 1.2 * full);
  int cancelled = 0, finished = 0;
  for (int k = 0; k < 5; ++k) {
    const std::string out = dir + "/out-" + std::to_string(k);
    CancelToken token;
    const double d = delay(rng);
    std::thread canceller([&] {
      std::this_thread::sleep_for(std::chrono::duration<double>(d));
      token.cancel();
    });
    Progress progress(nullptr, &token);
    const std::string got = outcomeOf([&] { runExport(input, params, out, progress); });
    canceller.join();
    if (got == "Cancelled") {
      ++cancelled;
      EXPECT_TRUE(filesUnder(out).empty()) << "left after a cancel at " << d << " s: " << filesUnder(out).size();
    } else {
      ++finished;
      EXPECT_EQ(got, "ok");
      EXPECT_EQ(filesUnder(out).size(), filesUnder(dir + "/full").size());
    }
  }
  EXPECT_EQ(readBytes(reg + "/transforms.json"), transforms);
  recordCase("fault: export whole-stack cancelled at 5 random moments (seed " + std::to_string(seed) + ")",
             std::to_string(cancelled) + " cancelled, " + std::to_string(finished) + " finished (full export " +
                 std::to_string(full) + " s); nothing left after a cancel, registration unchanged");
}

TEST(FaultExport, FullDiskIsAClearErrorAndLeavesNothing) {
  const std::string dir = scratchDir("export-diskfull");
  const std::string reg = registration(dir);
  const ExportInput input = exportInputFromFolder(reg);
  const std::string mnt = dir + "/small";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=256k") != 0) {
    recordCase("fault: export on a full disk (tmpfs 256k)", "skipped: cannot mount a tmpfs (not root)");
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root): export disk-full case skipped";
  }
  struct Unmount {
    std::string dir;
    ~Unmount() { ::umount2(dir.c_str(), MNT_DETACH); }
  } unmount{mnt};
  for (const ExportKind kind : {ExportKind::RoiStack, ExportKind::WholeStack, ExportKind::Transforms}) {
    for (int freeKb : {4, 64, 200}) {
      fs::remove_all(mnt + "/fill"), fs::remove_all(mnt + "/out");
      writeBytes(mnt + "/fill", std::string(size_t(252 - freeKb) * 1024, 'x'));
      ExportParams params;
      params.kind = kind;
      const std::string out = mnt + "/out";
      std::optional<ExportResult> res;
      const std::string got = outcomeOf([&] { res = runExport(input, params, out, Progress::none()); });
      recordCase(
          std::string("fault: export ") + toString(kind) + " on a full disk, ~" + std::to_string(freeKb) + " KiB free",
          res ? "ok: " + std::to_string(res->files.size()) + " file(s)" : got);
      if (res) {
        for (const auto& f : res->files) EXPECT_TRUE(fs::exists(f)) << f;
        continue;
      }
      EXPECT_EQ(got.rfind("IoError: io: " + out, 0), 0u) << got;
      EXPECT_TRUE(got.find("disk full") != std::string::npos || got.find("cannot") != std::string::npos) << got;
      EXPECT_TRUE(filesUnder(out).empty()) << toString(kind) << ": files left after a failed export";
    }
  }
}

}  // namespace
}  // namespace wsi::robust
