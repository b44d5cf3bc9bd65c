#pragma once
// A form generated from a JSON object (normally a Params struct's JSON): bool → QCheckBox,
// integer → QSpinBox, number → QDoubleSpinBox, string → QLineEdit or, where `choices` lists the
// allowed values, QComboBox; nested objects → group boxes with their own form. The ranges of the
// spin boxes are wide: the Params struct's validate() is the judge of values. Keys are laid out in
// alphabetical order (nlohmann::json sorts them), except the paths listed in `first`, which come
// first within their object in the order given.
#include <functional>
#include <map>

#include <QString>
#include <QStringList>
#include <QWidget>

#include "core/common/Json.h"

namespace wsi::ui {

class JsonForm : public QWidget {
  Q_OBJECT
 public:
  struct Options {
    std::map<std::string, QStringList> choices;  // dotted path ("regional.fit") → allowed strings
    std::vector<std::string> hidden;             // no editor; keep the value of the last setValue() (or the shape's)
    std::vector<std::string> first;              // dotted paths laid out first within their object
  };
  JsonForm(const Json& shape, Options options, QWidget* parent = nullptr);

  // The current values, with the shape's keys and types.
  Json value() const;
  // Sets the editors from `j` (keys missing in `j` are left as they are).
  void setValue(const Json& j);
  // The editor of a dotted path ("regional.levels"), or nullptr.
  QWidget* editor(const std::string& path) const;
  // Marks the editors of these paths as invalid (red frame) and clears the others' marks.
  void markInvalid(const std::vector<std::string>& paths);

 private:
  struct Field {
    Json::value_t type;
    QWidget* widget;
  };
  QWidget* build(const Json& shape, const std::string& prefix);
  QWidget* makeEditor(const Json& v, const std::string& path);
  Json read(const Json& shape, const std::string& prefix) const;
  std::vector<std::string> orderedKeys(const Json& object, const std::string& prefix) const;
  bool isHidden(const std::string& path) const;

  Json m_shape;
  Options m_options;
  Json m_hiddenValues;  // values of the hidden paths, by JSON pointer
  QObject* m_wheelGuard;
  std::map<std::string, Field> m_fields;
};

// "siftOctaveLayers" → "Sift octave layers".
QString labelFromKey(const std::string& key);

}  // namespace wsi::ui
