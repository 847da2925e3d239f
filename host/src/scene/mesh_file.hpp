#pragma once
#include <string>

#include "scene/meshes.hpp"

// Triangle meshes from files, through Open Asset Import Library.
namespace ssao::scene {

// Files above this size are refused before they are read.
constexpr unsigned long long kMaxMeshFileBytes = 256ull << 20;
// As terrain's finest mesh: Embree's BVH of 8 M triangles takes about 1 GB.
constexpr size_t kMaxMeshTriangles = 8u << 20;

// Every triangle of every part of the file, with the parts' transforms applied, and the
// vertices' normals when every part has them. A missing, unreadable or empty file, one over
// the limits above, or non-finite coordinates throw ssao::Error naming the file.
Mesh readMeshFile(const std::string& path);

}  // namespace ssao::scene
