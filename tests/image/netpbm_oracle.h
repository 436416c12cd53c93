// tests/image: netpbm as an independent oracle. Finds its tools on PATH, runs them in a
// temporary directory, and reads and writes the PNM files they exchange with us.
#pragma once

#include "base/expected.h"
#include "image/image.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rs::test {

// The workplace's shared reference files, read in place.
inline std::string sharedDir() {
    return RS_SHARED_DIR;
}

// A fresh directory under the system's temporary directory, removed with everything in it.
class TempDir {
  public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::string& path() const { return path_; }
    std::string file(std::string_view name) const { return path_ + "/" + std::string(name); }

  private:
    std::string path_;
};

// The full path of an executable on PATH.
std::optional<std::string> findTool(std::string_view name);

struct ToolRun {
    int exitCode = -1;  // -1 when the tool could not be started or was killed
    std::string errors; // what it wrote to stderr
};

// Runs argv[0] (looked up on PATH) with stdout going to `stdoutPath` (and stdin from
// `stdinPath` when given).
ToolRun runTool(const std::vector<std::string>& argv, const std::string& stdoutPath,
                const std::string& stdinPath = "");

// A binary PNM file (P4, P5, P6, as netpbm writes them). PBM samples are 1 for black.
struct Pnm {
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t depth = 0; // 1 (PBM, PGM) or 3 (PPM)
    uint32_t maxval = 0;
    std::vector<uint32_t> samples;
};

Expected<Pnm> readPnm(const std::string& path);

// An RGB image from a PPM or PGM; samples are scaled to 0..255 with rounding.
Image toImage(const Pnm& pnm);

// Writes the RGB of `image` as a P6 PPM.
Expected<void> writePpm(const std::string& path, const Image& image);
// Writes a PBM where `black[i]` marks pixel i black (ppmtoilbm's mask: black is opaque).
Expected<void> writePbm(const std::string& path, uint32_t width, uint32_t height,
                        const std::vector<bool>& black);

// Reads a picture with a netpbm converter (`tool file > out.ppm`), as an RGB image.
Expected<Image> decodeWith(const std::string& tool, const std::vector<std::string>& options,
                           const std::string& file, const TempDir& dir);

} // namespace rs::test
