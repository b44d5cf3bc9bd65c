#pragma once
// A combo box whose items stand for the values of a named enum (core/common/EnumNames.h): each item's
// data is the value's name, the one the CLI and the files use.
#include <QComboBox>
#include <QString>

#include "core/common/EnumNames.h"

namespace wsi::ui {

template <NamedEnum E>
QString enumItemData(E value) {
  return QString::fromLatin1(toString(value));
}

// The value of the current item; UnknownName when the box holds no such item (a programming error).
template <NamedEnum E>
E enumValueOf(const QComboBox* box) {
  return enumFromName<E>(box->currentData().toString().toStdString(), "combo box");
}

}  // namespace wsi::ui
