// Caps on scene input, checked before anything of that size is allocated.
#pragma once
#include <cstddef>
#include <cstdint>

#include "scene/scene.hpp"  // kMaxLights

namespace pv {

inline constexpr std::uintmax_t kMaxSceneFileBytes = 64ull << 20;  // a .json scene file
inline constexpr std::size_t kMaxJsonDepth = 64;                   // nested arrays/objects
inline constexpr std::size_t kMaxStringBytes = 4096;               // names, paths, keys
inline constexpr std::size_t kMaxObjects = 4096;                   // objects in a scene
inline constexpr std::size_t kMaxSceneVertices = 20'000'000;       // over all objects
inline constexpr std::size_t kMaxSceneFaces = 20'000'000;          // over all objects
inline constexpr std::size_t kMaxPolygonVertices = 4096;           // points of one inline polygon
inline constexpr std::size_t kMaxJsonValues = 4'000'000;           // values in one scene document
// Mesh files, each checked while reading, before the allocation it sizes:
inline constexpr std::size_t kMaxFaceVertices = 65'536;     // corners of one face
inline constexpr std::size_t kMaxMeshCorners = 80'000'000;  // face corners in one mesh

}  // namespace pv
