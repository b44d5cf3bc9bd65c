#include "ui/common/RecentList.h"

#include <QSettings>

namespace wsi::ui {

QStringList RecentList::entries() const { return QSettings().value(m_key).toStringList(); }

QStringList RecentList::add(const QString& entry) const {
  QStringList recent = entries();
  recent.removeAll(entry);
  recent.prepend(entry);
  while (recent.size() > kMaxEntries) recent.removeLast();
  QSettings().setValue(m_key, recent);
  return recent;
}

}  // namespace wsi::ui
