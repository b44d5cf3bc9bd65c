// writeMesh / readMesh: STL, PLY, VTP and OBJ by extension; VTK's error messages become IoError.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkOBJReader.h>
#include <vtkOBJWriter.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include "core/common/Error.h"
#include "core/mesh/VesselMesh.h"

namespace wsi {
namespace {

std::string extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

void requireKnown(const std::string& ext, const std::string& path) {
  if (ext != ".stl" && ext != ".ply" && ext != ".vtp" && ext != ".obj")
    throw UsageError(path, "unknown mesh format \"" + ext + "\" (use .stl, .ply, .vtp or .obj)");
}

// Catches VTK's ErrorEvent on one algorithm (instead of VTK printing it) and keeps the last message.
class ErrorCatcher {
 public:
  explicit ErrorCatcher(vtkObject* object) {
    m_callback->SetClientData(&m_message);
    m_callback->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
      auto* msg = static_cast<std::string*>(client);
      *msg = call ? static_cast<const char*>(call) : "VTK error";
    });
    object->AddObserver(vtkCommand::ErrorEvent, m_callback);
  }
  bool failed() const { return !m_message.empty(); }
  std::string message() const {
    std::string m = m_message;
    while (!m.empty() && std::isspace(static_cast<unsigned char>(m.back()))) m.pop_back();
    return m;
  }

 private:
  std::string m_message;
  vtkSmartPointer<vtkCallbackCommand> m_callback = vtkSmartPointer<vtkCallbackCommand>::New();
};

template <class Writer>
void runWriter(Writer* writer, vtkPolyData* mesh, const std::string& path) {
  ErrorCatcher errors(writer);
  writer->SetInputData(mesh);
  writer->SetFileName(path.c_str());
  const int ok = writer->Write();
  if (!ok || errors.failed()) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
    throw IoError(path, "cannot write mesh" + (errors.failed() ? ": " + errors.message() : std::string()));
  }
}

template <class Reader>
vtkSmartPointer<vtkPolyData> runReader(const std::string& path) {
  auto reader = vtkSmartPointer<Reader>::New();
  ErrorCatcher errors(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (errors.failed()) throw IoError(path, "cannot read mesh: " + errors.message());
  vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
  if (!out || out->GetNumberOfPoints() == 0) throw IoError(path, "mesh file has no points");
  return out;
}

}  // namespace

void writeMesh(vtkPolyData* mesh, const std::string& path) {
  const std::string ext = extensionOf(path);
  requireKnown(ext, path);
  if (!mesh) throw UsageError(path, "no mesh to write");
  {
    std::ofstream probe(path, std::ios::binary | std::ios::app);
    if (!probe) throw IoError(path, "cannot open for writing");
  }
  if (ext == ".stl") {
    auto w = vtkSmartPointer<vtkSTLWriter>::New();
    w->SetFileTypeToBinary();
    runWriter(w.Get(), mesh, path);
  } else if (ext == ".ply") {
    auto w = vtkSmartPointer<vtkPLYWriter>::New();
    w->SetFileTypeToBinary();
    runWriter(w.Get(), mesh, path);
  } else if (ext == ".vtp") {
    auto w = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    w->SetDataModeToAppended();
    runWriter(w.Get(), mesh, path);
  } else {
    auto w = vtkSmartPointer<vtkOBJWriter>::New();
    runWriter(w.Get(), mesh, path);
  }
}

vtkSmartPointer<vtkPolyData> readMesh(const std::string& path) {
  const std::string ext = extensionOf(path);
  requireKnown(ext, path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw IoError(path, "no such mesh file");
  if (!std::ifstream(path, std::ios::binary)) throw IoError(path, "cannot open for reading");
  // VTK's XML and PLY parsers print their own errors for non-files; a first look at the magic first.
  std::string head(8, '\0');
  std::ifstream(path, std::ios::binary).read(head.data(), 8);
  if ((ext == ".vtp" && head.rfind("<", 0) != 0) || (ext == ".ply" && head.rfind("ply", 0) != 0))
    throw IoError(path, "not a " + ext.substr(1) + " mesh file");
  if (ext == ".stl") return runReader<vtkSTLReader>(path);
  if (ext == ".ply") return runReader<vtkPLYReader>(path);
  if (ext == ".vtp") return runReader<vtkXMLPolyDataReader>(path);
  return runReader<vtkOBJReader>(path);
}

}  // namespace wsi
