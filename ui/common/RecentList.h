#pragma once
// The one most-recently-used list behind File ▸ Recent Stacks and File ▸ Recent Projects: entries in
// QSettings under one key, newest first, no duplicates, at most kMaxEntries.
#include <QString>
#include <QStringList>

namespace wsi::ui {

class RecentList {
 public:
  static constexpr int kMaxEntries = 8;
  explicit RecentList(QString settingsKey) : m_key(std::move(settingsKey)) {}
  QStringList entries() const;
  // Moves `entry` to the front (adding it when new) and drops the oldest beyond kMaxEntries; returns
  // the new list.
  QStringList add(const QString& entry) const;

 private:
  QString m_key;
};

}  // namespace wsi::ui
