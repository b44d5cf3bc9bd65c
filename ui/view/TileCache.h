#pragma once
// A least-recently-used cache of decoded tiles, bounded in bytes. GUI thread only.
#include <QImage>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <unordered_map>

#include "core/io/SlideSource.h"

namespace wsi::ui {

// Which slide a tile comes from (issue 16). A slide's address alone is not its identity: once a
// stack is closed, a new slide can be allocated where an old one was, and the cache would serve
// the old slide's tiles. The id stays the same while the same slide object lives (switching
// between sections keeps their tiles) and is new for a slide at a freed address.
class SlideIds {
 public:
  std::uint64_t idOf(const SlidePtr& slide);  // 0 for none

 private:
  struct Known {
    std::weak_ptr<const SlideSource> slide;
    std::uint64_t id = 0;
  };
  std::unordered_map<const SlideSource*, Known> m_known;
  std::uint64_t m_next = 1;
};

struct TileKey {
  std::uint64_t slide = 0;  // SlideIds::idOf the SlideSource the tile comes from
  int level = 0;
  int tx = 0, ty = 0;  // tile column/row in the level's own coordinates
  bool operator==(const TileKey&) const = default;
};

struct TileKeyHash {
  size_t operator()(const TileKey& k) const {
    size_t h = std::hash<std::uint64_t>()(k.slide);
    for (int v : {k.level, k.tx, k.ty}) h = h * 1000003u ^ std::hash<int>()(v);
    return h;
  }
};

using TilePtr = std::shared_ptr<const QImage>;

class TileCache {
 public:
  explicit TileCache(size_t maxBytes) : m_maxBytes(maxBytes) {}

  // The tile, marked as most recently used; null if absent.
  TilePtr get(const TileKey& key);
  bool contains(const TileKey& key) const { return m_index.count(key) != 0; }
  void put(const TileKey& key, TilePtr tile);
  void clear();

  size_t bytes() const { return m_bytes; }
  size_t maxBytes() const { return m_maxBytes; }
  size_t size() const { return m_index.size(); }

 private:
  struct Entry {
    TileKey key;
    TilePtr tile;
    size_t bytes;
  };
  void evict();

  size_t m_maxBytes;
  size_t m_bytes = 0;
  std::list<Entry> m_lru;  // front = most recent
  std::unordered_map<TileKey, std::list<Entry>::iterator, TileKeyHash> m_index;
};

}  // namespace wsi::ui
