// Mesh formats through assimp: OBJ/MTL, glTF 2.0 and PLY, with texture orientation and vertex colours.

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "gvins/simulator/render/image_io.h"
#include "gvins/simulator/render/scene.h"
#include "gvins/simulator/render/scene_renderer.h"
#include "render_test_scene.h"

namespace gvins::sim::render {
namespace {

// A texture whose top half is white and bottom half black.
void writeTopWhite(const std::filesystem::path& file) {
  GrayImage image;
  image.width = image.height = 64;
  image.pixels.assign(64 * 64, 0);
  std::fill(image.pixels.begin(), image.pixels.begin() + 32 * 64, 255);
  writeGrayPng(file.string(), image);
}

// Renders a scene looking north from the origin (camera x = east, y = down) with uniform light; returns radiance.
RawFrame renderNorth(const std::filesystem::path& scene_file) {
  auto scene = std::make_shared<Scene>(loadScene(scene_file.string()));
  SceneRenderer renderer(scene, {});
  PinholeView view;
  view.T_w_c.linear() << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  view.width = 64;
  view.height = 64;
  view.fx = view.fy = 64.0;
  view.cx = view.cy = 31.5;
  RawFrame frame;
  renderer.render(view, &frame);
  return frame;
}

double rowMean(const RawFrame& f, int row) {
  double s = 0;
  for (int u = 24; u < 40; ++u) s += f.radiance[static_cast<size_t>(row) * f.width + u];
  return s / 16.0 / 65535.0 * RawFrame::kRadianceRange;
}

const char* kUniformLight = "sky_radiance: 0.0\nsun: {direction_ned: [1, 0, 0], ambient: 1.0, diffuse: 0.0}\n";

TEST(RenderFormats, ObjTextureIsUprightAndGltfToo) {
  const auto dir = testing::freshDir("formats_upright");
  writeTopWhite(dir / "top_white.png");
  testing::writeBlobTexture(dir / "blob.png");  // the MTL names it too
  // OBJ: a 4 m quad 10 m north, in NED axes; its upper edge (z = -2) carries the texture's top (OBJ v = 1).
  std::string obj = "mtllib m.mtl\n";
  int n = 0;
  testing::objQuadX(&obj, &n, Eigen::Vector3d(10, 0, 0), 2.0, 2.0, "textured");
  testing::writeText(dir / "quad.obj", obj);
  testing::writeText(dir / "m.mtl", testing::markerMtl("top_white.png"));
  testing::writeText(dir / "obj.yaml", std::string("name: obj\nmesh_frame: ned\n") + kUniformLight +
                                           "static:\n  - mesh: quad.obj\n");
  const RawFrame from_obj = renderNorth(dir / "obj.yaml");
  EXPECT_GT(rowMean(from_obj, 24), 0.9);  // above the horizon: the upper half of the quad, white
  EXPECT_LT(rowMean(from_obj, 40), 0.1);

  // glTF 2.0 (y-up axes: x east, y up, z south): the same quad; glTF uv (0, 0) is the image's top-left corner.
  const float positions[] = {-2, 2, -10, 2, 2, -10, 2, -2, -10, -2, -2, -10};
  const float uvs[] = {0, 0, 1, 0, 1, 1, 0, 1};
  const uint32_t indices[] = {0, 1, 2, 0, 2, 3};
  std::ofstream bin(dir / "quad.bin", std::ios::binary);
  bin.write(reinterpret_cast<const char*>(positions), sizeof(positions));
  bin.write(reinterpret_cast<const char*>(uvs), sizeof(uvs));
  bin.write(reinterpret_cast<const char*>(indices), sizeof(indices));
  bin.close();
  testing::writeText(
      dir / "quad.gltf",
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"indices":2,"material":0}]}],
"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0},"metallicFactor":0}}],
"textures":[{"source":0}],"images":[{"uri":"top_white.png"}],
"buffers":[{"uri":"quad.bin","byteLength":104}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":32},
{"buffer":0,"byteOffset":80,"byteLength":24}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-2,-2,-10],"max":[2,2,-10]},
{"bufferView":1,"componentType":5126,"count":4,"type":"VEC2"},
{"bufferView":2,"componentType":5125,"count":6,"type":"SCALAR"}]})");
  testing::writeText(dir / "gltf.yaml", std::string("name: gltf\nmesh_frame: y_up\n") + kUniformLight +
                                            "static:\n  - mesh: quad.gltf\n");
  const RawFrame from_gltf = renderNorth(dir / "gltf.yaml");
  EXPECT_GT(rowMean(from_gltf, 24), 0.9);
  EXPECT_LT(rowMean(from_gltf, 40), 0.1);
}

TEST(RenderFormats, PlyWithVertexColoursAndInstancing) {
  const auto dir = testing::freshDir("formats_ply");
  // A 4 m quad in its own axes (NED), upper vertices white, lower ones dark gray (vertex colours), placed twice.
  testing::writeText(dir / "quad.ply",
                     "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                     "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 2\n"
                     "property list uchar int vertex_indices\nend_header\n"
                     "0 -2 -2 255 255 255\n0 2 -2 255 255 255\n0 2 2 51 51 51\n0 -2 2 51 51 51\n3 0 1 2\n3 0 2 3\n");
  testing::writeText(dir / "ply.yaml", std::string("name: ply\nmesh_frame: ned\n") + kUniformLight +
                                           "static:\n  - mesh: quad.ply\n    instances:\n"
                                           "      - {translation: [10, 0, 0]}\n"
                                           "      - {translation: [10, 30, 0], rpy_deg: [0, 0, 0], scale: 2.0}\n");
  const Scene scene = loadScene((dir / "ply.yaml").string());
  ASSERT_EQ(scene.statics.size(), 2u);
  EXPECT_EQ(scene.triangleCount(), 4u);
  const RawFrame frame = renderNorth(dir / "ply.yaml");
  // Interpolated vertex colour: near the top ~1, at the horizon (the quad's middle) ~0.6, near the bottom ~0.2.
  const double top = rowMean(frame, 20);
  const double bottom = rowMean(frame, 44);
  EXPECT_NEAR(top, 1.0 - 0.8 * (20 - 31.5 + 12.8) / 25.6, 0.05);
  EXPECT_NEAR(bottom, 1.0 - 0.8 * (44 - 31.5 + 12.8) / 25.6, 0.05);
}

}  // namespace
}  // namespace gvins::sim::render
