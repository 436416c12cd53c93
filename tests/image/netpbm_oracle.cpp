#include "netpbm_oracle.h"

#include "base/files.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace rs::test {

TempDir::TempDir() {
    std::error_code ec;
    std::filesystem::path base = std::filesystem::temp_directory_path(ec);
    if (ec) base = "/tmp";
    std::string pattern = (base / "rs-image-test-XXXXXX").string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (::mkdtemp(name.data())) path_ = name.data();
}

TempDir::~TempDir() {
    if (path_.empty()) return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

std::optional<std::string> findTool(std::string_view name) {
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "/usr/bin:/bin";
    size_t start = 0;
    while (start <= dirs.size()) {
        size_t end = dirs.find(':', start);
        if (end == std::string::npos) end = dirs.size();
        std::string dir = dirs.substr(start, end - start);
        if (dir.empty()) dir = ".";
        std::string candidate = dir + "/" + std::string(name);
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
        start = end + 1;
    }
    return std::nullopt;
}

ToolRun runTool(const std::vector<std::string>& argv, const std::string& stdoutPath,
                const std::string& stdinPath) {
    ToolRun result;
    auto tool = findTool(argv.at(0));
    if (!tool) {
        result.errors = argv[0] + " not found on PATH";
        return result;
    }
    std::string errorsPath = stdoutPath + ".stderr";
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (!stdinPath.empty()) {
        posix_spawn_file_actions_addopen(&actions, 0, stdinPath.c_str(), O_RDONLY, 0);
    }
    posix_spawn_file_actions_addopen(&actions, 1, stdoutPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_addopen(&actions, 2, errorsPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    int spawned = posix_spawn(&pid, tool->c_str(), &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) {
        result.errors = "cannot start " + *tool;
        return result;
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (auto text = readFile(errorsPath)) result.errors = *text;
    ::unlink(errorsPath.c_str());
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

namespace {

// Reads one header number, skipping white space and comments.
bool headerNumber(const std::string& data, size_t& pos, uint32_t& value) {
    while (pos < data.size()) {
        char c = data[pos];
        if (c == '#') {
            while (pos < data.size() && data[pos] != '\n') ++pos;
        } else if (std::isspace(static_cast<unsigned char>(c))) {
            ++pos;
        } else {
            break;
        }
    }
    if (pos >= data.size() || !std::isdigit(static_cast<unsigned char>(data[pos]))) return false;
    uint64_t v = 0;
    while (pos < data.size() && std::isdigit(static_cast<unsigned char>(data[pos]))) {
        v = v * 10 + uint64_t(data[pos++] - '0');
        if (v > 0xFFFFFFFFu) return false;
    }
    value = uint32_t(v);
    return true;
}

} // namespace

Expected<Pnm> readPnm(const std::string& path) {
    auto file = readFile(path);
    if (!file) return file.error();
    const std::string& data = *file;
    auto bad = [&](const std::string& what) { return makeError(path + ": " + what); };
    if (data.size() < 3 || data[0] != 'P') return bad("not a binary PNM file");
    char kind = data[1];
    if (kind != '4' && kind != '5' && kind != '6') return bad("not a binary PNM file");
    Pnm pnm;
    size_t pos = 2;
    if (!headerNumber(data, pos, pnm.width) || !headerNumber(data, pos, pnm.height)) {
        return bad("bad header");
    }
    pnm.maxval = 1;
    if (kind != '4' && !headerNumber(data, pos, pnm.maxval)) return bad("bad header");
    if (pnm.maxval == 0 || pnm.maxval > 65535) return bad("bad maxval");
    ++pos; // the single white space before the raster
    pnm.depth = kind == '6' ? 3 : 1;
    size_t count = size_t{pnm.width} * pnm.height * pnm.depth;
    pnm.samples.resize(count);
    if (kind == '4') {
        size_t rowBytes = (size_t{pnm.width} + 7) / 8;
        if (data.size() - pos < rowBytes * pnm.height) return bad("truncated raster");
        for (uint32_t y = 0; y < pnm.height; ++y) {
            for (uint32_t x = 0; x < pnm.width; ++x) {
                auto byte = static_cast<uint8_t>(data[pos + y * rowBytes + x / 8]);
                pnm.samples[size_t{y} * pnm.width + x] = byte >> (7 - x % 8) & 1;
            }
        }
        return pnm;
    }
    size_t bytesPerSample = pnm.maxval > 255 ? 2 : 1;
    if (data.size() - pos < count * bytesPerSample) return bad("truncated raster");
    for (size_t i = 0; i < count; ++i) {
        const auto* p = reinterpret_cast<const uint8_t*>(data.data() + pos + i * bytesPerSample);
        pnm.samples[i] = bytesPerSample == 2 ? uint32_t(p[0] << 8 | p[1]) : p[0];
    }
    return pnm;
}

Image toImage(const Pnm& pnm) {
    Image image = Image::blank(pnm.width, pnm.height, 3);
    size_t n = size_t{pnm.width} * pnm.height;
    for (size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 3; ++c) {
            uint32_t v = pnm.samples[i * pnm.depth + (pnm.depth == 3 ? c : 0)];
            image.pixels[i * 3 + c] = uint8_t((v * 255 + pnm.maxval / 2) / pnm.maxval);
        }
    }
    return image;
}

Expected<void> writePpm(const std::string& path, const Image& image) {
    std::string data =
        "P6\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            data.append(reinterpret_cast<const char*>(image.pixel(x, y)), 3);
        }
    }
    return writeFileAtomically(path, data);
}

Expected<void> writePbm(const std::string& path, uint32_t width, uint32_t height,
                        const std::vector<bool>& black) {
    std::string data = "P4\n" + std::to_string(width) + " " + std::to_string(height) + "\n";
    size_t rowBytes = (size_t{width} + 7) / 8;
    for (uint32_t y = 0; y < height; ++y) {
        std::string row(rowBytes, '\0');
        for (uint32_t x = 0; x < width; ++x) {
            if (black[size_t{y} * width + x]) row[x / 8] = char(row[x / 8] | (0x80 >> (x % 8)));
        }
        data += row;
    }
    return writeFileAtomically(path, data);
}

Expected<Image> decodeWith(const std::string& tool, const std::vector<std::string>& options,
                           const std::string& file, const TempDir& dir) {
    std::string out = dir.file(tool + "-out.pnm");
    std::vector<std::string> argv{tool};
    argv.insert(argv.end(), options.begin(), options.end());
    argv.push_back(file);
    ToolRun run = runTool(argv, out);
    if (run.exitCode != 0) {
        return makeError(tool + " failed on " + file + " (exit " + std::to_string(run.exitCode) +
                         "): " + run.errors);
    }
    auto pnm = readPnm(out);
    if (!pnm) return pnm.error();
    return toImage(*pnm);
}

} // namespace rs::test
