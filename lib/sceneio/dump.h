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

} // namespace rs::sceneio
