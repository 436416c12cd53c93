// rsrun: renders the jobs of a compiled scene file.
#include "base/progress.h"
#include "render/jobs.h"
#include "sceneio/pipeline.h"
#include "sceneio/scene_file.h"
#include "script/readargs.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <optional>

int main(int argc, char** argv) {
    CLI::App app{"rsrun: render the jobs of a RayStorm scene file (.rsb, made by rsc)"};
    app.set_version_flag("--version", std::string("rsrun ") + RS_VERSION_STRING);
    std::string input, directory = ".", output;
    int job = -1;
    unsigned threads = 0;
    bool list = false, quiet = false, stats = false;
    uint64_t seed = 0;
    uint32_t antialias = 0, softShadow = 0, reference = 0;
    std::string compare, sampleMap, time, frames, stamps, softShadowMode;
    bool makefile = false;
    app.add_option("scene", input, "The scene file to render")->required();
    app.add_option("-C,--directory", directory,
                   "Write SAVEPIC pictures relative to this directory (default: .)");
    app.add_option("--job", job, "Render only this job (see --list)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("-o,--output", output,
                   "Write the picture to this file instead (format from its extension; needs --job "
                   "unless the file has one job)");
    app.add_flag("--list", list, "List the jobs and exit");
    app.add_option("--threads", threads, "Render with this many threads (default: every core)")
        ->check(CLI::PositiveNumber);
    app.add_flag("-q,--quiet", quiet, "No progress line");
    app.add_flag("--stats", stats, "Print rays traced by kind, time and rays per second on stderr");
    app.add_option("--seed", seed,
                   "Key every random number (RANDJIT, references) with this seed (default 0)");
    app.add_option("--antialias", antialias,
                   "Render with this ANTIALIAS instead of the job's (1..8)")
        ->check(CLI::Range(1, 8));
    app.add_option("--softshadow", softShadow,
                   "Render with this DISTRIB SOFTSHADOW instead of the job's (1..8)")
        ->check(CLI::Range(1, 8));
    app.add_option("--softshadow-mode", softShadowMode,
                   "Sample area lights on the whole grid or adaptively (DISTRIB ... ADAPTIVE) "
                   "instead of as the job says: grid or adaptive")
        ->check(CLI::IsMember({"grid", "adaptive"}));
    app.add_option("--reference", reference,
                   "Render a converged reference: N×N jittered samples in every pixel, each with "
                   "its own lens and light point")
        ->check(CLI::Range(1, 64));
    app.add_option("--compare", compare,
                   "After rendering, print RMSE, PSNR and the largest error against this picture");
    app.add_option("--sample-map", sampleMap,
                   "Write a picture of which pixels were supersampled (white) to this file; needs "
                   "--job or a single job");
    app.add_option(
        "--time", time,
        "Render at time T, or over the shutter interval FROM:TO, instead of the job's FROM/TO");
    app.add_option("--frames", frames,
                   "Render frames A-B of the job (frame f over f .. f + the job's shutter length) "
                   "to -o PATTERN, e.g. -o 'f%04d.png'");
    app.add_flag("--makefile", makefile,
                 "Print Makefile rules with one target per picture (relative to -C DIR) and exit");
    app.add_option("--stamps", stamps,
                   "Write one stamp file per job into this directory, rewritten only when the job "
                   "changes, and exit (the --makefile rules use it)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return e.get_exit_code() == 0 ? code : 2;
    }

    auto file = rs::sceneio::SceneFile::open(input);
    if (!file) {
        std::cerr << "rsrun: error: " << file.error().message << '\n';
        return 1;
    }
    const rs::fb::SceneFile& root = file->root();
    uint32_t jobs = root.jobs() ? root.jobs()->size() : 0;
    if (list) {
        rs::render::listJobs(root, std::cout);
        return 0;
    }
    if (makefile) {
        std::error_code ec;
        std::string self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
        rs::sceneio::writeMakefile(root, input, directory, ec || self.empty() ? "rsrun" : self,
                                   std::cout);
        return 0;
    }
    if (!stamps.empty()) {
        auto written = rs::sceneio::writeStamps(file->bytes(), stamps);
        if (!written) {
            std::cerr << "rsrun: error: " << written.error().message << '\n';
            return 1;
        }
        return 0;
    }
    std::optional<double> timeFrom, timeTo;
    if (!time.empty()) {
        auto number = [](const std::string& s, double& v) {
            float f;
            if (!rs::parseReal(s, f) || f < 0) return false;
            v = f;
            return true;
        };
        size_t colon = time.find(':');
        double a = 0, b = 0;
        bool ok = colon == std::string::npos ? number(time, a) && number(time, b)
                                             : number(time.substr(0, colon), a) &&
                                                   number(time.substr(colon + 1), b) && a <= b;
        if (!ok) {
            std::cerr << "rsrun: error: --time takes T or FROM:TO with 0 <= FROM <= TO, not '"
                      << time << "'\n";
            return 2;
        }
        timeFrom = a, timeTo = b;
    }
    long frameFirst = 0, frameLast = -1;
    if (!frames.empty()) {
        size_t dash = frames.find('-', 1);
        int64_t a = 0, b = 0;
        bool ok = dash != std::string::npos && rs::parseInteger(frames.substr(0, dash), a) &&
                  rs::parseInteger(frames.substr(dash + 1), b) && a >= 0 && a <= b;
        if (!ok) {
            std::cerr << "rsrun: error: --frames takes A-B with 0 <= A <= B, not '" << frames
                      << "'\n";
            return 2;
        }
        if (output.empty() || !rs::render::frameName(output, 0)) {
            std::cerr
                << "rsrun: error: --frames needs -o with a frame pattern such as 'frame%04d.png'\n";
            return 2;
        }
        if (!time.empty()) {
            std::cerr << "rsrun: error: --frames and --time do not go together\n";
            return 2;
        }
        frameFirst = a, frameLast = b;
        if (job < 0) job = 0;
    }
    if (job >= 0 && static_cast<uint32_t>(job) >= jobs) {
        std::cerr << "rsrun: error: there is no job " << job << " (the file has " << jobs << ")\n";
        return 2;
    }
    if ((!output.empty() || !sampleMap.empty() || !compare.empty()) && job < 0) {
        if (jobs != 1) {
            std::cerr << "rsrun: error: -o, --compare and --sample-map need --job N: the file has "
                      << jobs << " jobs\n";
            return 2;
        }
        job = 0;
    }

    int status = 0;
    auto run = [&](uint32_t index) {
        rs::ProgressLine progress(frames.empty() ? "job " + std::to_string(index) : output, !quiet);
        rs::render::RenderOptions options;
        options.threads = threads;
        options.progress = [&progress](double f) { progress.update(f); };
        options.seed = seed;
        options.antialias = antialias;
        options.softShadow = softShadow;
        if (!softShadowMode.empty()) options.adaptiveSoftShadow = softShadowMode == "adaptive";
        options.referenceSide = reference;
        options.timeFrom = timeFrom;
        options.timeTo = timeTo;
        std::vector<uint8_t> map;
        if (!sampleMap.empty()) options.sampleMap = &map;
        rs::render::RenderStats s;
        rs::Image image;
        auto done = output.empty()
                        ? rs::render::renderToOutputs(root, index, directory, options, &s, &image)
                        : rs::render::renderToFile(root, index, output, options, &s, &image);
        progress.finish();
        if (!done) {
            std::cerr << "rsrun: error: job " << index << ": " << done.error().message << '\n';
            status = 1;
            return;
        }
        if (!sampleMap.empty()) {
            const rs::fb::Job& j = *root.jobs()->Get(index);
            auto written = rs::render::writeSampleMap(map, j.width(), j.height(), sampleMap);
            if (!written) {
                std::cerr << "rsrun: error: " << written.error().message << '\n';
                status = 1;
            }
        }
        if (!compare.empty()) {
            auto line = rs::render::compareWithFile(image, compare);
            if (!line) {
                std::cerr << "rsrun: error: --compare: " << line.error().message << '\n';
                status = 1;
            } else {
                std::cout << "job " << index << ": " << *line << '\n';
            }
        }
        if (stats) {
            std::cerr << "job " << index << ": ";
            rs::render::printStats(s, std::cerr);
        }
    };
    if (frameLast >= frameFirst && job >= 0) {
        const rs::fb::Job& j = *root.jobs()->Get(static_cast<uint32_t>(job));
        double shutter = j.time_to() - j.time_from();
        std::string pattern = output;
        for (long f = frameFirst; f <= frameLast && status == 0; ++f) {
            output = *rs::render::frameName(pattern, f);
            timeFrom = double(f), timeTo = double(f) + shutter;
            run(static_cast<uint32_t>(job));
        }
    } else if (job >= 0) {
        run(static_cast<uint32_t>(job));
    } else {
        bool any = false;
        for (uint32_t i = 0; i < jobs; ++i) {
            const rs::fb::Job& j = *root.jobs()->Get(i);
            if (!j.outputs() || j.outputs()->size() == 0) {
                if (!quiet)
                    std::cerr << "rsrun: note: job " << i
                              << " has no SAVEPIC; skipped (render it with --job " << i
                              << " -o FILE)\n";
                continue;
            }
            any = true;
            run(i);
        }
        if (!any && jobs == 0)
            std::cerr << "rsrun: note: the scene file has no jobs (no STARTRENDER)\n";
    }
    return status;
}
