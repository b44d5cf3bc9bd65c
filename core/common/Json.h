#pragma once
// JSON helpers. Parameter structs follow one pattern (see register/RegionalParams.h for an example):
//   struct FooParams { int a = 3; double b = 0.5;  std::vector<std::string> validate() const; };
//   NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(FooParams, a, b)   // missing keys keep defaults
// validate() returns human-readable problems ("a: must be >= 1, got 0"); empty means valid.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/Transform.h"

namespace wsi {

using Json = nlohmann::json;

// 3x3 matrix as [[r0],[r1],[r2]].
Json transformToJson(const Transform& t);
// Throws UsageError(subject) if not a 3x3 array of finite numbers.
Transform transformFromJson(const Json& j, const std::string& subject);

Json rectToJson(const cv::Rect& r);  // [x, y, w, h]
cv::Rect rectFromJson(const Json& j, const std::string& subject);

// A measurement that may be unknown: NaN/inf is written as null (JSON has no NaN), and null or an
// absent key reads back as NaN.
Json finiteOrNull(double v);
Json finiteOrNull(const std::vector<double>& v);
double numberOrNan(const Json& j, const std::string& key);

// The text of `j` as written to files (2-space indent, final newline). Bytes that are not UTF-8
// (a message quoting a non-UTF-8 path) become U+FFFD instead of an exception; paths that must be
// read back go through pathToJson.
std::string dumpJson(const Json& j);
// A file path as JSON. Linux paths are bytes and JSON strings UTF-8: a valid UTF-8 path is the
// string itself, any other {"bytes": "<hex>", "display": "<lossy UTF-8>"}. pathFromJson reads
// both; IoError naming `subject` on anything else.
Json pathToJson(const std::string& path);
std::string pathFromJson(const Json& j, const std::string& subject);

// Reads and parses a JSON file; IoError naming the file on a missing file or a parse error.
Json readJsonFile(const std::string& path);
// Writes atomically: "<path>.part" then rename. IoError on failure.
void writeJsonFile(const std::string& path, const Json& j);
// Writes any text file atomically (same rule).
void writeTextFile(const std::string& path, const std::string& text);
// Writes several files (path, text) as one result: every "<path>.part" first; only when all are
// written are they renamed into place, in order. The last file marks a complete result: its old
// version is removed before the others are renamed, so an interruption between the renames leaves
// the folder incomplete, never two runs mixed. On a failure (disk full) nothing is replaced, the
// .part files are removed and IoError names the file.
void writeTextFilesTogether(const std::vector<std::pair<std::string, std::string>>& files);

// Parses `j` into `value` (missing keys keep defaults) and lists every problem as "key: …": the
// shape (unknown keys, wrong kinds; then nothing else is tried), every refused enum name, then
// T::validate(). `value` is usable only when the list is empty.
template <class T>
std::vector<std::string> readParams(const Json& j, T& value);
// The same as one call: throws UsageError listing every problem, naming `subject` (the file or
// option it came from).
template <class T>
T paramsFromJson(const Json& j, const std::string& subject);

}  // namespace wsi

#include "core/common/Json.inl"
