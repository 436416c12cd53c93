#include "scene/search.h"

#include <algorithm>
#include <filesystem>

namespace rs::scene {

namespace {

std::string join(const std::string& dir, const std::string& name) {
    if (dir.empty() || dir == ".") return name;
    if (!name.empty() && name.front() == '/') return name;
    return dir.back() == '/' ? dir + name : dir + "/" + name;
}

} // namespace

std::optional<std::string> amigaToPosix(const std::string& path) {
    size_t colon = path.find(':');
    if (colon != std::string::npos && path.find('/') > colon) return std::nullopt; // a volume
    std::string out;
    size_t i = 0;
    // Each leading slash climbs one directory.
    while (i < path.size() && path[i] == '/') {
        out += "../";
        ++i;
    }
    for (; i < path.size(); ++i) {
        if (path[i] == '/' && i + 1 < path.size() && path[i + 1] == '/') {
            out += "/..";
            continue;
        }
        out += path[i];
    }
    return out;
}

std::vector<std::string> searchCandidates(const std::string& name, const std::string& scriptDir,
                                          const std::vector<std::string>& pathList) {
    std::vector<std::string> out;
    auto add = [&](const std::string& c) {
        if (!c.empty() && std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
    };
    std::vector<std::string> names{name};
    if (auto amiga = amigaToPosix(name); amiga && *amiga != name) names.push_back(*amiga);
    // A name starting with '/' is either absolute (as given) or AmigaDOS for the parent
    // directory; only the second reading is joined to directories.
    auto under = [&](const std::string& dir) {
        for (const std::string& n : names)
            if (n.front() != '/') add(join(dir, n));
    };
    for (const std::string& n : names) add(n);
    under(scriptDir);
    for (const std::string& entry : pathList) {
        std::vector<std::string> dirs{entry};
        if (auto amiga = amigaToPosix(entry); amiga && *amiga != entry) dirs.push_back(*amiga);
        for (const std::string& d : std::vector<std::string>(dirs))
            if (d.front() != '/') dirs.push_back(join(scriptDir, d));
        for (const std::string& d : dirs) under(d);
    }
    return out;
}

std::optional<std::string> findFile(const std::string& name, const std::string& scriptDir,
                                    const std::vector<std::string>& pathList) {
    if (name.empty()) return std::nullopt;
    for (const std::string& c : searchCandidates(name, scriptDir, pathList)) {
        std::error_code ec;
        if (std::filesystem::is_regular_file(c, ec)) return c;
    }
    return std::nullopt;
}

} // namespace rs::scene
