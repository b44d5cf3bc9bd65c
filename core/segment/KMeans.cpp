// K-means on intensity: the simple alternative to Mumford-Shah (see Segmenter.h).
#include <cmath>

#include "core/segment/Segmenter.h"

namespace wsi {

SegmentResult segmentKMeans(const cv::Mat& darkness, const cv::Mat& mask, const SegmentParams& params) {
  const int tissue = cv::countNonZero(mask);
  const int stride = std::max(1, tissue / params.kmeansSamples);
  std::vector<float> samples;
  samples.reserve(tissue / stride + 1);
  int seen = 0;
  for (int y = 0; y < darkness.rows; ++y) {
    const float* d = darkness.ptr<float>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = 0; x < darkness.cols; ++x)
      if (m[x] && seen++ % stride == 0) samples.push_back(d[x]);
  }
  const int k = std::min<int>(params.phases, int(samples.size()));
  cv::Mat data(int(samples.size()), 1, CV_32F, samples.data()), labels, centres;
  cv::RNG saved = cv::theRNG();  // cv::kmeans draws from the thread's RNG: seed it, then restore
  cv::theRNG() = cv::RNG(params.seed);
  cv::kmeans(data, k, labels, cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3), 3,
             cv::KMEANS_PP_CENTERS, centres);
  cv::theRNG() = saved;

  SegmentResult r;
  r.labels = cv::Mat(darkness.size(), CV_8U, cv::Scalar(255));
  for (int y = 0; y < darkness.rows; ++y) {
    const float* d = darkness.ptr<float>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    uint8_t* l = r.labels.ptr<uint8_t>(y);
    for (int x = 0; x < darkness.cols; ++x) {
      if (!m[x]) continue;
      int best = 0;
      for (int c = 1; c < k; ++c)
        if (std::abs(d[x] - centres.at<float>(c)) < std::abs(d[x] - centres.at<float>(best))) best = c;
      l[x] = uint8_t(best);
    }
  }
  finishSegmentation(darkness, mask, r, params.phases);
  return r;
}

}  // namespace wsi
