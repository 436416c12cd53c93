#include "sceneio/pipeline.h"

#include "base/files.h"
#include "sceneio/dump.h"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <sys/stat.h>
#include <utime.h>

namespace rs::sceneio {

namespace {

std::string stampDirectory(const std::string& scenePath) {
    return scenePath + ".stamps";
}

// Make splits words at blanks and treats $ specially; SAVEPIC names are the script's own, so
// escape what make would misread.
std::string makeWord(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == ' ' || c == '#' || c == ':') out += '\\';
        if (c == '$') out += '$';
        out += c;
    }
    return out;
}

std::string shellWord(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'')
            out += "'\\''";
        else if (c == '$')
            out += "$$";
        else
            out += c;
    }
    return out + "'";
}

std::string joinPath(const std::string& dir, const std::string& name) {
    if (dir.empty() || dir == "." || (!name.empty() && name.front() == '/')) return name;
    return dir.back() == '/' ? dir + name : dir + "/" + name;
}

std::string variablePrefix(const std::string& scenePath) {
    std::string stem = std::filesystem::path(scenePath).stem().string();
    std::string out;
    for (char c : stem)
        out +=
            std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::toupper(c)) : '_';
    if (out.empty() || std::isdigit(static_cast<unsigned char>(out.front()))) out = "SCENE_" + out;
    return out;
}

} // namespace

Expected<void> writeStamps(std::span<const uint8_t> bytes, const std::string& directory) {
    std::error_code ec;
    std::filesystem::create_directories(directory, ec);
    if (ec) return makeError("cannot create '" + directory + "': " + ec.message());
    const fb::SceneFile& file = *fb::GetSceneFile(bytes.data());
    uint32_t jobs = file.jobs() ? file.jobs()->size() : 0;
    for (uint32_t j = 0; j < jobs; ++j) {
        char digest[32];
        std::snprintf(digest, sizeof digest, "%016llx\n",
                      static_cast<unsigned long long>(jobDigest(bytes, j)));
        std::string path = directory + "/job" + std::to_string(j);
        auto old = readFile(path);
        if (old && *old == digest) continue;
        if (auto written = writeFileAtomically(path, digest); !written) return written;
    }
    std::string all = directory + "/all";
    if (auto written = writeFileAtomically(all, "stamps of every job\n"); !written) return written;
    return {};
}

void writeMakefile(const fb::SceneFile& file, const std::string& scenePath,
                   const std::string& pictureDirectory, const std::string& rsrun,
                   std::ostream& out) {
    std::string stamps = stampDirectory(scenePath);
    std::string prefix = variablePrefix(scenePath);
    out << "# Rules that render " << scenePath << " (made by rsrun --makefile). Include this file\n"
        << "# from a Makefile; `make -j` then renders the pictures in parallel, and a picture is\n"
        << "# rendered again only when its job changed: rsrun --stamps rewrites a job's stamp "
           "only\n"
        << "# when the job's digest changes.\n"
        << "RSRUN ?= " << makeWord(rsrun) << "\n\n"
        << makeWord(stamps) << "/all: " << makeWord(scenePath) << "\n"
        << "\t$(RSRUN) " << shellWord(scenePath) << " --stamps " << shellWord(stamps) << "\n\n";
    std::string pictures;
    uint32_t jobs = file.jobs() ? file.jobs()->size() : 0;
    for (uint32_t j = 0; j < jobs; ++j) {
        const fb::Job& job = *file.jobs()->Get(j);
        if (!job.outputs() || job.outputs()->size() == 0) {
            out << "# job " << j << " has no SAVEPIC\n";
            continue;
        }
        std::string stamp = stamps + "/job" + std::to_string(j);
        std::string first = joinPath(pictureDirectory, job.outputs()->Get(0)->name()->str());
        out << makeWord(stamp) << ": " << makeWord(stamps) << "/all ;\n"
            << makeWord(first) << ": " << makeWord(stamp) << "\n";
        std::string dir = std::filesystem::path(first).parent_path().string();
        if (!dir.empty()) out << "\t@mkdir -p " << shellWord(dir) << "\n";
        out << "\t$(RSRUN) " << shellWord(scenePath) << " --job " << j << " -C "
            << shellWord(pictureDirectory.empty() ? "." : pictureDirectory) << " --quiet\n";
        pictures += " " + makeWord(first);
        for (flatbuffers::uoffset_t o = 1; o < job.outputs()->size(); ++o) {
            std::string other = joinPath(pictureDirectory, job.outputs()->Get(o)->name()->str());
            out << makeWord(other) << ": " << makeWord(first) << " ;\n";
            pictures += " " + makeWord(other);
        }
        out << "\n";
    }
    out << prefix << "_PICTURES :=" << pictures << "\n";
}

} // namespace rs::sceneio
