#include "core/export/OutputFolder.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/common/Error.h"

namespace wsi {
namespace fs = std::filesystem;
namespace {

std::string canonical(const std::string& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? p : c.string();
}

// Creating and removing a probe file is the only test of writability that also holds for ACLs,
// read-only mounts and root (for whom permission bits do not matter).
void probeWritable(const std::string& dir) {
  const std::string probe = (fs::path(dir) / ".wsistack-export-probe").string();
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) throw IoError(dir, std::string("cannot write into the export folder: ") + std::strerror(errno));
  std::fclose(f);
  std::remove(probe.c_str());
}

}  // namespace

OutputFolder::OutputFolder(std::string dir, bool force, std::vector<std::string> inputs) : m_dir(std::move(dir)) {
  if (m_dir.empty()) throw UsageError("export", "no output folder given");
  for (const auto& in : inputs) m_inputs.push_back(canonical(in));
  std::error_code ec;
  if (fs::exists(m_dir, ec) && !fs::is_directory(m_dir, ec))
    throw UsageError(m_dir, "export folder exists and is not a folder");
  if (fs::is_directory(m_dir, ec)) {
    if (!fs::is_empty(m_dir, ec) && !force)
      throw UsageError(m_dir, "export folder is not empty (use --force, or confirm, to write into it)");
  } else {
    fs::create_directories(m_dir, ec);
    if (ec) throw IoError(m_dir, "cannot create the export folder: " + ec.message());
    m_createdDir = true;
  }
  try {
    probeWritable(m_dir);
  } catch (...) {
    rollback();
    throw;
  }
}

OutputFolder::~OutputFolder() {
  if (!m_committed) rollback();
}

std::string OutputFolder::target(const std::string& name) const {
  const std::string path = (fs::path(m_dir) / name).string();
  const std::string c = canonical(path);
  if (std::find(m_inputs.begin(), m_inputs.end(), c) != m_inputs.end())
    throw UsageError(path, "refusing to overwrite an input of the export");
  return path;
}

std::string OutputFolder::begin(const std::string& name) {
  const std::string part = target(name) + ".part";
  m_parts.push_back(part);
  return part;
}

void OutputFolder::finish(const std::string& name) {
  const std::string path = target(name), part = path + ".part";
  std::error_code ec;
  fs::rename(part, path, ec);
  if (ec) throw IoError(path, "cannot rename into place: " + ec.message());
  m_parts.erase(std::remove(m_parts.begin(), m_parts.end(), part), m_parts.end());
  m_done.push_back(path);
}

void OutputFolder::writeText(const std::string& name, const std::string& text) {
  const std::string part = begin(name);
  {
    std::ofstream out(part, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(target(name), "cannot create file");
    out << text;
    out.flush();
    if (!out) throw IoError(target(name), "write failed (disk full?)");
  }
  finish(name);
}

std::vector<std::string> OutputFolder::commit() {
  m_committed = true;
  return m_done;
}

void OutputFolder::rollback() noexcept {
  std::error_code ec;
  for (const auto& p : m_parts) fs::remove(p, ec);
  for (const auto& p : m_done) fs::remove(p, ec);
  m_parts.clear();
  m_done.clear();
  if (m_createdDir && fs::is_empty(m_dir, ec)) fs::remove(m_dir, ec);
}

}  // namespace wsi
