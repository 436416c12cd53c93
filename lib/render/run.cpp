#include "render/run.h"

#include "base/numbers.h"
#include "base/progress.h"
#include "render/jobs.h"
#include "sceneio/pipeline.h"
#include "sceneio/scene_file.h"

#include <ostream>
#include <vector>

namespace rs::render {

namespace {

// A time or shutter interval as --time takes it: T, or FROM:TO with 0 <= FROM <= TO.
struct Interval {
    double from = 0, to = 0;
};

std::optional<Interval> parseInterval(const std::string& text) {
    auto number = [](const std::string& s, double& v) {
        float f;
        if (!parseReal(s, f) || f < 0) return false;
        v = f;
        return true;
    };
    Interval i;
    size_t colon = text.find(':');
    bool ok = colon == std::string::npos
                  ? number(text, i.from) && number(text, i.to)
                  : number(text.substr(0, colon), i.from) && number(text.substr(colon + 1), i.to) &&
                        i.from <= i.to;
    if (!ok) return std::nullopt;
    return i;
}

// Frames A-B with 0 <= A <= B.
struct FrameRange {
    long first = 0, last = -1;
};

std::optional<FrameRange> parseFrames(const std::string& text) {
    size_t dash = text.find('-', 1);
    int64_t a = 0, b = 0;
    if (dash == std::string::npos || !parseInteger(text.substr(0, dash), a) ||
        !parseInteger(text.substr(dash + 1), b) || a < 0 || a > b)
        return std::nullopt;
    return FrameRange{static_cast<long>(a), static_cast<long>(b)};
}

// One job rendered to its SAVEPIC names or to `output`, then the sample map, the comparison and
// the statistics the options ask for. False when something failed (said on `err`).
bool renderOne(const RunOptions& o, const fb::SceneFile& root, uint32_t index,
               const std::string& output, std::optional<Interval> time, const std::string& label,
               std::ostream& out, std::ostream& err) {
    ProgressLine progress(label, !o.quiet);
    RenderOptions options;
    options.threads = o.threads;
    options.progress = [&progress](double f) { progress.update(f); };
    options.seed = o.seed;
    options.antialias = o.antialias;
    options.softShadow = o.softShadow;
    options.adaptiveSoftShadow = o.adaptiveSoftShadow;
    options.referenceSide = o.reference;
    if (time) options.timeFrom = time->from, options.timeTo = time->to;
    std::vector<uint8_t> map;
    if (!o.sampleMap.empty()) options.sampleMap = &map;
    RenderStats stats;
    Image image;
    auto done = output.empty() ? renderToOutputs(root, index, o.directory, options, &stats, &image)
                               : renderToFile(root, index, output, options, &stats, &image);
    progress.finish();
    if (!done) {
        err << "rsrun: error: job " << index << ": " << done.error().message << '\n';
        return false;
    }
    bool ok = true;
    if (!o.sampleMap.empty()) {
        const fb::Job& j = *root.jobs()->Get(index);
        auto written = writeSampleMap(map, j.width(), j.height(), o.sampleMap);
        if (!written) {
            err << "rsrun: error: " << written.error().message << '\n';
            ok = false;
        }
    }
    if (!o.compare.empty()) {
        auto line = compareWithFile(image, o.compare);
        if (!line) {
            err << "rsrun: error: --compare: " << line.error().message << '\n';
            ok = false;
        } else {
            out << "job " << index << ": " << *line << '\n';
        }
    }
    if (o.stats) {
        err << "job " << index << ": ";
        printStats(stats, err);
    }
    return ok;
}

} // namespace

int run(const RunOptions& o, std::ostream& out, std::ostream& err) {
    auto file = sceneio::SceneFile::open(o.scene);
    if (!file) {
        err << "rsrun: error: " << file.error().message << '\n';
        return 1;
    }
    const fb::SceneFile& root = file->root();
    const uint32_t jobs = root.jobs() ? root.jobs()->size() : 0;
    if (o.list) {
        listJobs(root, out);
        return 0;
    }
    if (o.makefile) {
        sceneio::writeMakefile(root, o.scene, o.directory, o.self, out);
        return 0;
    }
    if (!o.stamps.empty()) {
        auto written = sceneio::writeStamps(file->bytes(), o.stamps);
        if (!written) {
            err << "rsrun: error: " << written.error().message << '\n';
            return 1;
        }
        return 0;
    }
    std::optional<Interval> time;
    if (!o.time.empty() && !(time = parseInterval(o.time))) {
        err << "rsrun: error: --time takes T or FROM:TO with 0 <= FROM <= TO, not '" << o.time
            << "'\n";
        return 2;
    }
    std::optional<uint32_t> job = o.job;
    std::optional<FrameRange> frames;
    if (!o.frames.empty()) {
        if (!(frames = parseFrames(o.frames))) {
            err << "rsrun: error: --frames takes A-B with 0 <= A <= B, not '" << o.frames << "'\n";
            return 2;
        }
        if (o.output.empty() || !frameName(o.output, 0)) {
            err << "rsrun: error: --frames needs -o with a frame pattern such as 'frame%04d.png'\n";
            return 2;
        }
        if (time) {
            err << "rsrun: error: --frames and --time do not go together\n";
            return 2;
        }
        if (!job) job = 0;
    }
    if (job && *job >= jobs) {
        err << "rsrun: error: there is no job " << *job << " (the file has " << jobs << ")\n";
        return 2;
    }
    if ((!o.output.empty() || !o.sampleMap.empty() || !o.compare.empty()) && !job) {
        if (jobs != 1) {
            err << "rsrun: error: -o, --compare and --sample-map need --job N: the file has "
                << jobs << " jobs\n";
            return 2;
        }
        job = 0;
    }

    if (frames) {
        // Frame f is rendered over f .. f + the job's shutter length.
        const fb::Job& j = *root.jobs()->Get(*job);
        double shutter = j.time_to() - j.time_from();
        for (long f = frames->first; f <= frames->last; ++f) {
            std::string name = *frameName(o.output, f);
            if (!renderOne(o, root, *job, name, Interval{double(f), double(f) + shutter}, name, out,
                           err))
                return 1;
        }
        return 0;
    }
    if (job)
        return renderOne(o, root, *job, o.output, time, "job " + std::to_string(*job), out, err)
                   ? 0
                   : 1;
    int status = 0;
    bool any = false;
    for (uint32_t i = 0; i < jobs; ++i) {
        const fb::Job& j = *root.jobs()->Get(i);
        if (!j.outputs() || j.outputs()->size() == 0) {
            if (!o.quiet)
                err << "rsrun: note: job " << i << " has no SAVEPIC; skipped (render it with --job "
                    << i << " -o FILE)\n";
            continue;
        }
        any = true;
        if (!renderOne(o, root, i, "", time, "job " + std::to_string(i), out, err)) status = 1;
    }
    if (!any && jobs == 0) err << "rsrun: note: the scene file has no jobs (no STARTRENDER)\n";
    return status;
}

} // namespace rs::render
