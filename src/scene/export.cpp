// Writing scenes through Assimp's exporters (glTF 2 binary, Collada), animations included.

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <nlohmann/json.hpp>

#include "hnav/core/error.hpp"
#include "hnav/core/image.hpp"
#include "hnav/core/io.hpp"
#include "hnav/scene/load.hpp"
#include "hnav/scene/pose.hpp"

namespace hnav::scene {
namespace {

aiMatrix4x4 toAssimp(const Eigen::Matrix4d& m) {
  return aiMatrix4x4(static_cast<ai_real>(m(0, 0)), static_cast<ai_real>(m(0, 1)), static_cast<ai_real>(m(0, 2)),
                     static_cast<ai_real>(m(0, 3)), static_cast<ai_real>(m(1, 0)), static_cast<ai_real>(m(1, 1)),
                     static_cast<ai_real>(m(1, 2)), static_cast<ai_real>(m(1, 3)), static_cast<ai_real>(m(2, 0)),
                     static_cast<ai_real>(m(2, 1)), static_cast<ai_real>(m(2, 2)), static_cast<ai_real>(m(2, 3)),
                     static_cast<ai_real>(m(3, 0)), static_cast<ai_real>(m(3, 1)), static_cast<ai_real>(m(3, 2)),
                     static_cast<ai_real>(m(3, 3)));
}

aiVector3D toAssimp(const Eigen::Vector3d& v) {
  return aiVector3D(static_cast<ai_real>(v.x()), static_cast<ai_real>(v.y()), static_cast<ai_real>(v.z()));
}

std::string encodeTexturePng(const Texture& texture) {
  return encodePng(Image8{texture.width, texture.height, 3, texture.rgb});
}

aiNode* buildNode(const Scene& scene, int index) {
  const Node& node = scene.nodes[static_cast<std::size_t>(index)];
  auto* out = new aiNode(node.name);
  out->mTransformation = toAssimp(node.local.matrix());
  if (!node.meshes.empty()) {
    out->mNumMeshes = static_cast<unsigned>(node.meshes.size());
    out->mMeshes = new unsigned[node.meshes.size()];
    for (std::size_t i = 0; i < node.meshes.size(); ++i) out->mMeshes[i] = static_cast<unsigned>(node.meshes[i]);
  }
  if (!node.children.empty()) {
    out->mNumChildren = static_cast<unsigned>(node.children.size());
    out->mChildren = new aiNode*[node.children.size()];
    for (std::size_t i = 0; i < node.children.size(); ++i) {
      out->mChildren[i] = buildNode(scene, node.children[i]);
      out->mChildren[i]->mParent = out;
    }
  }
  return out;
}

aiMesh* buildMesh(const Scene& scene, const Mesh& mesh) {
  auto* out = new aiMesh();
  out->mName = mesh.name;
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out->mMaterialIndex = mesh.material >= 0 ? static_cast<unsigned>(mesh.material) : 0u;
  out->mNumVertices = static_cast<unsigned>(mesh.positions.size());
  out->mVertices = new aiVector3D[mesh.positions.size()];
  out->mNormals = new aiVector3D[mesh.positions.size()];
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    out->mVertices[i] = toAssimp(Eigen::Vector3d(mesh.positions[i].cast<double>()));
    out->mNormals[i] = toAssimp(Eigen::Vector3d(mesh.normals[i].cast<double>()));
  }
  if (!mesh.uvs.empty()) {
    out->mNumUVComponents[0] = 2;
    out->mTextureCoords[0] = new aiVector3D[mesh.positions.size()];
    for (std::size_t i = 0; i < mesh.uvs.size(); ++i) out->mTextureCoords[0][i] = aiVector3D(mesh.uvs[i].x(), mesh.uvs[i].y(), 0.0f);
  }
  out->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
  out->mFaces = new aiFace[mesh.triangles.size()];
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    out->mFaces[i].mNumIndices = 3;
    out->mFaces[i].mIndices = new unsigned[3]{mesh.triangles[i][0], mesh.triangles[i][1], mesh.triangles[i][2]};
  }
  if (!mesh.bones.empty()) {
    out->mNumBones = static_cast<unsigned>(mesh.bones.size());
    out->mBones = new aiBone*[mesh.bones.size()];
    for (std::size_t b = 0; b < mesh.bones.size(); ++b) {
      const Bone& bone = mesh.bones[b];
      auto* ab = new aiBone();
      ab->mName = scene.nodes[static_cast<std::size_t>(bone.node)].name;
      ab->mOffsetMatrix = toAssimp(bone.offset);
      ab->mNumWeights = static_cast<unsigned>(bone.weights.size());
      ab->mWeights = new aiVertexWeight[bone.weights.size()];
      for (std::size_t w = 0; w < bone.weights.size(); ++w) {
        ab->mWeights[w] = aiVertexWeight(bone.weights[w].first, bone.weights[w].second);
      }
      out->mBones[b] = ab;
    }
  }
  return out;
}

aiNodeAnim* buildChannel(const Scene& scene, const KeyframeChannel& channel) {
  auto* out = new aiNodeAnim();
  const Node& node = scene.nodes[static_cast<std::size_t>(channel.node)];
  out->mNodeName = node.name;
  // Assimp's Collada exporter drops channels whose three key lists differ in length: sample all three at the
  // union of the key times (exact, as every kind is piecewise linear between its own keys).
  std::vector<double> times;
  for (const auto& key : channel.positions) times.push_back(key.first);
  for (const auto& key : channel.rotations) times.push_back(key.first);
  for (const auto& key : channel.scalings) times.push_back(key.first);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
              times.end());
  const auto n = static_cast<unsigned>(times.size());
  out->mNumPositionKeys = out->mNumRotationKeys = out->mNumScalingKeys = n;
  out->mPositionKeys = new aiVectorKey[n];
  out->mRotationKeys = new aiQuatKey[n];
  out->mScalingKeys = new aiVectorKey[n];
  for (unsigned k = 0; k < n; ++k) {
    const Eigen::Affine3d local = evaluateChannel(channel, times[k], node.local);
    Eigen::Matrix3d rotation;
    Eigen::Matrix3d scaling;
    local.computeRotationScaling(&rotation, &scaling);
    const Eigen::Quaterniond q(rotation);
    out->mPositionKeys[k] = aiVectorKey(times[k], toAssimp(Eigen::Vector3d(local.translation())));
    out->mScalingKeys[k] = aiVectorKey(times[k], toAssimp(Eigen::Vector3d(scaling.diagonal())));
    out->mRotationKeys[k] = aiQuatKey(times[k], aiQuaternion(static_cast<ai_real>(q.w()), static_cast<ai_real>(q.x()),
                                                            static_cast<ai_real>(q.y()), static_cast<ai_real>(q.z())));
  }
  return out;
}

// A joint articulation as keyframes of its node over p ∈ [0, 1] (seconds), sampled finely enough that linear
// interpolation between keys stays within 0.1 % of the range.
KeyframeChannel sampleJoint(const Articulation& a) {
  KeyframeChannel channel;
  channel.node = a.node;
  const int samples = 33;
  for (int i = 0; i < samples; ++i) {
    const double p = static_cast<double>(i) / (samples - 1);
    const double q = a.valueAt(p);
    Eigen::Affine3d motion = Eigen::Affine3d::Identity();
    if (a.type == ArticulationType::kPrismatic) {
      motion.translate(q * a.axis);
    } else {
      motion.rotate(Eigen::AngleAxisd(q, a.axis));
    }
    const Eigen::Affine3d local = a.origin * motion;
    channel.positions.emplace_back(p, local.translation());
    channel.rotations.emplace_back(p, Eigen::Quaterniond(local.rotation()));
  }
  return channel;
}

// Assimp 5.2's glTF 2 exporter drops cameras: add them to the GLB's JSON chunk (glTF cameras look along −z of
// their node with +y up, Assimp's default, so only cameras with the default frame can be written).
std::string addGlbCameras(const std::string& glb, const Scene& scene, const std::string& file) {
  if (scene.cameras.empty()) return glb;
  const auto u32 = [&](std::size_t at) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(glb[at])) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(glb[at + 1])) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(glb[at + 2])) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(glb[at + 3])) << 24;
  };
  if (glb.size() < 20 || glb.compare(0, 4, "glTF") != 0 || u32(16) != 0x4E4F534Au) {
    throw InputError(file, "Assimp wrote an unexpected GLB layout");
  }
  const std::uint32_t json_length = u32(12);
  nlohmann::json document = nlohmann::json::parse(glb.substr(20, json_length));
  for (const Camera& camera : scene.cameras) {
    const bool default_frame = camera.position.norm() < 1e-12 &&
                               (camera.look_at.normalized() - Eigen::Vector3d(0, 0, -1)).norm() < 1e-9 &&
                               (camera.up.normalized() - Eigen::Vector3d(0, 1, 0)).norm() < 1e-9;
    if (!default_frame) throw InputError(file, "camera '" + camera.name + "' has a non-default frame; use .dae");
    const std::string& node_name = scene.nodes[static_cast<std::size_t>(camera.node)].name;
    for (auto& node : document["nodes"]) {
      if (node.value("name", "") != node_name) continue;
      const double yfov = 2.0 * std::atan(std::tan(0.5 * camera.horizontal_fov) / camera.aspect);
      node["camera"] = document["cameras"].size();
      document["cameras"].push_back({{"name", camera.name},
                                     {"type", "perspective"},
                                     {"perspective",
                                      {{"yfov", yfov}, {"aspectRatio", camera.aspect}, {"znear", camera.near},
                                       {"zfar", camera.far}}}});
      break;
    }
  }
  std::string json = document.dump();
  json.resize((json.size() + 3) / 4 * 4, ' ');  // chunks are 4-byte aligned, JSON padded with spaces
  const std::string rest = glb.substr(20 + json_length);
  const auto total = static_cast<std::uint32_t>(12 + 8 + json.size() + rest.size());
  const auto put = [](std::string& out, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xFFu));
  };
  std::string out = glb.substr(0, 8);
  put(out, total);
  put(out, static_cast<std::uint32_t>(json.size()));
  put(out, 0x4E4F534Au);  // "JSON"
  return out + json + rest;
}

}  // namespace

void exportScene(const Scene& scene, const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const char* format = extension == ".glb" ? "glb2" : extension == ".dae" ? "collada" : nullptr;
  if (format == nullptr) throw InputError(path.string(), "scene output must end in .glb (glTF 2) or .dae (Collada)");
  scene.validate();
  aiScene out;
  out.mRootNode = buildNode(scene, 0);
  out.mNumMeshes = static_cast<unsigned>(scene.meshes.size());
  out.mMeshes = new aiMesh*[scene.meshes.size()];
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) out.mMeshes[m] = buildMesh(scene, scene.meshes[m]);
  const bool embed = extension == ".glb";
  std::vector<std::string> side_textures;
  for (std::size_t t = 0; !embed && t < scene.textures.size(); ++t) {
    side_textures.push_back(path.stem().string() + "_texture" + std::to_string(t) + ".png");
  }
  if (embed && !scene.textures.empty()) {
    out.mNumTextures = static_cast<unsigned>(scene.textures.size());
    out.mTextures = new aiTexture*[scene.textures.size()];
    for (std::size_t t = 0; t < scene.textures.size(); ++t) {
      const Texture& texture = scene.textures[t];
      const std::string png = encodeTexturePng(texture);
      auto* at = new aiTexture();
      at->mWidth = static_cast<unsigned>(png.size());
      at->mHeight = 0;
      at->pcData = new aiTexel[(png.size() + sizeof(aiTexel) - 1) / sizeof(aiTexel)];
      std::memcpy(at->pcData, png.data(), png.size());
      std::strcpy(at->achFormatHint, "png");
      at->mFilename = texture.name + ".png";
      out.mTextures[t] = at;
    }
  }
  const std::size_t materials = std::max<std::size_t>(scene.materials.size(), 1);
  out.mNumMaterials = static_cast<unsigned>(materials);
  out.mMaterials = new aiMaterial*[materials];
  for (std::size_t m = 0; m < materials; ++m) {
    auto* material = new aiMaterial();
    const Material source = m < scene.materials.size() ? scene.materials[m] : Material{"default", {0.8f, 0.8f, 0.8f}, -1};
    aiString name(source.name);
    material->AddProperty(&name, AI_MATKEY_NAME);
    aiColor4D diffuse(source.diffuse.x(), source.diffuse.y(), source.diffuse.z(), 1.0f);
    material->AddProperty(&diffuse, 1, AI_MATKEY_COLOR_DIFFUSE);
    if (source.texture >= 0) {  // glTF: embedded image N, named "*N"; Collada: a PNG file beside the document
      aiString texture(embed ? "*" + std::to_string(source.texture)
                             : side_textures[static_cast<std::size_t>(source.texture)]);
      material->AddProperty(&texture, AI_MATKEY_TEXTURE_DIFFUSE(0));
    }
    out.mMaterials[m] = material;
  }
  if (!scene.cameras.empty()) {
    out.mNumCameras = static_cast<unsigned>(scene.cameras.size());
    out.mCameras = new aiCamera*[scene.cameras.size()];
    for (std::size_t c = 0; c < scene.cameras.size(); ++c) {
      const Camera& camera = scene.cameras[c];
      auto* ac = new aiCamera();
      ac->mName = scene.nodes[static_cast<std::size_t>(camera.node)].name;  // Assimp binds cameras by node name
      ac->mPosition = toAssimp(camera.position);
      ac->mLookAt = toAssimp(camera.look_at);
      ac->mUp = toAssimp(camera.up);
      ac->mHorizontalFOV = static_cast<float>(camera.horizontal_fov);
      ac->mAspect = static_cast<float>(camera.aspect);
      ac->mClipPlaneNear = static_cast<float>(camera.near);
      ac->mClipPlaneFar = static_cast<float>(camera.far);
      out.mCameras[c] = ac;
    }
  }
  if (!scene.articulations.empty()) {
    out.mNumAnimations = static_cast<unsigned>(scene.articulations.size());
    out.mAnimations = new aiAnimation*[scene.articulations.size()];
    for (std::size_t a = 0; a < scene.articulations.size(); ++a) {
      const Articulation& articulation = scene.articulations[a];
      std::vector<KeyframeChannel> channels = articulation.channels;
      if (channels.empty()) channels.push_back(sampleJoint(articulation));
      auto* animation = new aiAnimation();
      // glTF ids are global across nodes and animations: the loader names articulations after their node anyway.
      animation->mName = "articulation_" + articulation.name;
      animation->mTicksPerSecond = 1.0;
      double end = 0.0;
      for (const auto& channel : channels) {
        for (const auto& key : channel.positions) end = std::max(end, key.first);
        for (const auto& key : channel.rotations) end = std::max(end, key.first);
      }
      animation->mDuration = end;
      animation->mNumChannels = static_cast<unsigned>(channels.size());
      animation->mChannels = new aiNodeAnim*[channels.size()];
      for (std::size_t c = 0; c < channels.size(); ++c) animation->mChannels[c] = buildChannel(scene, channels[c]);
      out.mAnimations[a] = animation;
    }
  }
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(&out, format);
  if (blob == nullptr) throw InputError(path.string(), std::string("Assimp export failed: ") + exporter.GetErrorString());
  if (blob->next != nullptr) throw InputError(path.string(), "Assimp wrote side files; use .glb or .dae");
  std::string bytes(static_cast<const char*>(blob->data), blob->size);
  for (std::size_t t = 0; t < side_textures.size(); ++t) {
    writeFileAtomic(path.parent_path() / side_textures[t], encodeTexturePng(scene.textures[t]));
  }
  if (extension == ".glb") bytes = addGlbCameras(bytes, scene, path.string());
  writeFileAtomic(path, bytes);
}

}  // namespace hnav::scene
