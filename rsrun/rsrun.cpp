// rsrun: renders the jobs of a compiled scene file. Options, then one call into lib/render.
#include "render/run.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"rsrun: render the jobs of a RayStorm scene file (.rsb, made by rsc)"};
    app.set_version_flag("--version", std::string("rsrun ") + RS_VERSION_STRING);
    rs::render::RunOptions o;
    int job = -1;
    std::string softShadowMode;
    app.add_option("scene", o.scene, "The scene file to render")->required();
    app.add_option("-C,--directory", o.directory,
                   "Write SAVEPIC pictures relative to this directory (default: .)");
    app.add_option("--job", job, "Render only this job (see --list)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("-o,--output", o.output,
                   "Write the picture to this file instead (format from its extension; needs --job "
                   "unless the file has one job)");
    app.add_flag("--list", o.list, "List the jobs and exit");
    app.add_option("--threads", o.threads, "Render with this many threads (default: every core)")
        ->check(CLI::PositiveNumber);
    app.add_flag("-q,--quiet", o.quiet, "No progress line");
    app.add_flag("--stats", o.stats,
                 "Print rays traced by kind, time and rays per second on stderr");
    app.add_option("--seed", o.seed,
                   "Key every random number (RANDJIT, references) with this seed (default 0)");
    app.add_option("--antialias", o.antialias,
                   "Render with this ANTIALIAS instead of the job's (1..8)")
        ->check(CLI::Range(1, 8));
    app.add_option("--softshadow", o.softShadow,
                   "Render with this DISTRIB SOFTSHADOW instead of the job's (1..8)")
        ->check(CLI::Range(1, 8));
    app.add_option("--softshadow-mode", softShadowMode,
                   "Sample area lights on the whole grid or adaptively (DISTRIB ... ADAPTIVE) "
                   "instead of as the job says: grid or adaptive")
        ->check(CLI::IsMember({"grid", "adaptive"}));
    app.add_option("--reference", o.reference,
                   "Render a converged reference: N×N jittered samples in every pixel, each with "
                   "its own lens and light point")
        ->check(CLI::Range(1, 64));
    app.add_option("--compare", o.compare,
                   "After rendering, print RMSE, PSNR and the largest error against this picture");
    app.add_option("--sample-map", o.sampleMap,
                   "Write a picture of which pixels were supersampled (white) to this file; needs "
                   "--job or a single job");
    app.add_option(
        "--time", o.time,
        "Render at time T, or over the shutter interval FROM:TO, instead of the job's FROM/TO");
    app.add_option("--frames", o.frames,
                   "Render frames A-B of the job (frame f over f .. f + the job's shutter length) "
                   "to -o PATTERN, e.g. -o 'f%04d.png'");
    app.add_flag("--makefile", o.makefile,
                 "Print Makefile rules with one target per picture (relative to -C DIR) and exit");
    app.add_option("--stamps", o.stamps,
                   "Write one stamp file per job into this directory, rewritten only when the job "
                   "changes, and exit (the --makefile rules use it)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return e.get_exit_code() == 0 ? code : 2;
    }

    if (job >= 0) o.job = static_cast<uint32_t>(job);
    if (!softShadowMode.empty()) o.adaptiveSoftShadow = softShadowMode == "adaptive";
    // The make rules run this very rsrun.
    std::error_code ec;
    std::string self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
    if (!ec && !self.empty()) o.self = self;
    return rs::render::run(o, std::cout, std::cerr);
}
