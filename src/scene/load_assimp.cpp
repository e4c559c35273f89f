// Scenes through Assimp: hierarchy, meshes, materials, cameras, lights, bones, animations → articulations.

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "hnav/core/error.hpp"
#include "hnav/core/image.hpp"
#include "hnav/core/io.hpp"
#include "hnav/scene/load.hpp"

namespace hnav::scene {
namespace {

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return out;
}

Eigen::Vector3d toEigen(const aiVector3D& v) { return {v.x, v.y, v.z}; }

void addNodes(const aiNode* source, int parent, Scene& scene, std::map<std::string, int>& by_name) {
  const int index = static_cast<int>(scene.nodes.size());
  Node node;
  node.name = source->mName.C_Str();
  node.parent = parent;
  node.local = Eigen::Affine3d(toEigen(source->mTransformation));
  for (unsigned i = 0; i < source->mNumMeshes; ++i) node.meshes.push_back(static_cast<int>(source->mMeshes[i]));
  scene.nodes.push_back(node);
  by_name.emplace(node.name, index);
  if (parent >= 0) scene.nodes[static_cast<std::size_t>(parent)].children.push_back(index);
  for (unsigned i = 0; i < source->mNumChildren; ++i) addNodes(source->mChildren[i], index, scene, by_name);
}

Mesh convertMesh(const aiMesh* source, const std::map<std::string, int>& by_name, const std::string& file) {
  Mesh mesh;
  mesh.name = source->mName.C_Str();
  mesh.material = static_cast<int>(source->mMaterialIndex);
  for (unsigned v = 0; v < source->mNumVertices; ++v) {
    const aiVector3D& p = source->mVertices[v];
    mesh.positions.emplace_back(p.x, p.y, p.z);
    if (source->HasTextureCoords(0)) {
      const aiVector3D& uv = source->mTextureCoords[0][v];
      mesh.uvs.emplace_back(uv.x, uv.y);
    }
    if (source->mNormals != nullptr) {
      const aiVector3D& n = source->mNormals[v];
      mesh.normals.emplace_back(n.x, n.y, n.z);
    } else {
      mesh.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
  }
  for (unsigned f = 0; f < source->mNumFaces; ++f) {
    const aiFace& face = source->mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines carry no surface
    for (unsigned k = 0; k < 3; ++k) {
      if (face.mIndices[k] >= source->mNumVertices) {
        throw InputError(file, "mesh '" + mesh.name + "' face " + std::to_string(f) + " has a vertex index out of range");
      }
    }
    mesh.triangles.push_back({face.mIndices[0], face.mIndices[1], face.mIndices[2]});
  }
  for (unsigned b = 0; b < source->mNumBones; ++b) {
    const aiBone* bone = source->mBones[b];
    const auto it = by_name.find(bone->mName.C_Str());
    if (it == by_name.end()) {
      throw InputError(file, "bone '" + std::string(bone->mName.C_Str()) + "' has no node in the hierarchy");
    }
    Bone out;
    out.node = it->second;
    out.offset = toEigen(bone->mOffsetMatrix);
    for (unsigned w = 0; w < bone->mNumWeights; ++w) {
      out.weights.emplace_back(bone->mWeights[w].mVertexId, bone->mWeights[w].mWeight);
    }
    mesh.bones.push_back(std::move(out));
  }
  return mesh;
}

// Every animation's channels, grouped by the top-most animated node of each chain (a node whose animated
// ancestors, within the same animation, are absent), become one articulation named after that node.
void addArticulations(const aiScene* source, const std::map<std::string, int>& by_name, Scene& scene,
                      const std::string& file) {
  std::set<int> bone_nodes;
  for (const Mesh& mesh : scene.meshes) {
    for (const Bone& bone : mesh.bones) bone_nodes.insert(bone.node);
  }
  for (unsigned a = 0; a < source->mNumAnimations; ++a) {
    const aiAnimation* animation = source->mAnimations[a];
    const double ticks = animation->mTicksPerSecond > 0.0 ? animation->mTicksPerSecond : 1.0;
    std::map<int, KeyframeChannel> channels;
    for (unsigned c = 0; c < animation->mNumChannels; ++c) {
      const aiNodeAnim* channel = animation->mChannels[c];
      const auto it = by_name.find(channel->mNodeName.C_Str());
      if (it == by_name.end()) {
        throw InputError(file, "animation channel names a missing node '" + std::string(channel->mNodeName.C_Str()) + "'");
      }
      KeyframeChannel out;
      out.node = it->second;
      for (unsigned k = 0; k < channel->mNumPositionKeys; ++k) {
        out.positions.emplace_back(channel->mPositionKeys[k].mTime / ticks, toEigen(channel->mPositionKeys[k].mValue));
      }
      for (unsigned k = 0; k < channel->mNumRotationKeys; ++k) {
        const aiQuaternion& q = channel->mRotationKeys[k].mValue;
        out.rotations.emplace_back(channel->mRotationKeys[k].mTime / ticks, Eigen::Quaterniond(q.w, q.x, q.y, q.z));
      }
      for (unsigned k = 0; k < channel->mNumScalingKeys; ++k) {
        out.scalings.emplace_back(channel->mScalingKeys[k].mTime / ticks, toEigen(channel->mScalingKeys[k].mValue));
      }
      const auto by_time = [](const auto& x, const auto& y) { return x.first < y.first; };
      std::stable_sort(out.positions.begin(), out.positions.end(), by_time);
      std::stable_sort(out.rotations.begin(), out.rotations.end(), by_time);
      std::stable_sort(out.scalings.begin(), out.scalings.end(), by_time);
      channels[out.node] = std::move(out);
    }
    std::map<int, Articulation> groups;  // top node → articulation
    for (auto& [node, channel] : channels) {
      int top = node;
      for (int up = scene.nodes[static_cast<std::size_t>(node)].parent; up >= 0;
           up = scene.nodes[static_cast<std::size_t>(up)].parent) {
        if (channels.count(up) != 0) top = up;
      }
      Articulation& group = groups[top];
      if (group.channels.empty()) {
        group.name = scene.nodes[static_cast<std::size_t>(top)].name;
        group.lower = std::numeric_limits<double>::infinity();
        group.upper = -std::numeric_limits<double>::infinity();
      }
      if (bone_nodes.count(node) != 0) group.type = ArticulationType::kBoneAnimation;
      for (const auto& key : channel.positions) group.lower = std::min(group.lower, key.first), group.upper = std::max(group.upper, key.first);
      for (const auto& key : channel.rotations) group.lower = std::min(group.lower, key.first), group.upper = std::max(group.upper, key.first);
      for (const auto& key : channel.scalings) group.lower = std::min(group.lower, key.first), group.upper = std::max(group.upper, key.first);
      group.channels.push_back(std::move(channel));
    }
    for (auto& [top, group] : groups) {
      if (!std::isfinite(group.lower)) continue;  // channels without keys move nothing
      if (scene.findArticulation(group.name) >= 0) group.name += "/" + std::string(animation->mName.C_Str());
      scene.articulations.push_back(std::move(group));
    }
  }
}

void addCamerasAndLights(const aiScene* source, const std::map<std::string, int>& by_name, Scene& scene,
                         const std::string& file, bool gltf) {
  for (unsigned c = 0; c < source->mNumCameras; ++c) {
    const aiCamera* camera = source->mCameras[c];
    const auto it = by_name.find(camera->mName.C_Str());
    if (it == by_name.end()) throw InputError(file, "camera '" + std::string(camera->mName.C_Str()) + "' has no node");
    Camera out;
    out.name = camera->mName.C_Str();
    out.node = it->second;
    // Assimp's importers store a full horizontal angle here: Collada's xfov as is, glTF's yfov times the aspect
    // ratio (5.2), which is only an approximation: undo it for the exact angle of the pinhole.
    out.aspect = camera->mAspect > 0.0f ? camera->mAspect : 4.0 / 3.0;
    out.horizontal_fov = camera->mHorizontalFOV;
    if (gltf) out.horizontal_fov = 2.0 * std::atan(out.aspect * std::tan(0.5 * out.horizontal_fov / out.aspect));
    out.near = camera->mClipPlaneNear > 0.0f ? camera->mClipPlaneNear : 0.01;
    out.far = camera->mClipPlaneFar > out.near ? camera->mClipPlaneFar : 100.0;
    out.position = toEigen(camera->mPosition);
    out.look_at = toEigen(camera->mLookAt);
    out.up = toEigen(camera->mUp);
    if (out.look_at.norm() < 1e-9 || out.up.norm() < 1e-9 || out.look_at.cross(out.up).norm() < 1e-9) {
      throw InputError(file, "camera '" + out.name + "' has degenerate look-at/up vectors");
    }
    scene.cameras.push_back(out);
  }
  for (unsigned l = 0; l < source->mNumLights; ++l) {
    const aiLight* light = source->mLights[l];
    const auto it = by_name.find(light->mName.C_Str());
    Light out;
    out.name = light->mName.C_Str();
    out.node = it == by_name.end() ? 0 : it->second;
    switch (light->mType) {
      case aiLightSource_DIRECTIONAL: out.type = "directional"; break;
      case aiLightSource_POINT: out.type = "point"; break;
      case aiLightSource_SPOT: out.type = "spot"; break;
      case aiLightSource_AMBIENT: out.type = "ambient"; break;
      case aiLightSource_AREA: out.type = "area"; break;
      default: out.type = "unknown";
    }
    out.colour = Eigen::Vector3f(light->mColorDiffuse.r, light->mColorDiffuse.g, light->mColorDiffuse.b);
    scene.lights.push_back(out);
  }
}

Texture decodeTexture(std::string_view bytes, const std::string& name, const std::string& source) {
  const Image8 image = decodePng(bytes, source);
  Texture texture;
  texture.name = name;
  texture.width = image.width;
  texture.height = image.height;
  texture.rgb.resize(3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t at = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x));
      for (int k = 0; k < 3; ++k) {
        const int channel = image.channels >= 3 ? k : 0;  // grey (+ alpha) spreads to RGB
        texture.rgb[at + static_cast<std::size_t>(k)] = image.at(x, y, channel);
      }
    }
  }
  return texture;
}

// The material's first diffuse (or glTF base colour) texture as an index into scene.textures, or -1. Embedded
// images ("*N") and PNG files beside the scene are decoded; a file that is missing or not PNG leaves the
// material untextured with a note, a corrupt PNG is an InputError.
int materialTexture(const aiScene* source, const aiMaterial* material, const std::filesystem::path& scene_file,
                    Scene& scene, std::map<std::string, int>& loaded) {
  aiString path;
  if (material->GetTexture(aiTextureType_DIFFUSE, 0, &path) != aiReturn_SUCCESS &&
      material->GetTexture(aiTextureType_BASE_COLOR, 0, &path) != aiReturn_SUCCESS) {
    return -1;
  }
  const std::string name = path.C_Str();
  if (const auto it = loaded.find(name); it != loaded.end()) return it->second;
  int index = -1;
  if (const aiTexture* embedded = source->GetEmbeddedTexture(path.C_Str()); embedded != nullptr) {
    if (embedded->mHeight == 0 && embedded->CheckFormat("png")) {
      const std::string_view bytes(reinterpret_cast<const char*>(embedded->pcData), embedded->mWidth);
      scene.textures.push_back(decodeTexture(bytes, name, scene_file.string() + " (embedded texture " + name + ")"));
      index = static_cast<int>(scene.textures.size()) - 1;
    } else {
      scene.texture_notes.push_back(name + ": embedded image is not PNG");
    }
  } else {
    const std::filesystem::path file = scene_file.parent_path() / name;
    std::error_code error;
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (!std::filesystem::is_regular_file(file, error)) {
      scene.texture_notes.push_back(name + ": not found");
    } else if (extension != ".png") {
      scene.texture_notes.push_back(name + ": only PNG textures are read");
    } else {
      scene.textures.push_back(decodeTexture(readFile(file), name, file.string()));
      index = static_cast<int>(scene.textures.size()) - 1;
    }
  }
  loaded.emplace(name, index);
  return index;
}

}  // namespace

bool LoadOptions::isValid(std::string* why) const {
  std::string reason;
  if (!(urdf_link_radius > 0.0 && urdf_link_radius < 1.0)) reason = "urdf_link_radius must lie in (0, 1) m";
  if (why != nullptr) *why = reason;
  return reason.empty();
}

Scene loadScene(const std::filesystem::path& path, const LoadOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("load options", why);
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".urdf") return loadUrdf(path, options);
  const std::string file = path.string();
  std::error_code error_code;
  if (!std::filesystem::is_regular_file(path, error_code)) throw InputError(file, "no such file");
  if (std::filesystem::file_size(path, error_code) == 0) throw InputError(file, "file is empty");
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_GenNormals | aiProcess_ValidateDataStructure |
                         aiProcess_SortByPType | aiProcess_JoinIdenticalVertices;
  const aiScene* source = importer.ReadFile(file, flags);  // from disk: OBJ materials and glTF buffers are side files
  if (source == nullptr || source->mRootNode == nullptr) {
    std::string error = importer.GetErrorString();
    if (error.empty()) error = "not a scene Assimp can read";
    throw InputError(file, error);
  }
  Scene scene;
  scene.source = file;
  std::map<std::string, int> by_name;
  addNodes(source->mRootNode, -1, scene, by_name);
  for (unsigned m = 0; m < source->mNumMeshes; ++m) scene.meshes.push_back(convertMesh(source->mMeshes[m], by_name, file));
  std::map<std::string, int> loaded_textures;
  for (unsigned m = 0; m < source->mNumMaterials; ++m) {
    Material material;
    material.texture = materialTexture(source, source->mMaterials[m], path, scene, loaded_textures);
    aiString name;
    if (source->mMaterials[m]->Get(AI_MATKEY_NAME, name) == aiReturn_SUCCESS) material.name = name.C_Str();
    aiColor4D colour;
    if (source->mMaterials[m]->Get(AI_MATKEY_COLOR_DIFFUSE, colour) == aiReturn_SUCCESS) {
      material.diffuse = Eigen::Vector3f(colour.r, colour.g, colour.b).cwiseMax(0.0f).cwiseMin(1.0f);
    }
    scene.materials.push_back(material);
  }
  addCamerasAndLights(source, by_name, scene, file, extension == ".gltf" || extension == ".glb");
  addArticulations(source, by_name, scene, file);
  scene.classify(options.semantic);
  scene.validate();
  return scene;
}

}  // namespace hnav::scene
