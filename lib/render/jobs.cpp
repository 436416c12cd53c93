#include "render/jobs.h"

#include "base/progress.h"

#include <cctype>
#include <cstdio>
#include <ostream>

namespace rs::render {

ImageFormat toImageFormat(fb::PictureFormat format) {
    switch (format) {
    case fb::PictureFormat::Ilbm:
        return ImageFormat::Ilbm;
    case fb::PictureFormat::Png:
        return ImageFormat::Png;
    case fb::PictureFormat::Tga:
        return ImageFormat::Tga;
    case fb::PictureFormat::Jpeg:
        return ImageFormat::Jpeg;
    }
    return ImageFormat::Ilbm;
}

namespace {

std::string joinPath(const std::string& dir, const std::string& name) {
    if (dir.empty() || dir == "." || (!name.empty() && name.front() == '/')) return name;
    return dir.back() == '/' ? dir + name : dir + "/" + name;
}

std::string number(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

} // namespace

void listJobs(const fb::SceneFile& file, std::ostream& out) {
    if (!file.jobs() || file.jobs()->size() == 0) {
        out << "no jobs (the script has no STARTRENDER)\n";
        return;
    }
    for (uint32_t i = 0; i < file.jobs()->size(); ++i) {
        const fb::Job& j = *file.jobs()->Get(i);
        out << "job " << i << ": " << j.width() << "x" << j.height();
        if (j.box_left() != 0 || j.box_top() != 0 || j.box_right() + 1 != j.width() ||
            j.box_bottom() + 1 != j.height())
            out << " box " << j.box_left() << "," << j.box_top() << "-" << j.box_right() << ","
                << j.box_bottom();
        out << " time " << number(j.time_from()) << ":" << number(j.time_to());
        if (j.quick()) out << " quick";
        out << " scene " << j.scene();
        if (!j.outputs() || j.outputs()->size() == 0) {
            out << " (no SAVEPIC)";
        } else {
            for (const fb::Output* o : *j.outputs())
                out << " -> " << o->name()->str() << " (" << formatName(toImageFormat(o->format()))
                    << ")";
        }
        out << "\n";
    }
}

Expected<void> renderToOutputs(const fb::SceneFile& file, uint32_t job,
                               const std::string& directory, const RenderOptions& options,
                               RenderStats* stats, Image* rendered) {
    const fb::Job& j = *file.jobs()->Get(job);
    Image image = renderJob(file, job, options, stats);
    if (j.outputs())
        for (const fb::Output* o : *j.outputs()) {
            auto written = writeImage(joinPath(directory, o->name()->str()), image,
                                      toImageFormat(o->format()));
            if (!written) return written;
        }
    if (rendered) *rendered = std::move(image);
    return {};
}

Expected<void> renderToFile(const fb::SceneFile& file, uint32_t job, const std::string& path,
                            const RenderOptions& options, RenderStats* stats, Image* rendered) {
    auto format = formatFromExtension(path);
    if (!format)
        return makeError("cannot tell the picture format of '" + path +
                         "' from its extension (use .png, .tga, .iff or .jpg)");
    Image image = renderJob(file, job, options, stats);
    auto written = writeImage(path, image, *format);
    if (rendered) *rendered = std::move(image);
    return written;
}

Expected<std::string> compareWithFile(const Image& rendered, const std::string& referencePath) {
    auto reference = readImage(referencePath);
    if (!reference) return reference.error();
    auto difference = compareImages(rendered, *reference);
    if (!difference) return makeError(referencePath + ": " + difference.error().message);
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "RMSE %.4f (%.6f on 0..1), PSNR %.2f dB, largest error %d at (%u, %u)",
                  difference->rmse, difference->rmseUnit, difference->psnr, difference->maxError,
                  difference->maxErrorX, difference->maxErrorY);
    return std::string(buf);
}

Expected<void> writeSampleMap(const std::vector<uint8_t>& map, uint32_t width, uint32_t height,
                              const std::string& path) {
    auto format = formatFromExtension(path);
    if (!format)
        return makeError("cannot tell the picture format of '" + path + "' from its extension");
    Image image = Image::blank(width, height, 3);
    for (size_t i = 0; i < map.size() && i < size_t{width} * height; ++i)
        if (map[i]) image.pixels[i * 3] = image.pixels[i * 3 + 1] = image.pixels[i * 3 + 2] = 255;
    return writeImage(path, image, *format);
}

Expected<std::string> frameName(const std::string& pattern, long frame) {
    std::string out;
    int conversions = 0;
    for (size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            out += pattern[i];
            continue;
        }
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            out += '%';
            ++i;
            continue;
        }
        size_t j = i + 1;
        bool zero = j < pattern.size() && pattern[j] == '0';
        if (zero) ++j;
        size_t widthStart = j;
        while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
        if (j >= pattern.size() || pattern[j] != 'd' || j - widthStart > 2)
            return makeError("'" + pattern +
                             "' is not a frame pattern: use one %d, %04d or similar");
        int width = j > widthStart ? std::stoi(pattern.substr(widthStart, j - widthStart)) : 0;
        std::string number = std::to_string(frame < 0 ? -frame : frame);
        if (static_cast<int>(number.size()) < width)
            number.insert(0, width - number.size(), zero ? '0' : ' ');
        if (frame < 0) number.insert(0, "-");
        out += number;
        ++conversions;
        i = j;
    }
    if (conversions != 1)
        return makeError("the frame pattern '" + pattern +
                         "' needs exactly one %d (e.g. frame%04d.png)");
    return out;
}

void printStats(const RenderStats& s, std::ostream& out) {
    const RayCounts& r = s.rays;
    uint64_t total = r.primary + r.shadow + r.reflected + r.refracted;
    char buf[640];
    std::snprintf(
        buf, sizeof buf,
        "pixels %llu (%llu supersampled), rays %llu (primary %llu, shadow %llu, reflected "
        "%llu, refracted %llu; %llu shadow rays needed no test, %llu were inferred)\ntime "
        "%s, %.3g rays/s, "
        "%.1f node visits and %.1f primitive tests per ray\n",
        (unsigned long long)s.pixels, (unsigned long long)s.supersampled, (unsigned long long)total,
        (unsigned long long)r.primary, (unsigned long long)r.shadow,
        (unsigned long long)r.reflected, (unsigned long long)r.refracted,
        (unsigned long long)r.shadowSkipped, (unsigned long long)r.shadowInferred,
        formatDuration(s.seconds).c_str(), s.seconds > 0 ? total / s.seconds : 0.0,
        total ? double(r.trace.nodeVisits) / total : 0.0,
        total ? double(r.trace.primitiveTests) / total : 0.0);
    out << buf;
}

} // namespace rs::render
