// sceneio: the compiled scene file (.rsb, schema/scene.fbs). rsc writes it from the lowered
// program (lib/lower), which holds every decision; rsrun and rsdump map it read-only and check
// every index and count before anything reads it.
#pragma once

#include "base/expected.h"
#include "lower/lower.h"
#include "scene/model.h"
#include "schema/scene_generated.h"

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace rs::sceneio {

// Bumped whenever the meaning of a field changes; readers refuse other versions.
inline constexpr uint32_t kFormatVersion = 3; // 2: short leaves (OctreeCell); 3: surface traits

// Serialises a lowered program. `generator` names the tool that wrote it.
std::vector<uint8_t> writeSceneFile(const lower::Program& program, const std::string& generator);

// A scene file mapped into memory (or held in a buffer), verified and validated.
class SceneFile {
  public:
    ~SceneFile();
    SceneFile(SceneFile&& other) noexcept;
    SceneFile& operator=(SceneFile&&) = delete;
    SceneFile(const SceneFile&) = delete;

    const fb::SceneFile& root() const { return *root_; }
    std::span<const uint8_t> bytes() const { return {data_, size_}; }
    const std::string& path() const { return path_; }

    static Expected<SceneFile> open(const std::string& path);
    static Expected<SceneFile> fromBuffer(std::vector<uint8_t> buffer, std::string name);

  private:
    SceneFile() = default;
    std::string path_;
    const uint8_t* data_ = nullptr;
    size_t size_ = 0;
    void* mapping_ = nullptr; // mmap base, or null when the bytes live in buffer_
    std::vector<uint8_t> buffer_;
    const fb::SceneFile* root_ = nullptr;
};

// Checks what the FlatBuffers verifier cannot: version, every index against the array it
// points into, counts, finite numbers, octree shape. A file that passes renders without
// reading out of bounds.
Expected<void> validate(const fb::SceneFile& file);

} // namespace rs::sceneio
