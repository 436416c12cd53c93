#include "sceneio/octree_stats.h"

#include "octree/octree.h"

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <string>

namespace rs::sceneio {

namespace {

template <class T> uint64_t sizeOf(const flatbuffers::Vector<T>* v) {
    return v ? v->size() : 0;
}

std::string fixed(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

} // namespace

std::vector<OctreeStats> octreeStats(const fb::SceneFile& file) {
    std::vector<OctreeStats> all;
    if (!file.scenes()) return all;
    for (uint32_t si = 0; si < file.scenes()->size(); ++si) {
        const fb::Scene& scene = *file.scenes()->Get(si);
        if (!scene.groups()) continue;
        for (uint32_t gi = 0; gi < scene.groups()->size(); ++gi) {
            const fb::Group& g = *scene.groups()->Get(gi);
            const fb::Octree& o = *g.octree();
            OctreeStats s;
            s.scene = si;
            s.group = gi;
            s.built = o.built();
            s.depthChosen = o.depth_chosen();
            s.maxDepth = o.max_depth();
            s.depth = o.depth();
            s.spheres = sizeOf(g.spheres());
            s.triangles = sizeOf(g.triangles());
            s.vertices = sizeOf(g.vertices());
            s.cells = sizeOf(o.cells());
            uint64_t shortValues = sizeOf(o.short_refs()); // with the padding
            s.shortRefs =
                shortValues > octree::kShortPadding ? shortValues - octree::kShortPadding : 0;
            s.storedRefs = sizeOf(o.refs()) + s.shortRefs;
            if (o.cells())
                for (const fb::OctreeCell* c : *o.cells()) {
                    if (octree::isInner(c->info())) {
                        ++s.innerCells;
                    } else {
                        ++s.leaves;
                        uint32_t count = octree::leafCount(c->info());
                        s.refs += count;
                        s.largestLeaf = std::max<uint64_t>(s.largestLeaf, count);
                    }
                }
            uint64_t primitives = s.spheres + s.triangles;
            if (primitives) s.refsPerPrimitive = double(s.refs) / double(primitives);
            if (s.leaves) s.refsPerLeaf = double(s.refs) / double(s.leaves);
            s.octreeBytes = s.cells * sizeof(fb::OctreeCell) + sizeOf(o.refs()) * sizeof(uint32_t) +
                            shortValues * sizeof(uint16_t);
            s.geometryBytes = s.octreeBytes + s.spheres * sizeof(fb::Sphere) +
                              (s.vertices + sizeOf(g.normals())) * sizeof(fb::Vec3) +
                              s.triangles * sizeof(fb::Triangle);
            if (s.triangles) s.bytesPerTriangle = double(s.geometryBytes) / double(s.triangles);
            if (o.content_min() && o.content_max()) {
                auto box = [](const fb::Vec3& lo, const fb::Vec3& hi) {
                    return octree::Box{{lo.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), hi.z()}};
                };
                octree::Box cube = box(*o.bounds_min(), *o.bounds_max());
                octree::Box content = box(*o.content_min(), *o.content_max());
                s.content = true;
                if (octree::surfaceArea(cube) > 0.0f)
                    s.contentArea =
                        double(octree::surfaceArea(content)) / double(octree::surfaceArea(cube));
                s.clipped = octree::clipsToContent(cube, content);
            }
            all.push_back(s);
        }
    }
    return all;
}

void printOctreeStats(const fb::SceneFile& file, std::ostream& out) {
    for (const OctreeStats& s : octreeStats(file)) {
        out << "octree of scene " << s.scene << " group " << s.group << ":\n";
        out << "  primitives: " << s.triangles << " triangles, " << s.spheres << " spheres\n";
        if (!s.built) {
            out << "  built: false (MINOBJECTS or fewer primitives: every one is tested)\n";
            continue;
        }
        out << "  depth: " << s.depth << " (" << (s.depthChosen ? "chosen by cost, cap " : "DEPTH ")
            << s.maxDepth << ")\n";
        out << "  cells: " << s.cells << " (" << s.innerCells << " inner, " << s.leaves
            << " leaves)\n";
        out << "  references: " << s.refs << " (" << fixed(s.refsPerPrimitive) << " per primitive, "
            << fixed(s.refsPerLeaf) << " per leaf, at most " << s.largestLeaf << "; "
            << s.storedRefs << " stored, " << s.shortRefs << " of them in 16 bits)\n";
        if (s.content)
            out << "  content box: " << fixed(100.0 * s.contentArea) << " % of the cube's area ("
                << (s.clipped ? "rays are clipped to it" : "too close to the cube to clip rays")
                << ")\n";
        else
            out << "  content box: none (an older file: rays walk the whole cube)\n";
        out << "  bytes: " << s.geometryBytes;
        if (s.triangles)
            out << " (" << fixed(s.bytesPerTriangle) << " per triangle, octree "
                << fixed(double(s.octreeBytes) / double(s.triangles)) << ")";
        out << "\n";
    }
}

} // namespace rs::sceneio
