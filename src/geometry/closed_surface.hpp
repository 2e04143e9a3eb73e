// A quick, memory-light proof that a mesh of triangles and quads is a closed, consistently
// oriented, outward surface: what back-face culling needs, for meshes too
// large for the full orientation analysis to pay for itself in one frame.
#pragma once
#include <cstddef>
#include <string>

#include "geometry/polygon_mesh.hpp"

namespace pv {

struct ClosedSurfaceProof {
  bool proven = false;
  std::string why_not;  // the first thing that failed, when not proven
  std::size_t components = 0;
};

// Vertices per range of the per-vertex pass (2^shift): its arrays hold one
// range's corners at a time. Tests pass a small shift to cross many ranges.
inline constexpr int kClosedSurfaceRangeShift = 16;

// Proven when every face is a triangle or quad of distinct vertex indices, the
// faces about every vertex form one cycle in which each neighbour is
// reached once in each direction (so every edge has exactly two faces, which
// traverse it oppositely, and every vertex is a manifold one), and every
// connected component encloses a positive signed volume (six times it: the
// sum of det(a - o, b - o, c - o) over its triangles, o its lowest vertex,
// summed over each half of the faces and then added; a quad counts as its fan
// (a, b, c), (a, c, d); positive means above 1e-9 of the sum of the terms'
// magnitudes, far above its rounding, plus each quad's |det(b - a, c - a, d - a)|,
// by which its other cut's volume differs, so that the sign holds for either cut;
// and every quad is drawn as two triangles: first_face_drawn_short, geometry/face_cut.hpp). Sound, not
// complete: it works on the mesh's indices, so a surface closed only once equal positions are welded is not
// proven, nor one whose faces are so scattered through the file that the pass would read them more than
// kMaxFaceRereads times over. Memory: 4 bytes a vertex and one vertex range's corners (8 bytes each) per
// thread; time: linear. two_threads: each pass in two parts on two threads (the result is the same).
ClosedSurfaceProof prove_closed_outward(const PolygonMesh& mesh, bool two_threads = true,
                                        int range_shift = kClosedSurfaceRangeShift);

inline constexpr std::size_t kMaxFaceRereads = 6;

}  // namespace pv
