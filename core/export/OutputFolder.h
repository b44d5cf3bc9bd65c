#pragma once
// The folder an export writes into. Every file goes to "<name>.part" and is renamed when complete;
// until commit() the export is a transaction: destroying the folder object without commit() (a
// cancel, an error) removes every file this export finished or started, and the folder itself if
// this export created it. Inputs are never written: a target that is one of them is refused.
#include <string>
#include <vector>

namespace wsi {

class OutputFolder {
 public:
  // Refuses (UsageError) a folder that has files unless `force`, a path that is not a folder; IoError
  // naming the folder when it cannot be created or written into (read-only, not a directory above).
  OutputFolder(std::string dir, bool force, std::vector<std::string> inputs = {});
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& dir() const { return m_dir; }
  // The final path of `name` in the folder; UsageError if it is one of the inputs.
  std::string target(const std::string& name) const;
  // "<target>.part", remembered so that a rollback removes it.
  std::string begin(const std::string& name);
  // Renames the part file of `name` into place (IoError naming it on failure).
  void finish(const std::string& name);
  // Writes a text file atomically into the folder.
  void writeText(const std::string& name, const std::string& text);
  // Keep everything written; returns the final paths.
  std::vector<std::string> commit();
  const std::vector<std::string>& written() const { return m_done; }

 private:
  void rollback() noexcept;

  std::string m_dir;
  std::vector<std::string> m_inputs;  // canonical paths
  std::vector<std::string> m_parts, m_done;
  bool m_createdDir = false, m_committed = false;
};

}  // namespace wsi
