// sceneio: a summary of each group's octree for rsdump and the benchmark: the depth chosen,
// cells, references per primitive and the bytes the geometry takes per triangle.
#pragma once

#include "schema/scene_generated.h"

#include <cstdint>
#include <iosfwd>
#include <vector>

namespace rs::sceneio {

struct OctreeStats {
    uint32_t scene = 0, group = 0;
    bool built = false;
    bool depthChosen = false; // the script gave no DEPTH
    uint32_t maxDepth = 0, depth = 0;
    uint64_t spheres = 0, triangles = 0, vertices = 0;
    uint64_t cells = 0, innerCells = 0, leaves = 0;
    uint64_t refs = 0;       // held by the leaves, a leaf's list counted for every leaf
    uint64_t storedRefs = 0; // in the file: leaves with the same list share it
    uint64_t shortRefs = 0;  // of those, stored as 16-bit values (short leaves; no padding)
    uint64_t largestLeaf = 0;
    double refsPerPrimitive = 0.0;
    double refsPerLeaf = 0.0;
    uint64_t geometryBytes = 0; // spheres, vertices, normals, triangles, cells and references
    uint64_t octreeBytes = 0;   // cells and references
    double bytesPerTriangle = 0.0;
    bool content = false;     // the file stores a content box
    double contentArea = 0.0; // its surface area over the root cube's
    bool clipped = false;     // rsrun clips rays to it (octree::clipsToContent)
};

// One entry per group of every scene. `file` must have passed validation.
std::vector<OctreeStats> octreeStats(const fb::SceneFile& file);

// The same, one block of `key: value` lines per group.
void printOctreeStats(const fb::SceneFile& file, std::ostream& out);

} // namespace rs::sceneio
