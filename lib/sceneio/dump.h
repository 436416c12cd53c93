// sceneio: rsdump's view of a scene file: every field, walked by reflection over the schema
// compiled into the tool, in a stable diffable text form or as JSON. A field added to the
// schema shows up here without any change to this code.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <span>

namespace rs::sceneio {

enum class DumpFormat { Text, Json };

// `bytes` must have passed the FlatBuffers verifier (SceneFile::open does that).
void dump(std::span<const uint8_t> bytes, DumpFormat format, std::ostream& out);

// A digest of everything job `job` renders from: the job, its scene and the pictures, field by
// field over the schema. Two files whose job has the same digest render the same picture
// (rsrun --stamps uses it so make re-renders only the frames that changed).
uint64_t jobDigest(std::span<const uint8_t> bytes, uint32_t job);

} // namespace rs::sceneio
