// scene: where a file named in a script is looked for (brushes, backdrops, reflection maps,
// objects): as given, then relative to the script's directory, then in each directory of the
// matching path list (BRUSHPATH, OBJECTPATH) in order. Names and path entries may be AmigaDOS
// paths: a leading `/` (or `//` inside a path) means the parent directory, so the original
// scripts' `/brushes` is `../brushes`; an AmigaDOS volume (`imagine:textures`) cannot be found.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rs::scene {

// An AmigaDOS path in POSIX form: "/a" → "../a", "a//b" → "a/../b", "PROGDIR:x" → nothing.
std::optional<std::string> amigaToPosix(const std::string& path);

// Every place `name` is looked for, in order, without duplicates.
std::vector<std::string> searchCandidates(const std::string& name, const std::string& scriptDir,
                                          const std::vector<std::string>& pathList);

// The first candidate that is a regular file.
std::optional<std::string> findFile(const std::string& name, const std::string& scriptDir,
                                    const std::vector<std::string>& pathList);

} // namespace rs::scene
