// wsistack-cli suggest: candidate vessels on a slide (reference slice) at low magnification, one
// "x,y,w,h,name,score" line each in level-0 px, best first — the boxes `register --roi` takes.
#include <cstdio>
#include <optional>

#include "app/cli/Commands.h"
#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/io/SlideFactory.h"
#include "core/vessel/SuggestTruth.h"
#include "core/vessel/VesselSuggest.h"

namespace wsi::cli {
namespace {

struct SuggestOptions {
  std::string slide, paramsFile, json, truth;
  std::optional<double> minRadiusUm, minRadiusPx, minScore;
  std::optional<int> maxCount;
  bool quiet = false;
};

SuggestParams collectParams(const SuggestOptions& o) {
  SuggestParams p;
  if (!o.paramsFile.empty()) p = paramsFromJson<SuggestParams>(readJsonFile(o.paramsFile), o.paramsFile);
  if (o.minRadiusUm) p.minRadiusUm = *o.minRadiusUm;
  if (o.minRadiusPx) p.minRadiusPx = *o.minRadiusPx, p.minRadiusUm = o.minRadiusUm ? p.minRadiusUm : 0;
  if (o.minScore) p.minScore = *o.minScore;
  if (o.maxCount) p.maxCount = *o.maxCount;
  check::throwIfInvalid(p.validate(), o.paramsFile.empty() ? "suggestion parameters" : o.paramsFile);
  return p;
}

// The section of the generated stack `o.truth` that `o.slide` is; UsageError when it is none.
int truthSection(const SuggestOptions& o, const GroundTruth& truth) {
  const int section = truthSectionOf(truth, o.slide);
  if (section < 0) throw UsageError(o.slide, "not a section of the generated stack " + o.truth);
  return section;
}

void printTruth(const SuggestTruthScore& t) {
  std::fprintf(stderr,
               "wsistack-cli: truth: section %d: %d of %d lumen(s) of radius >= %.0f px found (%d of %d with "
               "content), %d of %zu suggestion(s) on a lumen\n",
               t.section + 1, t.found, t.sought, t.minRadiusPx, t.foundWithContent, t.soughtWithContent, t.rightCount,
               t.right.size());
  for (const auto& l : t.lumens)
    if (!l.foundBy && l.radiusPx >= t.minRadiusPx)
      std::fprintf(stderr, "wsistack-cli: truth: missed %s at %.0f,%.0f (radius %.0f px, content %.0f %%)\n",
                   l.id.c_str(), l.centre.x, l.centre.y, l.radiusPx, 100 * l.contentFraction);
}

void run(const SuggestOptions& o) {
  const SuggestParams params = collectParams(o);
  std::optional<GroundTruth> truth;
  if (!o.truth.empty()) truth = readGroundTruth(o.truth);
  const int section = truth ? truthSection(o, *truth) : -1;
  const SlidePtr slide = openSlide(o.slide);
  ConsoleProgress sink(o.quiet);
  Progress progress(&sink, &cancelToken());
  const SuggestResult r = suggestVessels(*slide, params, progress);
  for (const auto& n : r.notes) std::fprintf(stderr, "wsistack-cli: note: %s\n", n.c_str());
  for (const auto& s : r.suggestions)
    std::printf("%d,%d,%d,%d,%s,%.3f\n", s.box0.x, s.box0.y, s.box0.width, s.box0.height, s.name.c_str(), s.score);
  if (r.suggestions.empty())
    std::fprintf(stderr, "wsistack-cli: no vessel found (%d candidate region(s) looked at, none scored %.2f or more)\n",
                 r.candidates, params.minScore);
  std::optional<SuggestTruthScore> score;
  if (truth) {
    score = scoreSuggestions(r, *truth, section, params.minRadiusPx);
    printTruth(*score);
  }
  if (!o.json.empty()) {
    Json j = suggestionsToJson(r);
    j["slide"] = pathToJson(o.slide);
    j["params"] = Json(params);
    if (score) j["truth"] = suggestTruthToJson(*score), j["truth"]["stack"] = pathToJson(o.truth);
    writeJsonFile(o.json, j);
  }
}

}  // namespace

void addSuggestCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("suggest",
                                 "Suggest vessel ROIs on a slide: x,y,w,h,name,score per line (level-0 px), "
                                 "best first");
  auto o = std::make_shared<SuggestOptions>();
  cmd->add_option("slide", o->slide, "The slide (usually the stack's reference slice)")->required();
  cmd->add_option("--min-radius-um", o->minRadiusUm, "Smallest lumen radius sought, um (needs the slide's um/px)");
  cmd->add_option("--min-radius-px", o->minRadiusPx, "Smallest lumen radius sought, level-0 px (default 10)");
  cmd->add_option("--max", o->maxCount, "At most this many suggestions (default 10)");
  cmd->add_option("--min-score", o->minScore, "Leave out suggestions scoring below this (default 0.25)");
  cmd->add_option("--params", o->paramsFile, "Suggestion parameters (JSON, SuggestParams keys)");
  cmd->add_option("--json", o->json, "Also write the suggestions with their score parts to this JSON file");
  cmd->add_option("--truth", o->truth,
                  "A generated stack (synth) the slide is a section of: score the suggestions against its lumens");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines");
  cmd->callback([o] { run(*o); });
}

}  // namespace wsi::cli
