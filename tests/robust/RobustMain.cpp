// gtest main of wsistack_robust_tests: builds the corpus once and prints the case table at the end.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <vector>

#include "core/common/Error.h"
#include "tests/robust/BadCorpus.h"
#include "tests/robust/RobustUtil.h"

namespace wsi::robust {
namespace {

struct Row {
  std::string name, outcome;
};
std::mutex g_mutex;
std::vector<Row> g_rows;

class TableEnvironment : public ::testing::Environment {
 public:
  void TearDown() override {
    std::printf("\n=== robustness cases (%zu) ===\n%-58s | outcome\n", g_rows.size(), "case");
    for (const auto& r : g_rows) {
      std::string o = r.outcome;
      for (char& c : o)
        if (c == '\n') c = ' ';
      if (o.size() > 220) o = o.substr(0, 217) + "...";
      std::printf("%-58s | %s\n", r.name.c_str(), o.c_str());
    }
  }
};

}  // namespace

const std::string& corpus() {
  static const std::string root = makeBadCorpus(WSI_ROBUST_CORPUS_DIR);
  return root;
}

std::string corpusPath(const std::string& relative) { return corpus() + "/" + relative; }

std::string outcomeOf(const std::function<void()>& fn) {
  try {
    fn();
    return "ok";
  } catch (const IoError& e) {
    return std::string("IoError: ") + e.what();
  } catch (const UsageError& e) {
    return std::string("UsageError: ") + e.what();
  } catch (const Cancelled& e) {
    return "Cancelled";
  } catch (const std::exception& e) {
    return std::string("std::exception: ") + e.what();
  }
}

void recordCase(const std::string& name, const std::string& outcome) {
  const std::lock_guard lock(g_mutex);
  g_rows.push_back({name, outcome});
}

std::string scratchDir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(WSI_TEST_TMP_DIR) / "robust" / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace wsi::robust

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new wsi::robust::TableEnvironment);
  return RUN_ALL_TESTS();
}
