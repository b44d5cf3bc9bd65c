#pragma once
// A least-recently-used cache of decoded tiles, bounded in bytes. GUI thread only.
#include <QImage>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <unordered_map>

namespace wsi::ui {

struct TileKey {
  const void* slide = nullptr;  // the SlideSource the tile comes from
  int level = 0;
  int tx = 0, ty = 0;  // tile column/row in the level's own coordinates
  bool operator==(const TileKey&) const = default;
};

struct TileKeyHash {
  size_t operator()(const TileKey& k) const {
    size_t h = std::hash<const void*>()(k.slide);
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
