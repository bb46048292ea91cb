// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/mesh/mesh_io.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "../shapes.hpp"
#include "planar_sections/errors.hpp"
#include "planar_sections/sections/slicer.hpp"

namespace fs = std::filesystem;

namespace planar_sections {
namespace {

class MeshIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ps_mesh_io_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  fs::path dir_;
};

const char* kCubeQuadsOff =
    "OFF\n# a cube with quad faces\n8 6 0\n"
    "-1 -1 -1\n1 -1 -1\n-1 1 -1\n1 1 -1\n-1 -1 1\n1 -1 1\n-1 1 1\n1 1 1\n"
    "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

void expect_unit_cube_section(const Mesh& m) {
  const Section s = Slicer(m).slice(Plane::from_normal({0, 0, 0.2}, {0, 0, 1}), SliceOptions());
  ASSERT_EQ(s.contours.size(), 1u);
  EXPECT_NEAR(s.area, 4.0, 1e-12);
}

TEST_F(MeshIo, OffWithQuadsIsTriangulated) {
  const Mesh m = read_mesh(write("cube.off", kCubeQuadsOff));
  EXPECT_EQ(m.vertices.rows(), 8);
  EXPECT_EQ(m.triangles.rows(), 12);
  expect_unit_cube_section(m);
}

TEST_F(MeshIo, ObjWithNormalsAndUvs) {
  std::string obj = "# cube\n";
  for (const char* v : {"-1 -1 -1", "1 -1 -1", "-1 1 -1", "1 1 -1", "-1 -1 1", "1 -1 1", "-1 1 1", "1 1 1"}) {
    obj += std::string("v ") + v + "\n";
  }
  obj += "vt 0 0\nvn 0 0 1\n";
  for (const char* f : {"1 3 4 2", "5 6 8 7", "1 2 6 5", "3 7 8 4", "1 5 7 3", "2 4 8 6"}) {
    std::string face = "f";
    std::string s(f), tok;
    for (size_t i = 0; i <= s.size(); ++i) {
      if (i == s.size() || s[i] == ' ') {
        face += " " + tok + "/1/1";
        tok.clear();
      } else {
        tok += s[i];
      }
    }
    obj += face + "\n";
  }
  const Mesh m = read_mesh(write("Cube.OBJ", obj));
  EXPECT_EQ(m.triangles.rows(), 12);
  expect_unit_cube_section(m);
}

TEST_F(MeshIo, PlyAscii) {
  std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
  ply += "-1 -1 -1\n1 -1 -1\n-1 1 -1\n1 1 -1\n-1 -1 1\n1 -1 1\n-1 1 1\n1 1 1\n";
  ply += "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  const Mesh m = read_mesh(write("cube.ply", ply));
  EXPECT_EQ(m.triangles.rows(), 12);
  expect_unit_cube_section(m);
}

TEST_F(MeshIo, StlAsciiAndBinaryAreWelded) {
  const Mesh cube = test::cube(1.0);
  std::string ascii = "solid cube\n";
  std::string binary(80, ' ');
  const auto n = static_cast<std::uint32_t>(cube.triangles.rows());
  binary.append(reinterpret_cast<const char*>(&n), 4);
  for (Eigen::Index t = 0; t < cube.triangles.rows(); ++t) {
    ascii += " facet normal 0 0 0\n  outer loop\n";
    const float zero[3] = {0, 0, 0};
    binary.append(reinterpret_cast<const char*>(zero), 12);
    for (int k = 0; k < 3; ++k) {
      const auto v = cube.vertices.row(cube.triangles(t, k));
      ascii += "   vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
               std::to_string(v.z()) + "\n";
      const float f[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
      binary.append(reinterpret_cast<const char*>(f), 12);
    }
    ascii += "  endloop\n endfacet\n";
    binary.append(2, '\0');
  }
  ascii += "endsolid cube\n";
  for (const auto& path : {write("a.stl", ascii), write("b.stl", binary)}) {
    const Mesh m = read_mesh(path);
    EXPECT_EQ(m.vertices.rows(), 8) << path;
    EXPECT_EQ(m.triangles.rows(), 12) << path;
    expect_unit_cube_section(m);
  }
}

TEST_F(MeshIo, ErrorsAreTyped) {
  auto code_of = [](const std::string& path) {
    try {
      read_mesh(path);
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::InvalidArgument;  // "no error": never expected below
  };
  EXPECT_EQ(code_of((dir_ / "missing.off").string()), ErrorCode::FileNotFound);
  EXPECT_EQ(code_of(write("x.xyz", "1 2 3\n")), ErrorCode::UnsupportedFormat);
  EXPECT_EQ(code_of(write("bad.off", "OFF\n3 1 0\n0 0 0\nnot numbers\n")), ErrorCode::ParseError);
  EXPECT_EQ(code_of(write("empty.obj", "# nothing\n")), ErrorCode::EmptyMesh);
  const ErrorCode nan = code_of(write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n"));
  EXPECT_TRUE(nan == ErrorCode::NonFinite || nan == ErrorCode::ParseError);
}

TEST(MeshIoData, ReadsTheCgalCamel) {
  const std::string path = std::string(PS_SOURCE_DIR) + "/data/meshes/camel.off";
  if (!fs::exists(path)) GTEST_SKIP() << "run scripts/fetch-meshes.sh";
  const Mesh m = read_mesh(path);
  EXPECT_EQ(m.vertices.rows(), 9770);
  EXPECT_EQ(m.triangles.rows(), 19536);
  const Section s = Slicer(m).slice(Plane::from_normal({0, 0, 0}, {1, 0, 0}), SliceOptions());
  EXPECT_GE(s.contours.size(), 1u);
  EXPECT_FALSE(s.has_closed_chains);  // the camel is closed
  EXPECT_TRUE(test::is_closed_manifold(s.solid.vertices, s.solid.triangles));
}

}  // namespace
}  // namespace planar_sections
