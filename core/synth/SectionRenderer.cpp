#include "core/synth/SectionRenderer.h"

#include <array>
#include <cmath>

#include <opencv2/core/utility.hpp>

namespace wsi::synth {
namespace {

constexpr int kTile = 128;
constexpr int kMaxList = 32;

inline float smoothstep(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.f, 1.f);
  return t * t * (3.f - 2.f * t);
}

const std::array<uint8_t, 2048>& odLut() {
  static const std::array<uint8_t, 2048> lut = [] {
    std::array<uint8_t, 2048> t{};
    for (int i = 0; i < 2048; ++i) t[i] = uint8_t(std::lround(255.0 * std::pow(10.0, -(i + 0.5) / 256.0)));
    return t;
  }();
  return lut;
}

// What one tile needs: culled artefacts, vessels, debris.
struct TileCtx {
  const SectionModel* m = nullptr;
  const StainProtocol* P = nullptr;
  const Artefact* arts[kMaxList];
  int nArts = 0;
  const VesselSlice* ves[kMaxList];
  int nVes = 0;
  const Debris* deb[kMaxList];
  int nDeb = 0;
  bool glassOnly = false;  // the tile cannot touch the tissue: glass and debris only
};

TileCtx cull(const SectionModel& m, const cv::Rect& tile) {
  TileCtx c;
  c.m = &m;
  c.P = &m.protocol();
  for (const Artefact& a : m.artefacts())
    if ((a.influence & tile).area() > 0 && c.nArts < kMaxList) c.arts[c.nArts++] = &a;
  for (const Debris& d : m.debris())
    if ((d.bbox & tile).area() > 0 && c.nDeb < kMaxList) c.deb[c.nDeb++] = &d;
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (int k = 0; k < 4; ++k) {
    float bx, by;
    MapState st;
    m.toBlock(float(tile.x + (k & 1) * tile.width), float(tile.y + (k >> 1) * tile.height), bx, by, st, nullptr, 0);
    x0 = std::min(x0, bx), y0 = std::min(y0, by), x1 = std::max(x1, bx), y1 = std::max(y1, by);
  }
  const float pad = m.maxDisplacement() + 2;
  // Outline noise adds at most 4 px and the grid is bilinear: 16 px of slack is safe.
  c.glassOnly = m.field().maxSdfIn(x0 - pad, y0 - pad, x1 + pad, y1 + pad) < -(pad + 24.f);
  for (const VesselSlice& v : m.vessels()) {
    const float o = v.outer() + pad;
    if (v.cx + o > x0 && v.cx - o < x1 && v.cy + o > y0 && v.cy - o < y1 && c.nVes < kMaxList) c.ves[c.nVes++] = &v;
  }
  return c;
}

inline void shadeNucleus(const StainProtocol& P, float nuc, float kind, float fine, float epi, Conc& k) {
  if (kind < 0.f && P.cellDab > 0.f) {  // a positive cell (CD31+ capillary endothelium)
    k.d += P.cellDab * nuc * (0.6f + 0.6f * fine), k.h += P.cellHem * nuc;
    return;
  }
  const float kk = kind < 0.f ? 0.8f : kind;  // kind is in [0.624, 1) for the others
  k.h += nuc * kk * (0.25f + 0.6f * fine * fine + 0.2f * epi) * P.nucleusHem;
  if (kk < 0.624f + 0.376f * P.ki67Fraction) k.d += P.ki67Dab * nuc * (0.7f + 0.5f * fine);
}

// Stain concentrations of the block at (bx, by) under the section's protocol; false outside the
// tissue. Sets the lumen bit of every tube whose lumen holds the point, and its content bit where
// the lumen's content covers it. (Every factor of "combined" is 1 or the original constant, so that
// protocol renders bit for bit as the generator did before protocols existed.)
inline bool shade(const TileCtx& c, float bx, float by, Conc& k, unsigned& lumen, unsigned& content) {
  const StainProtocol& P = *c.P;
  const TissueField& field = c.m->field();
  const FieldSample f = field.sample(bx, by);
  if (f.sdf < -8.f) return false;
  const int ix = int(std::floor(bx)), iy = int(std::floor(by));
  const float med = field.medium().at(ix, iy),
              fine = field.fine().at(ix + field.fineOffsetX(), iy + field.fineOffsetY());
  const float sdf = f.sdf + (med - 0.5f) * 8.f;
  if (sdf <= 0.f) return false;
  const float alpha = std::min(1.f, sdf * 0.7f);
  k.e = (0.03f + 0.06f * f.tone + 0.03f * med + 0.015f * fine) * P.cytoEosin;
  k.n = (0.015f + 0.04f * f.tone * med) * P.neutral;
  k.h = (0.004f + 0.012f * fine + f.epi * (0.06f + 0.06f * med)) * P.tissueHem;
  k.d += P.backgroundDab * (0.5f + f.tone);
  const float ph = f.phase - std::floor(f.phase), tri = std::fabs(ph - 0.5f) * 2.f;
  const float fib = smoothstep(0.6f, 0.9f, tri) * (1.f - f.epi) * smoothstep(0.45f, 0.7f, 0.4f * f.tone + 0.8f * med);
  k.e += P.fibreEosin * fib, k.n += P.fibreNeutral * fib;
  float kind = 0.f;
  const float nuc = field.nucleus(bx, by, kind);
  if (nuc > 0.f) shadeNucleus(P, nuc, kind, fine, f.epi, k);
  unsigned here = 0;                    // the lumens holding the point
  const VesselSlice* filled = nullptr;  // the first lumen holding the point that has content
  float fu = 0, fv = 0, fr = 1;
  for (int i = 0; i < c.nVes; ++i) {
    const VesselSlice& v = *c.ves[i];
    const float dx = bx - v.cx, dy = by - v.cy, o = v.outer();
    if (dx > o || dx < -o || dy > o || dy < -o) continue;
    const float al = (dx * v.dx + dy * v.dy) * v.cosTilt, pe = dy * v.dx - dx * v.dy;
    float rr = v.r * (0.95f + 0.1f * med);
    if (v.rag > 0.f) rr += v.r * v.rag * (2.f * field.medium().at((ix >> 1) + 173, (iy >> 1) + 59) - 1.f);
    const float rho = std::sqrt(al * al + pe * pe);
    if (rho < rr) {
      here |= 1u << v.tube;
      if (!filled && v.content.fill > 0.f) filled = &v, fu = al / rr, fv = pe / rr, fr = rr;
    } else if (rho < rr + v.wall) {
      const float fade = P.wallDabFade > 0.f ? 1.f - P.wallDabFade * (rho - rr) / v.wall : 1.f;
      k.d += P.wallDab * (0.6f + 0.7f * fine) * fade, k.h += P.wallHem;
      if (P.wallEosin > 0.f) k.e += P.wallEosin * (0.6f + 0.6f * med);
    } else if (rho < rr + v.wall + v.sma) {
      k.r += P.smaRed * (0.6f + 0.6f * med);
      if (P.smaEosin > 0.f) k.e += P.smaEosin * (0.6f + 0.6f * med);
    }
  }
  if (here) {
    lumen |= here;
    k = Conc{
        P.lumenHem * (0.006f + 0.01f * fine), P.lumenEosin * (0.01f + 0.015f * med), 0.f, 0.f, P.lumenNeutral, 0.f};
    if (filled && content::addContent(filled->content, c.m->cellLattice(), P, fu, fv, fr, bx, by, med, fine, k))
      content |= here;  // covers every lumen holding the point (a branch inside its parent)
  }
  k.h *= alpha, k.e *= alpha, k.d *= alpha, k.r *= alpha, k.n *= alpha, k.b *= alpha;
  return true;
}

inline void addDebris(const TileCtx& c, float x, float y, Conc& k) {
  for (int i = 0; i < c.nDeb; ++i) {
    const Debris& d = *c.deb[i];
    const float dx = x - d.cx, dy = y - d.cy, ca = d.cosA, sa = d.sinA;
    const float lx = (dx * ca + dy * sa) / d.rx, ly = (dy * ca - dx * sa) / d.ry, q = lx * lx + ly * ly;
    if (q >= 1.2f) continue;
    const float lim = 0.8f + 0.4f * c.m->field().medium().at(int(x * 0.5f), int(y * 0.5f));
    if (q >= lim) continue;
    const float a = std::min(1.f, (lim - q) * std::min(d.rx, d.ry) / (2.f * d.edge));
    k.h += a * d.od[0], k.e += a * d.od[1], k.d += a * d.od[2], k.r += a * d.od[3];
  }
}

struct StainMatrix {
  float m[3][5];
  float bg;
};

StainMatrix stainMatrix(const StainScale& s) {
  const float sc[5] = {s.hematoxylin, s.eosin, s.dab, s.red, 1.f};
  StainMatrix r{};
  for (int ch = 0; ch < 3; ++ch)
    for (int st = 0; st < 5; ++st) r.m[ch][st] = s.vectors.v[st][ch] * sc[st];
  r.bg = s.background;
  return r;
}

void renderTile(const SectionModel& m, const StainMatrix& sm, const cv::Rect& tile, const cv::Point& origin,
                cv::Mat& rgb) {
  const TileCtx c = cull(m, tile);
  const auto& lut = odLut();
  const TissueField& field = m.field();
  for (int y = tile.y; y < tile.br().y; ++y) {
    uint8_t* out = rgb.ptr<uint8_t>(y - origin.y) + 3 * (tile.x - origin.x);
    for (int x = tile.x; x < tile.br().x; ++x, out += 3) {
      MapState st;
      float bx = 0, by = 0;
      if (!c.glassOnly) m.toBlock(float(x), float(y), bx, by, st, c.arts, c.nArts);
      Conc k;
      unsigned lumen = 0, content = 0;
      bool tissue = false;
      if (!st.white && !c.glassOnly) {
        tissue = shade(c, bx, by, k, lumen, content);
        if (st.doubled) {
          Conc k2;
          if (shade(c, st.x2, st.y2, k2, lumen, content))
            k.h += k2.h, k.e += k2.e, k.d += k2.d, k.r += k2.r, k.n += k2.n, k.b += k2.b;
        }
        if (st.density != 1.f) {
          const float g = std::sqrt(std::max(st.density, 0.2f));
          k.h *= g, k.e *= g, k.d *= g, k.r *= g, k.n *= g, k.b *= g;
        }
      }
      if (c.nDeb && !tissue && !st.white) addDebris(c, float(x), float(y), k);  // on the glass only
      const float bg = sm.bg * (0.8f + 0.4f * field.fine().at(x, y)) + k.n;
      for (int ch = 0; ch < 3; ++ch) {
        const float od =
            bg + sm.m[ch][0] * k.h + sm.m[ch][1] * k.e + sm.m[ch][2] * k.d + sm.m[ch][3] * k.r + sm.m[ch][4] * k.b;
        out[ch] = lut[std::min(2047, int(od * 256.f))];
      }
    }
  }
}

template <class Fn>
void forTiles(const cv::Rect& rect, Fn fn) {
  const int tx = (rect.width + kTile - 1) / kTile, ty = (rect.height + kTile - 1) / kTile;
  cv::parallel_for_(cv::Range(0, tx * ty), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end; ++i) {
      const cv::Rect t(rect.x + (i % tx) * kTile, rect.y + (i / tx) * kTile, kTile, kTile);
      fn(t & rect);
    }
  });
}

}  // namespace

void renderSection(const SectionModel& model, const cv::Rect& rect, cv::Mat& rgb) {
  rgb.create(rect.size(), CV_8UC3);
  const StainMatrix sm = stainMatrix(model.stain());
  forTiles(rect, [&](const cv::Rect& t) { renderTile(model, sm, t, rect.tl(), rgb); });
}

cv::Mat renderLumenMask(const SectionModel& model, int tube, const cv::Rect& rect, cv::Mat* contentMask) {
  cv::Mat mask(rect.size(), CV_8U, cv::Scalar(0));
  if (contentMask) *contentMask = cv::Mat(rect.size(), CV_8U, cv::Scalar(0));
  forTiles(rect, [&](const cv::Rect& t) {
    const TileCtx c = cull(model, t);
    for (int y = t.y; y < t.br().y; ++y) {
      uint8_t* out = mask.ptr<uint8_t>(y - rect.y) + (t.x - rect.x);
      uint8_t* cont = contentMask ? contentMask->ptr<uint8_t>(y - rect.y) + (t.x - rect.x) : nullptr;
      for (int x = t.x; x < t.br().x; ++x, ++out) {
        MapState st;
        float bx, by;
        model.toBlock(float(x), float(y), bx, by, st, c.arts, c.nArts);
        if (st.white) continue;
        Conc k;
        unsigned lumen = 0, lumen2 = ~0u, content = 0, content2 = 0;
        shade(c, bx, by, k, lumen, content);
        if (st.doubled) lumen2 = 0, shade(c, st.x2, st.y2, k, lumen2, content2);
        if (!((lumen & lumen2) >> tube & 1u)) continue;
        *out = 255;
        if (cont && (content >> tube & 1u)) cont[x - t.x] = 255;
      }
    }
  });
  return mask;
}

}  // namespace wsi::synth
