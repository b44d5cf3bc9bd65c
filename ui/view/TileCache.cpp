#include "ui/view/TileCache.h"

namespace wsi::ui {

std::uint64_t SlideIds::idOf(const SlidePtr& slide) {
  if (!slide) return 0;
  Known& k = m_known[slide.get()];
  if (k.id == 0 || k.slide.expired() || k.slide.lock() != slide) k = Known{slide, m_next++};
  if (m_known.size() > 256) std::erase_if(m_known, [](const auto& e) { return e.second.slide.expired(); });
  return k.id;
}

TilePtr TileCache::get(const TileKey& key) {
  auto it = m_index.find(key);
  if (it == m_index.end()) return nullptr;
  m_lru.splice(m_lru.begin(), m_lru, it->second);
  return it->second->tile;
}

void TileCache::put(const TileKey& key, TilePtr tile) {
  if (!tile) return;
  auto it = m_index.find(key);
  if (it != m_index.end()) {
    m_bytes -= it->second->bytes;
    m_lru.erase(it->second);
    m_index.erase(it);
  }
  const size_t bytes = static_cast<size_t>(tile->sizeInBytes()) + sizeof(Entry);
  m_lru.push_front(Entry{key, std::move(tile), bytes});
  m_index.emplace(key, m_lru.begin());
  m_bytes += bytes;
  evict();
}

void TileCache::clear() {
  m_lru.clear();
  m_index.clear();
  m_bytes = 0;
}

void TileCache::evict() {
  // Keep at least the newest tile even when it alone exceeds the budget.
  while (m_bytes > m_maxBytes && m_lru.size() > 1) {
    const Entry& last = m_lru.back();
    m_bytes -= last.bytes;
    m_index.erase(last.key);
    m_lru.pop_back();
  }
}

}  // namespace wsi::ui
