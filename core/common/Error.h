#pragma once
// Errors are exceptions for IO and misuse; algorithmic failure is data (see register/ statuses).
#include <stdexcept>
#include <string>

namespace wsi {

// An error that names the file (or other subject) and the pipeline stage it happened in.
class Error : public std::runtime_error {
 public:
  Error(std::string stage, std::string subject, const std::string& reason)
      : std::runtime_error(compose(stage, subject, reason)), m_stage(std::move(stage)), m_subject(std::move(subject)),
        m_reason(reason) {}
  const std::string& stage() const { return m_stage; }
  const std::string& subject() const { return m_subject; }
  const std::string& reason() const { return m_reason; }

 private:
  static std::string compose(const std::string& stage, const std::string& subject, const std::string& reason) {
    std::string s = stage.empty() ? std::string() : stage + ": ";
    if (!subject.empty()) s += subject + ": ";
    return s + reason;
  }
  std::string m_stage, m_subject, m_reason;
};

// Reading or writing a file failed (missing, not a slide, truncated, too large, permission).
class IoError : public Error {
 public:
  IoError(std::string path, const std::string& reason) : Error("io", std::move(path), reason) {}
};

// Bad parameters or arguments from the caller.
class UsageError : public Error {
 public:
  UsageError(std::string subject, const std::string& reason) : Error("usage", std::move(subject), reason) {}
};

// Thrown by Progress::check() when the user cancelled; caught at the edges.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace wsi
