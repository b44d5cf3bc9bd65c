// Multiphase piecewise-constant Mumford-Shah by a multi-resolution Monte Carlo minimiser
// (after Sashida et al.); the energy and the schedule are described in Segmenter.h.
#include <algorithm>
#include <cmath>

#include "core/segment/Segmenter.h"

namespace wsi {
namespace {

constexpr uint8_t kOutside = 255;

struct Level {
  cv::Mat d;     // CV_32F mean darkness of the tissue pixels of each block
  cv::Mat mask;  // CV_8U, non-zero = tissue
};

// Mask-aware 2x2 mean: a coarse pixel is tissue when at least half of its block is.
Level downsample(const Level& fine) {
  Level c;
  const int w = (fine.d.cols + 1) / 2, h = (fine.d.rows + 1) / 2;
  c.d = cv::Mat::zeros(h, w, CV_32F);
  c.mask = cv::Mat::zeros(h, w, CV_8U);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float sum = 0;
      int n = 0, total = 0;
      for (int yy = 2 * y; yy < std::min(2 * y + 2, fine.d.rows); ++yy)
        for (int xx = 2 * x; xx < std::min(2 * x + 2, fine.d.cols); ++xx, ++total)
          if (fine.mask.at<uint8_t>(yy, xx)) sum += fine.d.at<float>(yy, xx), ++n;
      if (n > 0 && 2 * n >= total) c.d.at<float>(y, x) = sum / n, c.mask.at<uint8_t>(y, x) = 255;
    }
  }
  return c;
}

class Rng {  // xorshift64*, seeded through splitmix64: small, fast, the same everywhere
 public:
  explicit Rng(std::uint64_t seed) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    m_s = (z ^ (z >> 31)) | 1;
  }
  double uniform() {
    m_s ^= m_s >> 12, m_s ^= m_s << 25, m_s ^= m_s >> 27;
    return double((m_s * 0x2545F4914F6CDD1Dull) >> 11) * (1.0 / 9007199254740992.0);
  }

 private:
  std::uint64_t m_s;
};

int nearest(float v, const std::vector<double>& means) {
  int best = 0;
  for (int k = 1; k < int(means.size()); ++k)
    if (std::abs(v - means[k]) < std::abs(v - means[best])) best = k;
  return best;
}

std::vector<double> quantileMeans(const Level& lv, int phases) {
  std::vector<float> v;
  for (int y = 0; y < lv.d.rows; ++y)
    for (int x = 0; x < lv.d.cols; ++x)
      if (lv.mask.at<uint8_t>(y, x)) v.push_back(lv.d.at<float>(y, x));
  std::vector<double> means(phases, 0.0);
  if (v.empty()) return means;
  std::sort(v.begin(), v.end());
  for (int k = 0; k < phases; ++k) means[k] = v[std::min(v.size() - 1, size_t((k + 0.5) / phases * v.size()))];
  return means;
}

void updateMeans(const Level& lv, const cv::Mat& labels, std::vector<double>& means) {
  std::vector<double> sum(means.size(), 0.0);
  std::vector<long> n(means.size(), 0);
  for (int y = 0; y < lv.d.rows; ++y) {
    const float* d = lv.d.ptr<float>(y);
    const uint8_t* l = labels.ptr<uint8_t>(y);
    for (int x = 0; x < lv.d.cols; ++x)
      if (l[x] != kOutside) sum[l[x]] += d[x], ++n[l[x]];
  }
  for (size_t k = 0; k < means.size(); ++k)
    if (n[k]) means[k] = sum[k] / n[k];
}

struct Sweeper {
  const SegmentParams& p;
  std::vector<double>& means;
  Rng& rng;

  void sweep(const Level& lv, cv::Mat& labels, double temperature) {
    static const int dx[8] = {-1, 1, 0, 0, -1, 1, -1, 1}, dy[8] = {0, 0, -1, 1, -1, -1, 1, 1};
    static const double wt[8] = {1, 1, 1, 1, M_SQRT1_2, M_SQRT1_2, M_SQRT1_2, M_SQRT1_2};
    const int phases = int(means.size());
    double count[16], energy[16];
    for (int y = 0; y < lv.d.rows; ++y) {
      uint8_t* l = labels.ptr<uint8_t>(y);
      const float* d = lv.d.ptr<float>(y);
      for (int x = 0; x < lv.d.cols; ++x) {
        if (l[x] == kOutside) continue;
        std::fill(count, count + phases, 0.0);
        double n = 0;
        for (int i = 0; i < p.neighbours; ++i) {
          const int xx = x + dx[i], yy = y + dy[i];
          if (xx < 0 || yy < 0 || xx >= lv.d.cols || yy >= lv.d.rows) continue;
          const uint8_t q = labels.at<uint8_t>(yy, xx);
          if (q != kOutside) count[q] += wt[i], n += wt[i];
        }
        int cur = l[x], best = -1;
        for (int k = 0; k < phases; ++k) {
          const double r = d[x] - means[k];
          energy[k] = r * r + p.mu * (n - count[k]);
          if (k != cur && (best < 0 || energy[k] < energy[best])) best = k;
        }
        const double dE = energy[best] - energy[cur];
        if (dE < 0 || (temperature > 0 && dE < 30 * temperature && rng.uniform() < std::exp(-dE / temperature)))
          l[x] = uint8_t(best);
      }
    }
  }
};

cv::Mat upsampleLabels(const cv::Mat& coarse, const Level& fine, const std::vector<double>& means) {
  cv::Mat out(fine.d.size(), CV_8U, cv::Scalar(kOutside));
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.cols; ++x) {
      if (!fine.mask.at<uint8_t>(y, x)) continue;
      const uint8_t c = coarse.at<uint8_t>(y / 2, x / 2);
      out.at<uint8_t>(y, x) = c != kOutside ? c : uint8_t(nearest(fine.d.at<float>(y, x), means));
    }
  }
  return out;
}

}  // namespace

SegmentResult segmentMumfordShah(const cv::Mat& darkness, const cv::Mat& mask, const SegmentParams& params,
                                 Progress& progress) {
  std::vector<Level> pyr{{darkness, mask}};
  while (int(pyr.size()) < params.levels && std::min(pyr.back().d.cols, pyr.back().d.rows) >= 16)
    pyr.push_back(downsample(pyr.back()));

  const int top = int(pyr.size()) - 1;
  std::vector<double> means = quantileMeans(pyr[top], params.phases);
  cv::Mat labels(pyr[top].d.size(), CV_8U, cv::Scalar(kOutside));
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
      if (pyr[top].mask.at<uint8_t>(y, x))
        labels.at<uint8_t>(y, x) = uint8_t(nearest(pyr[top].d.at<float>(y, x), means));

  Rng rng(params.seed);
  Sweeper sweeper{params, means, rng};
  double temperature = params.temperature;
  for (int lv = top; lv >= 0; --lv) {
    if (lv != top) labels = upsampleLabels(labels, pyr[lv], means);
    const int sweeps = std::max({1, params.minSweeps, params.sweeps >> (top - lv)});
    for (int s = 0; s < sweeps; ++s) {
      progress.check();
      sweeper.sweep(pyr[lv], labels, temperature);
      updateMeans(pyr[lv], labels, means);
      temperature *= params.cooling;
    }
  }
  SegmentResult r;
  r.labels = labels;
  finishSegmentation(darkness, mask, r, params.phases);
  return r;
}

}  // namespace wsi
