// Mesh loading with assimp (any format it reads: glTF 2.0, OBJ/MTL, PLY, ...), textures through OpenCV.

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "gvins/common/error.h"
#include "gvins/simulator/render/scene.h"

namespace gvins::sim::render {

size_t Model::triangleCount() const {
  size_t n = 0;
  for (const MeshGeometry& m : meshes) n += m.indices.size() / 3;
  return n;
}

Eigen::Matrix3d meshFrameToNed(MeshFrame frame) {
  Eigen::Matrix3d R;
  switch (frame) {
    case MeshFrame::kYUp:  // x east, y up, z south (glTF 2.0 spec axes; Blender's glTF/OBJ export default)
      R << 0, 0, -1, 1, 0, 0, 0, -1, 0;
      break;
    case MeshFrame::kZUp:  // x east, y north, z up (Blender scene axes)
      R << 0, 1, 0, 1, 0, 0, 0, 0, -1;
      break;
    case MeshFrame::kNed:
      R.setIdentity();
      break;
  }
  return R;
}

namespace {

std::shared_ptr<const TextureImage> toTexture(const cv::Mat& gray, const std::string& source) {
  auto texture = std::make_shared<TextureImage>();
  texture->width = gray.cols;
  texture->height = gray.rows;
  texture->source = source;
  texture->pixels.resize(static_cast<size_t>(gray.cols) * gray.rows);
  for (int r = 0; r < gray.rows; ++r) {
    std::copy(gray.ptr<uint8_t>(r), gray.ptr<uint8_t>(r) + gray.cols,
              texture->pixels.begin() + static_cast<ptrdiff_t>(r) * gray.cols);
  }
  return texture;
}

// Reads the diffuse / base-colour texture of a material, external or embedded ("*N" in glTF/GLB).
std::shared_ptr<const TextureImage> readTexture(const aiScene& scene, const std::string& model_path,
                                                const std::string& texture_ref,
                                                std::map<std::string, std::shared_ptr<const TextureImage>>& cache) {
  if (auto it = cache.find(texture_ref); it != cache.end()) return it->second;
  cv::Mat gray;
  std::string source;
  if (const aiTexture* embedded = scene.GetEmbeddedTexture(texture_ref.c_str()); embedded != nullptr) {
    source = model_path + "[" + texture_ref + "]";
    if (embedded->mHeight == 0) {  // compressed (PNG/JPEG) bytes
      const cv::Mat bytes(1, static_cast<int>(embedded->mWidth), CV_8UC1,
                          const_cast<aiTexel*>(embedded->pcData));
      gray = cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
    } else {  // raw BGRA texels
      const cv::Mat bgra(static_cast<int>(embedded->mHeight), static_cast<int>(embedded->mWidth), CV_8UC4,
                         const_cast<aiTexel*>(embedded->pcData));
      cv::cvtColor(bgra, gray, cv::COLOR_BGRA2GRAY);
    }
    if (gray.empty()) throw InputError(model_path, 0, "texture", "cannot decode embedded texture " + texture_ref);
  } else {
    std::filesystem::path file(texture_ref);
    if (file.is_relative()) file = std::filesystem::path(model_path).parent_path() / file;
    source = file.string();
    if (!std::filesystem::exists(file)) {
      throw InputError(model_path, 0, "texture", "texture file not found: " + source);
    }
    gray = cv::imread(source, cv::IMREAD_GRAYSCALE);
    if (gray.empty()) throw InputError(model_path, 0, "texture", "cannot read texture (PNG/JPEG expected): " + source);
  }
  auto texture = toTexture(gray, source);
  cache.emplace(texture_ref, texture);
  return texture;
}

float luminance(const aiColor4D& c) { return 0.299f * c.r + 0.587f * c.g + 0.114f * c.b; }

}  // namespace

Model loadModel(const std::string& path, MeshFrame frame) {
  if (!std::filesystem::exists(path)) throw InputError(path, 0, "", "mesh file not found");
  Assimp::Importer importer;
  // Pre-transform bakes the node hierarchy into the vertices (static geometry needs no scene graph); normals are
  // generated flat where the file has none, so boxes keep their edges.
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenNormals |
                         aiProcess_PreTransformVertices | aiProcess_SortByPType;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(path, 0, "", std::string("cannot load mesh (unsupported format or broken file): ") +
                                      importer.GetErrorString());
  }
  Model model;
  model.source = path;
  std::map<std::string, std::shared_ptr<const TextureImage>> cache;
  for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
    const aiMaterial* m = scene->mMaterials[i];
    Material material;
    aiString texture_path;
    if (m->GetTexture(aiTextureType_BASE_COLOR, 0, &texture_path) == AI_SUCCESS ||
        m->GetTexture(aiTextureType_DIFFUSE, 0, &texture_path) == AI_SUCCESS) {
      material.texture = readTexture(*scene, path, texture_path.C_Str(), cache);
    }
    aiColor4D color(1.0f, 1.0f, 1.0f, 1.0f);
    if (m->Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS || m->Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
      material.base_albedo = std::clamp(luminance(color), 0.0f, 1.0f);
    }
    model.materials.push_back(material);
  }
  if (model.materials.empty()) model.materials.emplace_back();

  const Eigen::Matrix3f R = meshFrameToNed(frame).cast<float>();
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* in = scene->mMeshes[i];
    if ((in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;  // points and lines are not rendered
    MeshGeometry mesh;
    mesh.material = static_cast<int>(in->mMaterialIndex);
    mesh.positions.reserve(in->mNumVertices);
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      const aiVector3D& p = in->mVertices[v];
      mesh.positions.push_back(R * Eigen::Vector3f(p.x, p.y, p.z));
      const aiVector3D n = in->mNormals != nullptr ? in->mNormals[v] : aiVector3D(0.0f, 1.0f, 0.0f);
      mesh.normals.push_back((R * Eigen::Vector3f(n.x, n.y, n.z)).normalized());
      if (in->HasTextureCoords(0)) {
        // assimp delivers OpenGL texture coordinates (v = 0 at the bottom row) for every format; our textures are
        // stored top row first, hence the flip.
        mesh.uvs.emplace_back(in->mTextureCoords[0][v].x, 1.0f - in->mTextureCoords[0][v].y);
      } else {
        mesh.uvs.emplace_back(0.0f, 0.0f);
      }
      mesh.shade.push_back(in->HasVertexColors(0) ? std::clamp(luminance(in->mColors[0][v]), 0.0f, 1.0f) : 1.0f);
    }
    mesh.indices.reserve(static_cast<size_t>(in->mNumFaces) * 3);
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.indices.insert(mesh.indices.end(), {face.mIndices[0], face.mIndices[1], face.mIndices[2]});
    }
    model.meshes.push_back(std::move(mesh));
  }
  if (model.meshes.empty()) throw InputError(path, 0, "", "the file contains no triangle mesh");
  return model;
}

}  // namespace gvins::sim::render
