// 3DS: every file of shared/data/3ds imports (the empty one fails cleanly), and agrees with
// lib3ds, an independent reader, on meshes, counts, bounding boxes and face materials.
#include "base/error_codes.h"
#include "math/align.h"
#include "prerequisites.h"
#include "test_support.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <tuple>

#ifdef RS_HAVE_LIB3DS
#include <lib3ds/file.h>
#include <lib3ds/material.h>
#include <lib3ds/mesh.h>
#endif

namespace rs::import::test {
namespace {

std::vector<std::string> threeDsFiles() {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(sharedPath("data/3ds"), ec)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        if (ext == ".3ds") files.push_back(e.path().filename().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(ThreeDsFiles, EveryFileImportsExceptTheEmptyOne) {
    auto files = threeDsFiles();
    if (files.empty()) RS_SKIP_MISSING("shared test data missing: " << sharedPath("data/3ds"));
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        auto bytes = readBytes(sharedPath("data/3ds/" + file));
        ASSERT_TRUE(bytes);
        auto r = importBytes(*bytes, file);
        if (file == "empty_invalid.3ds") {
            ASSERT_FALSE(r);
            EXPECT_EQ(r.error().code, err::kObjectRead);
            EXPECT_EQ(r.error().message, file + ": the file is empty");
            continue;
        }
        ASSERT_TRUE(r) << r.error().message;
        EXPECT_EQ(r->format, "3DS");
        EXPECT_FALSE(r->meshes.empty());
        EXPECT_EQ(r->nodes.size(), r->meshes.size());
        for (const Mesh& m : r->meshes) {
            for (const Triangle& t : m.triangles) {
                for (uint32_t v : t.v) ASSERT_LT(v, m.vertices.size());
                ASSERT_LT(t.surface, r->surfaces.size());
            }
            if (!m.normals.empty()) {
                ASSERT_EQ(m.normals.size(), m.vertices.size());
                for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-4f);
            }
        }
    }
}

TEST(ThreeDsFiles, SmoothingGroupsGiveNormals) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/3ds/jeep1.3ds");
    auto r = importBytes(bytes, "jeep1.3ds");
    ASSERT_TRUE(r) << r.error().message;
    size_t smooth = 0;
    for (const Mesh& m : r->meshes)
        for (const Triangle& t : m.triangles) smooth += t.smooth;
    EXPECT_GT(smooth, 0u) << "every jeep1.3ds face is in a smoothing group";
}

TEST(ThreeDsFiles, PlacementWithoutPivotOrSwap) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/3ds/test1.3ds");
    auto plain = importBytes(bytes, "test1.3ds");
    ASSERT_TRUE(plain) << plain.error().message;
    Placement p;
    p.pos = {1, -2, 3};
    p.alignDegrees = {10, 20, 30};
    p.scale = {2, 0.5, 1.5};
    auto placed = importBytes(bytes, "test1.3ds", p);
    ASSERT_TRUE(placed) << placed.error().message;
    const glm::dmat3 rt = glm::transpose(alignRotation(p.alignDegrees));
    ASSERT_EQ(plain->meshes.size(), placed->meshes.size());
    for (size_t i = 0; i < plain->meshes.size(); ++i) {
        const Mesh &a = plain->meshes[i], &b = placed->meshes[i];
        for (uint32_t v = 0; v < a.sourcePoints; ++v) {
            glm::vec3 want(p.scale * (rt * glm::dvec3(a.vertices[v])) + p.pos);
            EXPECT_LT(glm::length(b.vertices[v] - want), 1e-3f * (1 + glm::length(want)));
        }
    }
}

TEST(ThreeDsFiles, TruncatedChunkIsLocated) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/3ds/CameraRollAnimWithChildObject.3ds");
    std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + 200);
    auto r = importBytes(cut, "cut.3ds");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message.rfind("cut.3ds: 3DS chunk '4D4D' at offset 0: ", 0), 0u)
        << r.error().message;
    // Keep the main chunk's length consistent but break an inner one.
    std::vector<uint8_t> inner(bytes.begin(), bytes.begin() + 200);
    inner[2] = 200, inner[3] = inner[4] = inner[5] = 0;
    r = importBytes(inner, "inner.3ds");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("runs past the end of its parent"), std::string::npos)
        << r.error().message;
}

#ifdef RS_HAVE_LIB3DS

struct Reference {
    std::string name;
    uint32_t points = 0, faces = 0;
    Box box;
    std::vector<std::array<glm::vec3, 3>> facePoints;
    std::vector<std::string> faceMaterial;
    std::vector<uint32_t> faceGroups;
    uint32_t zeroArea = 0; // faces lib3ds's points give no area (repeated or collinear)
    bool operator<(const Reference& o) const {
        return std::tie(name, points, faces) < std::tie(o.name, o.points, o.faces);
    }
};

TEST(ThreeDsLib3ds, CountsBoxesAndMaterialsAgree) {
    auto files = threeDsFiles();
    if (files.empty()) RS_SKIP_MISSING("shared test data missing: " << sharedPath("data/3ds"));
    for (const std::string& file : files) {
        if (file == "empty_invalid.3ds") continue;
        SCOPED_TRACE(file);
        std::string path = sharedPath("data/3ds/" + file);
        Lib3dsFile* f = lib3ds_file_load(path.c_str());
        ASSERT_NE(f, nullptr) << "lib3ds could not read " << file;
        std::vector<Reference> theirs;
        for (Lib3dsMesh* m = f->meshes; m; m = m->next) {
            Reference ref;
            ref.name = m->name;
            ref.points = m->points;
            ref.faces = m->faces;
            for (uint32_t i = 0; i < m->points; ++i)
                ref.box.add({m->pointL[i].pos[0], m->pointL[i].pos[1], m->pointL[i].pos[2]});
            for (uint32_t i = 0; i < m->faces; ++i) {
                const Lib3dsWord* p = m->faceL[i].points;
                auto at = [&](int k) {
                    const float* q = m->pointL[p[k]].pos;
                    return glm::vec3(q[0], q[1], q[2]);
                };
                ref.facePoints.push_back({at(0), at(2), at(1)}); // RayStorm's order (a, c, b)
                glm::dvec3 e1 = glm::dvec3(at(1)) - glm::dvec3(at(0)),
                           e2 = glm::dvec3(at(2)) - glm::dvec3(at(0));
                ref.zeroArea += glm::length(glm::cross(e1, e2)) == 0;
                ref.faceMaterial.push_back(m->faceL[i].material);
                ref.faceGroups.push_back(m->faceL[i].smoothing);
            }
            theirs.push_back(std::move(ref));
        }
        struct MaterialRef {
            std::string name;
            float shininess, transparency;
        };
        std::vector<MaterialRef> materials;
        for (Lib3dsMaterial* m = f->materials; m; m = m->next)
            materials.push_back({m->name, m->shininess, m->transparency});
        lib3ds_file_free(f);

        auto bytes = readBytes(path);
        auto r = importBytes(*bytes, file);
        ASSERT_TRUE(r) << r.error().message;
        for (const MaterialRef& want : materials) {
            SCOPED_TRACE(want.name);
            auto found = std::find_if(r->surfaces.begin(), r->surfaces.end(),
                                      [&](const Surface& s) { return s.name == want.name; });
            ASSERT_NE(found, r->surfaces.end());
            const SurfaceAttributes& a = found->attributes;
            // Colours are not compared: lib3ds keeps the gamma-corrected copy (0012) where a
            // file has one, we keep the colour as 3D Studio shows it (0011), as RayStorm did.
            EXPECT_NEAR(a.refexp, want.shininess * 100.0f, 1e-3f);
            EXPECT_LT(glm::length(a.transpar - want.transparency * a.diffuse), 1e-5f);
        }
        std::vector<std::pair<Reference, const Mesh*>> ours;
        for (const Mesh& m : r->meshes) {
            Reference ref;
            ref.name = m.name;
            ref.points = m.sourcePoints;
            ref.faces = uint32_t(m.triangles.size() + m.degenerateDropped);
            for (uint32_t i = 0; i < m.sourcePoints; ++i) ref.box.add(m.vertices[i]);
            ours.push_back({std::move(ref), &m});
        }
        std::sort(theirs.begin(), theirs.end());
        std::sort(ours.begin(), ours.end(),
                  [](const auto& a, const auto& b) { return a.first < b.first; });
        ASSERT_EQ(ours.size(), theirs.size());
        size_t totalFaces = 0, checkedFaces = 0;
        for (size_t i = 0; i < ours.size(); ++i) {
            const Reference &a = ours[i].first, &b = theirs[i];
            const Mesh& mesh = *ours[i].second;
            SCOPED_TRACE(a.name);
            EXPECT_EQ(a.name, b.name);
            EXPECT_EQ(a.points, b.points);
            EXPECT_EQ(a.faces, b.faces);
            EXPECT_EQ(mesh.degenerateDropped, b.zeroArea);
            totalFaces += a.faces;
            if (a.points) {
                EXPECT_EQ(a.box.lo, b.box.lo);
                EXPECT_EQ(a.box.hi, b.box.hi);
            }
            if (mesh.degenerateDropped != 0 || a.faces != b.faces) continue;
            for (size_t k = 0; k < mesh.triangles.size(); ++k) {
                const Triangle& t = mesh.triangles[k];
                for (int j = 0; j < 3; ++j) ASSERT_EQ(mesh.vertices[t.v[j]], b.facePoints[k][j]);
                std::string want = b.faceMaterial[k].empty() ? "default" : b.faceMaterial[k];
                EXPECT_EQ(r->surfaces[t.surface].name, want) << "face " << k;
                if (b.faceGroups[k] == 0) {
                    EXPECT_FALSE(t.smooth) << "group 0 is flat, face " << k;
                }
            }
            checkedFaces += mesh.triangles.size();
        }
        EXPECT_GT(checkedFaces, 0u);
        RecordProperty(file, std::to_string(totalFaces));
    }
}

#else

TEST(ThreeDsLib3ds, CountsBoxesAndMaterialsAgree) {
    RS_SKIP_MISSING("lib3ds (Debian lib3ds-dev) was not found at configure time; the "
                    "cross-check against an independent 3DS reader did not run");
}

#endif

} // namespace
} // namespace rs::import::test
