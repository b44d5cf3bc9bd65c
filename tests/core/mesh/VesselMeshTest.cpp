#include "core/mesh/VesselMesh.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <gtest/gtest.h>
#include <vtkPointData.h>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"

namespace wsi {
namespace {

namespace fs = std::filesystem;

// A straight tube of radius r µm through n sections: mpp 0.5 at downsample 2 = 1 µm per mask px.
RegisteredMasks tube(double radiusUm, int n, cv::Point2d shiftPerSection = {0, 0}) {
  RegisteredMasks m;
  m.roiName = "tube";
  m.box0 = cv::Rect(1000, 2000, 240, 240);
  m.downsample = 2;
  m.mppX = m.mppY = 0.5;
  const cv::Size size = m.maskSize();
  for (int k = 0; k < n; ++k) {
    cv::Mat s = cv::Mat::zeros(size, CV_8UC1);
    const cv::Point2d c(size.width / 2.0 - 0.5 + k * shiftPerSection.x,
                        size.height / 2.0 - 0.5 + k * shiftPerSection.y);
    // Pixel (x,y) is inside when its centre lies within the radius (exact rasterisation).
    for (int y = 0; y < size.height; ++y)
      for (int x = 0; x < size.width; ++x)
        if (std::hypot(x - c.x, y - c.y) <= radiusUm) s.at<uchar>(y, x) = 255;
    m.sections.push_back(s);
  }
  return m;
}

std::string tmpDir(const std::string& name) {
  const fs::path dir = fs::path(WSI_TEST_TMP_DIR) / "mesh" / name;
  fs::create_directories(dir);
  return dir.string();
}

TEST(VesselMesh, StraightTubeVolumeAndLengthWithinFivePercent) {
  const double r = 20, thickness = 4;
  const int n = 40;
  MeshParams p;
  p.sectionThicknessUm = thickness;
  vtkSmartPointer<vtkPolyData> mesh = buildVesselSurface(tube(r, n), p, Progress::none());
  ASSERT_GT(mesh->GetNumberOfPoints(), 100);
  const MeshStats s = meshStats(mesh);
  const double length = n * thickness, volume = M_PI * r * r * length;
  std::cout << "[ measured ] tube r=20 L=160: volume " << s.volumeUm3 << " (analytic " << volume << "), length "
            << s.lengthUm << ", triangles " << s.triangles << "\n";
  EXPECT_NEAR(s.volumeUm3, volume, 0.05 * volume);
  EXPECT_NEAR(s.lengthUm, length, 0.05 * length);
  const double area = 2 * M_PI * r * length + 2 * M_PI * r * r;
  EXPECT_NEAR(s.areaUm2, area, 0.10 * area);
  EXPECT_GT(s.triangles, 0);
  EXPECT_LE(s.triangles, p.maxTriangles);
  // Coordinates in µm of the reference level-0 frame: the tube axis is at the box centre.
  double b[6];
  mesh->GetBounds(b);
  EXPECT_NEAR(0.5 * (b[0] + b[1]), (1000 + 120) * 0.5, 1.0);
  EXPECT_NEAR(0.5 * (b[2] + b[3]), (2000 + 120) * 0.5, 1.0);
  EXPECT_NEAR(b[5] - b[4], length, 0.05 * length);
  EXPECT_NE(mesh->GetPointData()->GetNormals(), nullptr);
}

TEST(VesselMesh, ZScaleStretchesVolumeAndLength) {
  MeshParams p;
  p.zScale = 0.5;
  const MeshStats s = meshStats(buildVesselSurface(tube(15, 30), p, Progress::none()));
  const double length = 30 * 4 * 0.5;
  EXPECT_NEAR(s.lengthUm, length, 0.05 * length);
  EXPECT_NEAR(s.volumeUm3, M_PI * 15 * 15 * length, 0.05 * M_PI * 15 * 15 * length);
}

TEST(VesselMesh, ObliqueTubeLengthFollowsTheCentreLine) {
  // The axis moves 1 µm in x per 4 µm section: length = n·4·sqrt(1 + 1/16).
  const int n = 40;
  const MeshStats s = meshStats(buildVesselSurface(tube(15, n, {1.0, 0}), MeshParams{}, Progress::none()));
  const double length = n * 4 * std::sqrt(1 + 1.0 / 16);
  EXPECT_NEAR(s.lengthUm, length, 0.05 * length);
}

TEST(VesselMesh, DecimatesToMaxTriangles) {
  MeshParams p;
  p.maxTriangles = 2000;
  const MeshStats s = meshStats(buildVesselSurface(tube(20, 40), p, Progress::none()));
  EXPECT_LE(s.triangles, 2000);
  EXPECT_GT(s.triangles, 1000);
  EXPECT_NEAR(s.volumeUm3, M_PI * 400 * 160, 0.05 * M_PI * 400 * 160);
}

TEST(VesselMesh, EveryFormatReopensWithTheSamePointCount) {
  MeshParams p;
  p.maxTriangles = 5000;
  vtkSmartPointer<vtkPolyData> mesh = buildVesselSurface(tube(12, 20), p, Progress::none());
  const std::string dir = tmpDir("formats");
  for (const char* ext : {".stl", ".ply", ".vtp", ".obj", ".STL"}) {
    const std::string path = dir + "/tube" + ext;
    writeMesh(mesh, path);
    vtkSmartPointer<vtkPolyData> back = readMesh(path);
    EXPECT_EQ(back->GetNumberOfPoints(), mesh->GetNumberOfPoints()) << ext;
    EXPECT_EQ(back->GetNumberOfPolys(), mesh->GetNumberOfPolys()) << ext;
    EXPECT_NEAR(meshStats(back).volumeUm3, meshStats(mesh).volumeUm3, 1e-3 * meshStats(mesh).volumeUm3) << ext;
  }
}

TEST(VesselMesh, EmptyMasksGiveAnEmptySurface) {
  RegisteredMasks m = tube(10, 5);
  for (auto& s : m.sections) s.setTo(0);
  m.sections[2] = cv::Mat();
  vtkSmartPointer<vtkPolyData> mesh = buildVesselSurface(m, MeshParams{}, Progress::none());
  EXPECT_EQ(mesh->GetNumberOfPoints(), 0);
  EXPECT_EQ(meshStats(mesh).triangles, 0);
}

TEST(VesselMesh, BadInputGivesClearErrors) {
  RegisteredMasks m = tube(10, 3);
  m.sections[1] = cv::Mat::zeros(10, 10, CV_8UC1);
  try {
    buildVesselSurface(m, MeshParams{}, Progress::none());
    FAIL() << "wrong-size mask accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("section 2"), std::string::npos) << e.what();
  }
  MeshParams bad;
  bad.sectionThicknessUm = 0;
  EXPECT_THROW(buildVesselSurface(tube(10, 3), bad, Progress::none()), UsageError);
  vtkSmartPointer<vtkPolyData> mesh = buildVesselSurface(tube(10, 3), MeshParams{}, Progress::none());
  EXPECT_THROW(writeMesh(mesh, tmpDir("bad") + "/tube.xyz"), UsageError);
  const std::string noDir = tmpDir("bad") + "/missing-dir/tube.stl";
  try {
    writeMesh(mesh, noDir);
    FAIL() << "write into a missing folder accepted";
  } catch (const IoError& e) {
    EXPECT_EQ(e.subject(), noDir);
  }
  EXPECT_THROW(readMesh(tmpDir("bad") + "/none.vtp"), IoError);
  const std::string garbage = tmpDir("bad") + "/garbage.vtp";
  std::ofstream(garbage) << "not a vtp file";
  try {
    readMesh(garbage);
    FAIL() << "garbage accepted";
  } catch (const IoError& e) {
    EXPECT_EQ(e.subject(), garbage);
  }
}

TEST(VesselMesh, ParamsJsonAndValidate) {
  MeshParams p = Json::parse(R"({"zScale": 0.25, "maxTriangles": 5000})").get<MeshParams>();
  EXPECT_DOUBLE_EQ(p.zScale, 0.25);
  EXPECT_EQ(p.maxTriangles, 5000);
  EXPECT_DOUBLE_EQ(p.sectionThicknessUm, 4);
  EXPECT_TRUE(p.validate().empty());
  p.smoothingPassBand = 3;
  p.smoothingIterations = -1;
  EXPECT_EQ(p.validate().size(), 2u);
  EXPECT_EQ(Json(MeshParams{}).get<MeshParams>().maxTriangles, 100000);
}

}  // namespace
}  // namespace wsi
