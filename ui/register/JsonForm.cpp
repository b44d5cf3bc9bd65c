#include "ui/register/JsonForm.h"

#include "ui/register/ParamLabels.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QLineEdit>
#include <QSpinBox>
#include <QVBoxLayout>

namespace wsi::ui {

QString labelFromKey(const std::string& key) {
  QString out;
  for (size_t i = 0; i < key.size(); ++i) {
    const QChar c = QChar::fromLatin1(key[i]);
    if (i == 0) out += c.toUpper();
    else if (c.isUpper()) out += QLatin1Char(' ') + c.toLower();
    else out += c;
  }
  return out;
}

namespace {

// Shows numbers as they are (0.002, 1, 1e-07) rather than with a fixed number of decimals.
class NumberSpinBox : public QDoubleSpinBox {
 public:
  NumberSpinBox() {
    setDecimals(12);
    setRange(-1e12, 1e12);
    setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
  }
  QString textFromValue(double value) const override { return locale().toString(value, 'g', 12); }
};

// In a scrolled form the wheel should scroll, not change the value under the cursor: editors take
// wheel events only when focused.
class WheelGuard : public QObject {
 public:
  using QObject::QObject;
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Wheel)
      if (auto* w = qobject_cast<QWidget*>(watched); w && !w->hasFocus()) {
        event->ignore();
        return true;
      }
    return QObject::eventFilter(watched, event);
  }
};

Json::json_pointer pointerOf(const std::string& path) {
  std::string p = "/" + path;
  std::replace(p.begin(), p.end(), '.', '/');
  return Json::json_pointer(p);
}

}  // namespace

JsonForm::JsonForm(const Json& shape, Options options, QWidget* parent)
    : QWidget(parent), m_shape(shape), m_options(std::move(options)), m_hiddenValues(Json::object()),
      m_wheelGuard(new WheelGuard(this)) {
  for (const auto& path : m_options.hidden)
    if (shape.contains(pointerOf(path))) m_hiddenValues[pointerOf(path)] = shape.at(pointerOf(path));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(build(shape, ""));
}

bool JsonForm::isHidden(const std::string& path) const {
  return std::find(m_options.hidden.begin(), m_options.hidden.end(), path) != m_options.hidden.end();
}

std::vector<std::string> JsonForm::orderedKeys(const Json& object, const std::string& prefix) const {
  std::vector<std::string> keys;
  for (const auto& path : m_options.first) {
    const std::string parent = path.find('.') == std::string::npos ? std::string() : path.substr(0, path.rfind('.'));
    const std::string key = parent.empty() ? path : path.substr(parent.size() + 1);
    if (parent == prefix && object.contains(key)) keys.push_back(key);
  }
  for (auto it = object.begin(); it != object.end(); ++it)
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) keys.push_back(it.key());
  return keys;
}

QWidget* JsonForm::build(const Json& shape, const std::string& prefix) {
  auto* box = new QWidget;
  auto* outer = new QVBoxLayout(box);
  outer->setContentsMargins(0, 0, 0, 0);
  auto* form = new QFormLayout;
  outer->addLayout(form);
  for (const std::string& key : orderedKeys(shape, prefix)) {
    const Json& v = shape.at(key);
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (isHidden(path)) continue;
    if (v.is_object()) {
      auto* group = new QGroupBox(translatedParamLabel(labelFromKey(key)));
      group->setObjectName(QString::fromStdString(path));
      auto* gl = new QVBoxLayout(group);
      gl->addWidget(build(v, path));
      outer->addWidget(group);
    } else if (QWidget* e = makeEditor(v, path)) {
      if (!qobject_cast<QCheckBox*>(e) && !qobject_cast<QLineEdit*>(e)) {
        e->setFocusPolicy(Qt::StrongFocus);
        e->installEventFilter(m_wheelGuard);
      }
      e->setObjectName(QString::fromStdString(path));
      e->setToolTip(QString::fromStdString(path));
      form->addRow(translatedParamLabel(labelFromKey(key)), e);
      m_fields[path] = {v.type(), e};
    }
  }
  return box;
}

QWidget* JsonForm::makeEditor(const Json& v, const std::string& path) {
  if (v.is_boolean()) return new QCheckBox;
  if (v.is_number_unsigned()) {
    auto* s = new QSpinBox;
    s->setRange(0, std::numeric_limits<int>::max());
    return s;
  }
  if (v.is_number_integer()) {
    auto* s = new QSpinBox;
    s->setRange(std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
    return s;
  }
  if (v.is_number_float()) return new NumberSpinBox;
  if (v.is_string()) {
    if (auto c = m_options.choices.find(path); c != m_options.choices.end()) {
      auto* combo = new QComboBox;
      combo->addItems(c->second);
      return combo;
    }
    return new QLineEdit;
  }
  return nullptr;  // lists and nulls are not edited here
}

void JsonForm::setValue(const Json& j) {
  for (const auto& path : m_options.hidden)
    if (j.contains(pointerOf(path))) m_hiddenValues[pointerOf(path)] = j.at(pointerOf(path));
  for (auto& [path, f] : m_fields) {
    const Json::json_pointer ptr = pointerOf(path);
    if (!j.contains(ptr)) continue;
    const Json& v = j.at(ptr);
    if (auto* c = qobject_cast<QCheckBox*>(f.widget); c && v.is_boolean()) c->setChecked(v.get<bool>());
    else if (auto* s = qobject_cast<QSpinBox*>(f.widget); s && v.is_number()) s->setValue(v.get<int>());
    else if (auto* d = qobject_cast<QDoubleSpinBox*>(f.widget); d && v.is_number()) d->setValue(v.get<double>());
    else if (auto* l = qobject_cast<QLineEdit*>(f.widget); l && v.is_string())
      l->setText(QString::fromStdString(v.get<std::string>()));
    else if (auto* cb = qobject_cast<QComboBox*>(f.widget); cb && v.is_string()) {
      const QString s2 = QString::fromStdString(v.get<std::string>());
      if (cb->findText(s2) < 0) cb->addItem(s2);
      cb->setCurrentText(s2);
    }
  }
}

Json JsonForm::read(const Json& shape, const std::string& prefix) const {
  Json out = Json::object();
  for (auto it = shape.begin(); it != shape.end(); ++it) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      out[it.key()] = read(*it, path);
      continue;
    }
    auto f = m_fields.find(path);
    if (f == m_fields.end()) {
      const Json::json_pointer ptr = pointerOf(path);
      out[it.key()] = m_hiddenValues.contains(ptr) ? m_hiddenValues.at(ptr) : *it;
      continue;
    }
    QWidget* w = f->second.widget;
    if (auto* c = qobject_cast<QCheckBox*>(w)) out[it.key()] = c->isChecked();
    else if (auto* s = qobject_cast<QSpinBox*>(w)) {
      if (it->is_number_unsigned()) out[it.key()] = unsigned(s->value());
      else out[it.key()] = s->value();
    } else if (auto* d = qobject_cast<QDoubleSpinBox*>(w)) out[it.key()] = d->value();
    else if (auto* l = qobject_cast<QLineEdit*>(w)) out[it.key()] = l->text().toStdString();
    else if (auto* cb = qobject_cast<QComboBox*>(w)) out[it.key()] = cb->currentText().toStdString();
  }
  return out;
}

Json JsonForm::value() const { return read(m_shape, ""); }

QWidget* JsonForm::editor(const std::string& path) const {
  auto f = m_fields.find(path);
  return f == m_fields.end() ? nullptr : f->second.widget;
}

void JsonForm::markInvalid(const std::vector<std::string>& paths) {
  for (auto& [path, f] : m_fields) {
    const bool bad = std::find(paths.begin(), paths.end(), path) != paths.end();
    f.widget->setStyleSheet(bad ? QStringLiteral("border: 2px solid #d00000;") : QString());
  }
}

}  // namespace wsi::ui
