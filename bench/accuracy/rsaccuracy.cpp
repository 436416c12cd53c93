// rsaccuracy: speed against accuracy (tools/accuracy runs it). For each scene it renders a
// converged reference, then every ANTIALIAS 1..n × DISTRIB SOFTSHADOW 1..n setting, on the fixed
// grid and, where the scene has area lights, in the adaptive mode (DISTRIB ... ADAPTIVE), timing
// each render and measuring its error against the reference; then the same scene translated
// for POV-Ray 3.7 with its adaptive antialiasing, adaptive area lights and focal blur, against
// POV-Ray's own converged reference. It writes the measurements as CSV, one chart per scene
// (gnuplot) and a Markdown page with the charts and tables.
#include "base/diagnostics.h"
#include "base/files.h"
#include "base/progress.h"
#include "base/source.h"
#include "child.h"
#include "compiler/compiler.h"
#include "image/compare.h"
#include "image/image.h"
#include "pov_scene.h"
#include "render/renderer.h"
#include "sceneio/scene_file.h"
#include "stability_scene.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace rs::bench {

namespace {

// Short renders are timed again until their runs add up to this, so that a render of a few
// milliseconds is not judged by one scheduling hiccup; the fastest run counts.
constexpr double kMinTimedSeconds = 0.5;
constexpr uint32_t kMaxRepeats = 20;

struct Options {
    std::vector<std::string> scenes;
    std::string out = "accuracy-results";
    std::string doc; // the Markdown page; its charts go to <its directory>/accuracy/
    uint32_t referenceSide = 32;
    uint32_t maxSamples = 8;
    uint32_t repeat = 3; // each timed render runs this often and keeps the fastest
    unsigned threads = 0;
    bool povray = true;
    uint32_t povReferenceDepth = 9; // +AM1 +R: a jittered R×R grid in every pixel
    uint32_t povReferenceArea = 12; // full jittered area_light grid per axis
    uint32_t povReferenceBlur = 1024;
    uint32_t povMaxDepth = 4; // +AM2 +R0..4
    bool adaptive = true;     // measure DISTRIB ... ADAPTIVE beside the grid on area-light scenes
    bool stability = true;    // chart the scene moved away from the origin
    bool quiet = false;
    std::string revision; // the code measured, as the page names it (tools/accuracy: git)
    double loadAtStart = NAN;
};

// One render: the two sampling settings, its time and its error against the reference.
struct Measurement {
    uint32_t first = 1;  // ours: ANTIALIAS; POV-Ray: antialias depth (0 = off) or blur n
    uint32_t second = 1; // ours: DISTRIB SOFTSHADOW; POV-Ray: area light grid per axis
    double seconds = 0.0;
    ImageDifference error;
    uint64_t shadowRays = 0; // ours: shadow ray segments traced (the same in every timed run)
    double fromGrid = NAN;   // adaptive: RMSE against the grid's picture at the same setting
};

// rsrun on the fixed grid, rsrun in the adaptive area-light mode, POV-Ray.
enum class Kind { Grid, Adaptive, Pov };

struct Family {
    Kind kind = Kind::Grid;
    std::vector<Measurement> runs;
    double referenceSeconds = 0.0;
    std::string referenceDescription;
};

const char* csvName(Kind k) {
    return k == Kind::Grid ? "rsrun" : k == Kind::Adaptive ? "rsrun-adaptive" : "povray";
}

struct SceneResult {
    std::string name;
    uint32_t width = 0, height = 0;
    uint32_t jobAntialias = 1, jobSoftShadow = 1;
    bool jobAdaptive = false;
    bool areaLights = false, depthOfField = false;
    Family ours;
    std::optional<Family> adaptive; // only where the scene has area lights
    std::optional<Family> pov;
    std::string povSkipped; // why there is no POV-Ray family
    std::vector<std::string> povApproximations;
    std::optional<ImageDifference> referencesApart; // our reference against POV-Ray's
};

// The one-minute load average: other processes on the machine slow every render down.
double loadAverage() {
    std::ifstream f("/proc/loadavg");
    double load = NAN;
    f >> load;
    return load;
}

[[noreturn]] void die(const std::string& message) {
    std::cerr << "rsaccuracy: error: " << message << '\n';
    std::exit(1);
}

std::string sceneName(const std::string& path) {
    return fs::path(path).stem().string();
}

Image mustRead(const std::string& path) {
    auto image = readImage(path);
    if (!image) die(image.error().message);
    return std::move(*image);
}

ImageDifference mustCompare(const Image& a, const Image& b) {
    auto d = compareImages(a, b);
    if (!d) die(d.error().message);
    return *d;
}

void mustWrite(const std::string& path, const std::string& text) {
    auto written = writeFileAtomically(path, text);
    if (!written) die(written.error().message);
}

// Counts the renders ahead so the progress line can say how far the whole run is.
class Progress {
  public:
    Progress(size_t total, bool enabled)
        : line_("accuracy", enabled), total_(std::max<size_t>(total, 1)) {}
    void step() { line_.update(double(++done_) / total_); }
    void finish() { line_.finish(); }

  private:
    ProgressLine line_;
    size_t total_, done_ = 0;
};

struct Scene {
    std::string path, name;
    sceneio::SceneFile file;
};

Scene compile(const std::string& path) {
    SourceManager sources;
    std::ostringstream messages;
    DiagnosticEngine diags(&messages);
    auto program = compileFile(sources, path, diags, {});
    if (!program) die("cannot compile " + path + ":\n" + messages.str());
    auto file = sceneio::SceneFile::fromBuffer(serialize(*program), path);
    if (!file) die(file.error().message);
    return Scene{path, sceneName(path), std::move(*file)};
}

const fb::Job& firstJob(const Scene& s) {
    if (!s.file.root().jobs() || s.file.root().jobs()->size() == 0)
        die(s.path + " has no STARTRENDER");
    return *s.file.root().jobs()->Get(0);
}

bool hasAreaLights(const Scene& s) {
    const fb::Job& job = firstJob(s);
    for (const fb::Light* l : *s.file.root().scenes()->Get(job.scene())->lights())
        if (l->size() > 0.0f && l->shadow()) return true;
    return false;
}

class Runner {
  public:
    explicit Runner(const Options& o) : o_(o) {}

    SceneResult measure(const Scene& scene, Progress& progress) {
        SceneResult r;
        r.name = scene.name;
        const fb::Job& job = firstJob(scene);
        r.width = job.width();
        r.height = job.height();
        r.jobAntialias = job.antialias()->samples();
        r.jobSoftShadow = job.distrib_softshadow();
        r.jobAdaptive = job.softshadow_adaptive();
        r.areaLights = hasAreaLights(scene);
        r.depthOfField = job.camera()->aperture() > 0.0f;

        std::string dir = fs::absolute(o_.out + "/" + scene.name).string();
        fs::create_directories(dir);
        render::RenderOptions options;
        options.threads = o_.threads;
        options.referenceSide = o_.referenceSide;
        render::RenderStats stats;
        Image reference = render::renderJob(scene.file.root(), 0, options, &stats);
        progress.step();
        writeOrDie(dir + "/reference.png", reference);
        r.ours.kind = Kind::Grid;
        r.ours.referenceSeconds = stats.seconds;
        r.ours.referenceDescription = "rsrun --reference " + std::to_string(o_.referenceSide) +
                                      " (" + std::to_string(o_.referenceSide * o_.referenceSide) +
                                      " jittered samples in every pixel, each with its own point "
                                      "on the lens and on every light)";
        if (adaptiveMeasured(scene)) {
            r.adaptive = Family{};
            r.adaptive->kind = Kind::Adaptive;
        }

        uint32_t distribMax = r.areaLights ? o_.maxSamples : 1;
        for (uint32_t a = 1; a <= o_.maxSamples; ++a)
            for (uint32_t d = 1; d <= distribMax; ++d) {
                // The grid's render and the adaptive one of the same setting in turn, so that
                // a change in the machine's load moves both alike.
                Measurement grid{a, d, INFINITY, {}, 0, NAN};
                Image gridPicture = renderOurs(scene, grid, false);
                grid.error = mustCompare(gridPicture, reference);
                bool last = a == o_.maxSamples && d == distribMax;
                if (last) writeOrDie(dir + "/best.png", gridPicture);
                if (r.adaptive) {
                    Measurement adaptive{a, d, INFINITY, {}, 0, NAN};
                    Image picture = renderOurs(scene, adaptive, true);
                    adaptive.error = mustCompare(picture, reference);
                    adaptive.fromGrid = mustCompare(picture, gridPicture).rmse;
                    if (last) writeOrDie(dir + "/best-adaptive.png", picture);
                    r.adaptive->runs.push_back(adaptive);
                }
                r.ours.runs.push_back(grid);
                retimeOurs(scene, r, r.ours.runs.size() - 1, true);
                progress.step();
                if (r.adaptive) progress.step();
            }

        if (o_.povray) measurePov(scene, r, reference, dir, progress);
        return r;
    }

    // How many renders measure() does for this scene, for the progress line.
    size_t renders(const Scene& scene) const {
        size_t distrib = hasAreaLights(scene) ? o_.maxSamples : 1;
        size_t n = 1 + o_.maxSamples * distrib * (adaptiveMeasured(scene) ? 2 : 1) * o_.repeat;
        if (o_.povray)
            n += 1 + povFirstValues(scene).size() * (hasAreaLights(scene) ? o_.maxSamples : 1) *
                         o_.repeat;
        return n;
    }

    // Another round of timing over every setting measure() measured, keeping the fastest. The
    // rounds go over every scene in turn, so that a stretch of load from other processes falls
    // on all settings alike instead of on the few timed during it.
    void retime(const Scene& scene, SceneResult& r, Progress& progress) {
        for (size_t i = 0; i < r.ours.runs.size(); ++i) {
            retimeOurs(scene, r, i, false);
            progress.step();
            if (r.adaptive) progress.step();
        }
        if (!r.pov) return;
        std::string dir = fs::absolute(o_.out + "/" + scene.name).string();
        for (Measurement& m : r.pov->runs) {
            auto [sampling, aa] = povSetting(scene, m.first, m.second);
            for (uint32_t k = 0, n = runsPerRound(m.seconds); k < n; ++k)
                m.seconds =
                    std::min(m.seconds, runPov(scene, dir, "pov", sampling, aa, false).seconds);
            progress.step();
        }
    }

  private:
    const Options& o_;

    bool adaptiveMeasured(const Scene& s) const { return o_.adaptive && hasAreaLights(s); }

    // How often a render runs in each round: short ones more, so that their runs over all
    // rounds add up to kMinTimedSeconds, with at most kMaxRepeats runs in all.
    uint32_t runsPerRound(double seconds) const {
        double wanted = std::ceil(kMinTimedSeconds / (o_.repeat * std::max(seconds, 1e-6)));
        uint32_t most = std::max<uint32_t>(1, kMaxRepeats / o_.repeat);
        return uint32_t(std::clamp(wanted, 1.0, double(most)));
    }

    // One render of our setting `m` on the fixed grid or in the adaptive area-light mode; the
    // fastest time so far and the shadow rays go into `m`.
    Image renderOurs(const Scene& scene, Measurement& m, bool adaptive) {
        render::RenderOptions o;
        o.threads = o_.threads;
        o.antialias = m.first;
        o.softShadow = m.second;
        // Said either way, so that a script's own DISTRIB ... ADAPTIVE does not decide.
        o.adaptiveSoftShadow = adaptive;
        render::RenderStats stats;
        Image picture = render::renderJob(scene.file.root(), 0, o, &stats);
        m.seconds = std::min(m.seconds, stats.seconds);
        m.shadowRays = stats.rays.shadow;
        return picture;
    }

    // Setting `i` of ours timed again in this round (the first round has rendered it once
    // already), the grid and the adaptive mode taking turns.
    void retimeOurs(const Scene& scene, SceneResult& r, size_t i, bool firstRound) {
        Measurement& grid = r.ours.runs[i];
        for (uint32_t k = firstRound ? 1 : 0, n = runsPerRound(grid.seconds); k < n; ++k) {
            renderOurs(scene, grid, false);
            if (r.adaptive) renderOurs(scene, r.adaptive->runs[i], true);
        }
    }

    void writeOrDie(const std::string& path, const Image& image) {
        auto written = writeImage(path, image, ImageFormat::Png);
        if (!written) die(written.error().message);
    }

    bool dof(const Scene& s) const {
        const fb::Job& job = firstJob(s);
        return job.camera()->aperture() > 0.0f;
    }

    // POV-Ray's first setting: with focal blur its blur samples (n² for n = 1..max), which
    // take the place of antialiasing; otherwise its adaptive antialiasing depth 0 (off) .. max.
    std::vector<uint32_t> povFirstValues(const Scene& s) const {
        std::vector<uint32_t> v;
        if (dof(s))
            for (uint32_t n = 1; n <= o_.maxSamples; ++n) v.push_back(n);
        else
            for (uint32_t depth = 0; depth <= o_.povMaxDepth; ++depth) v.push_back(depth);
        return v;
    }

    struct PovRun {
        Image picture;
        double seconds = 0.0;
    };

    PovRun runPov(const Scene& scene, const std::string& dir, const std::string& stem,
                  const PovSampling& sampling, const std::vector<std::string>& antialias,
                  bool readPicture) {
        auto pov = povScene(scene.file.root(), 0, sampling);
        if (!pov) die(pov.error().message);
        mustWrite(dir + "/" + stem + ".pov", pov->text);
        const fb::Job& job = firstJob(scene);
        unsigned threads =
            o_.threads ? o_.threads : std::max(1u, std::thread::hardware_concurrency());
        std::vector<std::string> args{"povray",
                                      "+I" + stem + ".pov",
                                      "+O" + stem + ".png",
                                      "+W" + std::to_string(job.width()),
                                      "+H" + std::to_string(job.height()),
                                      "+FN8",
                                      "-D",
                                      "-P",
                                      "+WT" + std::to_string(threads),
                                      "File_Gamma=1.0",
                                      "Display_Gamma=1.0"};
        args.insert(args.end(), antialias.begin(), antialias.end());
        ChildResult c = run(args, dir, dir + "/" + stem + ".log");
        if (!c.ok) die("povray failed on " + dir + "/" + stem + ".pov (see " + stem + ".log)");
        PovRun result{{}, povTime(c.output, "Trace Time")};
        if (std::isnan(result.seconds)) die("no Trace Time in " + dir + "/" + stem + ".log");
        if (readPicture) result.picture = mustRead(dir + "/" + stem + ".png");
        return result;
    }

    // POV-Ray's scene sampling and command-line antialiasing for a measured setting.
    std::pair<PovSampling, std::vector<std::string>> povSetting(const Scene& scene, uint32_t first,
                                                                uint32_t area) const {
        bool blur = dof(scene);
        std::vector<std::string> aa{"-A"};
        if (!blur && first > 0) aa = {"+AM2", "+A0.1", "+R" + std::to_string(first)};
        return {PovSampling{area, true, blur ? first * first : 0}, aa};
    }

    void measurePov(const Scene& scene, SceneResult& r, const Image& ourReference,
                    const std::string& dir, Progress& progress) {
        // With blur and area lights on, so that the notes say what those translations approximate.
        auto probe = povScene(scene.file.root(), 0, PovSampling{2, true, 4});
        if (!probe) {
            r.povSkipped = probe.error().message;
            return;
        }
        r.povApproximations = probe->approximations;
        bool blur = dof(scene);
        Family f;
        f.kind = Kind::Pov;

        PovSampling refSampling{o_.povReferenceArea, false, o_.povReferenceBlur};
        std::vector<std::string> refAa{"+AM1", "+A0.0", "+R" + std::to_string(o_.povReferenceDepth),
                                       "+J1.0"};
        if (blur) refAa = {"-A"};
        PovRun ref = runPov(scene, dir, "pov-reference", refSampling, refAa, true);
        progress.step();
        f.referenceSeconds = ref.seconds;
        f.referenceDescription =
            blur ? "POV-Ray with focal blur of " + std::to_string(o_.povReferenceBlur) + " samples"
                 : "POV-Ray +AM1 +A0.0 +R" + std::to_string(o_.povReferenceDepth) +
                       " +J1.0 (a jittered " + std::to_string(o_.povReferenceDepth) + "×" +
                       std::to_string(o_.povReferenceDepth) + " grid in every pixel)";
        if (r.areaLights)
            f.referenceDescription += ", area lights a full jittered " +
                                      std::to_string(o_.povReferenceArea) + "×" +
                                      std::to_string(o_.povReferenceArea) + " grid";
        r.referencesApart = mustCompare(ourReference, ref.picture);

        uint32_t areaMax = r.areaLights ? o_.maxSamples : 1;
        for (uint32_t first : povFirstValues(scene))
            for (uint32_t area = 1; area <= areaMax; ++area) {
                auto [sampling, aa] = povSetting(scene, first, area);
                PovRun p = runPov(scene, dir, "pov", sampling, aa, true);
                Measurement m{first, area, p.seconds, mustCompare(p.picture, ref.picture), 0, NAN};
                for (uint32_t k = 1, n = runsPerRound(m.seconds); k < n; ++k)
                    m.seconds =
                        std::min(m.seconds, runPov(scene, dir, "pov", sampling, aa, false).seconds);
                f.runs.push_back(m);
                progress.step();
            }
        r.pov = std::move(f);
    }
};

std::string g3(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

std::string percent(double fraction) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f %%", 100.0 * fraction);
    return buf;
}

// The families of a scene in the order the page and the chart show them.
std::vector<const Family*> families(const SceneResult& r) {
    std::vector<const Family*> v{&r.ours};
    if (r.adaptive) v.push_back(&*r.adaptive);
    if (r.pov) v.push_back(&*r.pov);
    return v;
}

void writeCsv(const std::string& path, const std::vector<SceneResult>& results) {
    std::string csv =
        "scene,renderer,first,second,seconds,rmse,psnr,max_error,shadow_rays,rmse_from_grid\n";
    for (const SceneResult& r : results)
        for (const Family* f : families(r))
            for (const Measurement& m : f->runs)
                csv += r.name + "," + csvName(f->kind) + "," + std::to_string(m.first) + "," +
                       std::to_string(m.second) + "," + g3(m.seconds) + "," + g3(m.error.rmse) +
                       "," + g3(m.error.psnr) + "," + std::to_string(m.error.maxError) + "," +
                       (f->kind == Kind::Pov ? std::string() : std::to_string(m.shadowRays)) + "," +
                       (std::isnan(m.fromGrid) ? std::string() : g3(m.fromGrid)) + "\n";
    mustWrite(path, csv);
}

// The settings no other setting of the family beats on both time and error, fastest first:
// what a user who wants a given error would pick.
std::vector<const Measurement*> paretoFront(const Family& f) {
    std::vector<const Measurement*> all;
    for (const Measurement& m : f.runs) all.push_back(&m);
    std::sort(all.begin(), all.end(), [](const Measurement* a, const Measurement* b) {
        return a->seconds != b->seconds ? a->seconds < b->seconds : a->error.rmse < b->error.rmse;
    });
    std::vector<const Measurement*> front;
    for (const Measurement* m : all)
        if (front.empty() || m->error.rmse < front.back()->error.rmse) front.push_back(m);
    return front;
}

// Log scales cannot show 0: a perfect render or an unmeasurably short one sits at the floor.
std::string point(const Measurement& m) {
    return g3(std::max(m.seconds, 1e-4)) + " " + g3(std::max(m.error.rmse, 1e-3));
}

void runGnuplot(const SceneResult& r, const std::string& data, const std::string& plot,
                const std::string& dataPath, const std::string& scriptPath,
                const std::string& pngPath) {
    mustWrite(dataPath, data);
    std::string script = "set terminal pngcairo noenhanced size 1000,620 font 'DejaVu Sans,10'\n"
                         "set output '" +
                         pngPath +
                         "'\n"
                         "set title \"" +
                         r.name +
                         ": error against render time (each against its own reference)\"\n"
                         "set logscale xy\nset grid\nset key inside bottom left opaque box\n"
                         "set xlabel 'render time (s)'\nset ylabel 'RMSE (0..255)'\n" +
                         plot + "\n";
    mustWrite(scriptPath, script);
    ChildResult c = run({"gnuplot", scriptPath}, ".", scriptPath + ".log");
    if (!c.ok) die("gnuplot failed on " + scriptPath + ":\n" + c.output);
}

// Scenes with area lights: every setting of each family as a faint point, and the family's
// Pareto front as a line through its settings, labelled with them. Three families of up to 64
// settings would be a tangle of curves; the fronts are what can be compared.
void writeParetoChart(const SceneResult& r, const std::string& dataPath,
                      const std::string& scriptPath, const std::string& pngPath) {
    struct Style {
        const char *name, *labels, *colour, *faint, *offset;
        int open, filled;
    };
    auto style = [](Kind k) -> Style {
        switch (k) {
        case Kind::Grid:
            return {
                "rsrun, fixed grid", "ANTIALIAS,DISTRIB", "#1f5fa8", "#8fb3dc", "0.7,0.7", 6, 7};
        case Kind::Adaptive:
            return {"rsrun, DISTRIB ... ADAPTIVE",
                    "ANTIALIAS,DISTRIB",
                    "#1b8a3a",
                    "#8cc99b",
                    "0.7,-0.7",
                    8,
                    9};
        case Kind::Pov:
        default:
            return {"POV-Ray, adaptive 1 area_light",
                    "+R,n for n×n",
                    "#d9480f",
                    "#f2a477",
                    "-0.7,0.7",
                    4,
                    5};
        }
    };
    std::string data, plot;
    int index = 0;
    auto add = [&](const std::string& line) {
        plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + line;
    };
    for (const Family* f : families(r)) {
        Style s = style(f->kind);
        for (const Measurement& m : f->runs) data += point(m) + "\n";
        data += "\n\n";
        add("'" + dataPath + "' index " + std::to_string(index++) + " using 1:2 with points pt " +
            std::to_string(s.open) + " ps 0.7 lc rgb '" + s.faint + "' title \"" + s.name +
            ": every setting\"");
        for (const Measurement* m : paretoFront(*f))
            data +=
                point(*m) + " " + std::to_string(m->first) + "," + std::to_string(m->second) + "\n";
        data += "\n\n";
        std::string front = "'" + dataPath + "' index " + std::to_string(index++);
        add(front + " using 1:2 with linespoints pt " + std::to_string(s.filled) +
            " ps 1.1 lw 2 lc rgb '" + s.colour + "' title \"" + s.name +
            ": fastest for its error (" + s.labels + ")\"");
        add(front + " using 1:2:3 with labels offset " + s.offset + " tc rgb '" + s.colour +
            "' font ',7' notitle");
    }
    runGnuplot(r, data, plot, dataPath, scriptPath, pngPath);
}

// Scenes without area lights: one curve per family through its single setting, for us
// ANTIALIAS 1..n, for POV-Ray its antialiasing depth (or blur).
void writeCurveChart(const SceneResult& r, const std::string& dataPath,
                     const std::string& scriptPath, const std::string& pngPath) {
    std::string data, plot;
    int index = 0;
    for (const Family* f : families(r)) {
        bool ours = f->kind != Kind::Pov;
        for (const Measurement& m : f->runs)
            data += point(m) + " " + std::to_string(m.first) + "\n";
        data += "\n\n";
        std::string title = ours ? "rsrun ANTIALIAS 1.." + std::to_string(f->runs.size())
                            : r.depthOfField
                                ? "POV-Ray blur_samples n²"
                                : "POV-Ray +AM2 +R0.." + std::to_string(f->runs.size() - 1);
        std::string colour = ours ? "#1f5fa8" : "#d9480f";
        plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + "'" + dataPath + "' index " +
                std::to_string(index) + " using 1:2 with linespoints " +
                (ours ? "dt 1 pt 7" : "dt 2 pt 4") + " lc rgb '" + colour + "' lw 1.5 title \"" +
                title + "\", '" + dataPath + "' index " + std::to_string(index) +
                " using 1:2:3 with labels offset 0.8,0.5 tc rgb '" + colour + "' font ',7' notitle";
        ++index;
    }
    runGnuplot(r, data, plot, dataPath, scriptPath, pngPath);
}

std::string cell(const Measurement& m) {
    return g3(m.error.rmse) + " / " + g3(m.seconds) + " s";
}

// The measurements as a matrix: rows the first setting, columns the second.
std::string table(const Family& f, const std::string& firstLabel, const std::string& secondLabel) {
    std::vector<uint32_t> firsts, seconds;
    for (const Measurement& m : f.runs) {
        if (std::find(firsts.begin(), firsts.end(), m.first) == firsts.end())
            firsts.push_back(m.first);
        if (std::find(seconds.begin(), seconds.end(), m.second) == seconds.end())
            seconds.push_back(m.second);
    }
    std::string t = "| " + firstLabel + " |";
    for (uint32_t s : seconds)
        t += seconds.size() == 1 ? " RMSE / time |"
                                 : " " + secondLabel + " " + std::to_string(s) + " |";
    t += "\n|---|";
    for (size_t i = 0; i < seconds.size(); ++i) t += "---|";
    t += "\n";
    for (uint32_t a : firsts) {
        t += "| " + std::to_string(a) + " |";
        for (uint32_t s : seconds)
            for (const Measurement& m : f.runs)
                if (m.first == a && m.second == s) t += " " + cell(m) + " |";
        t += "\n";
    }
    return t;
}

// The fastest render whose RMSE is at most `limit`, if any.
const Measurement* fastestWithin(const Family& f, double limit) {
    const Measurement* best = nullptr;
    for (const Measurement& m : f.runs)
        if (m.error.rmse <= limit && (!best || m.seconds < best->seconds)) best = &m;
    return best;
}

std::string describeSetting(const Family& f, const Measurement& m, bool area, bool blur) {
    if (f.kind != Kind::Pov)
        return "ANTIALIAS " + std::to_string(m.first) +
               (area ? ", DISTRIB " + std::to_string(m.second) : "") +
               (f.kind == Kind::Adaptive ? " ADAPTIVE" : "");
    std::string s = blur ? "blur_samples " + std::to_string(m.first * m.first)
                         : (m.first == 0 ? "-A" : "+AM2 +R" + std::to_string(m.first));
    if (area) s += ", area " + std::to_string(m.second) + "×" + std::to_string(m.second);
    return s;
}

// The adaptive mode against the grid at one DISTRIB, over every ANTIALIAS measured at both.
struct AdaptiveAtDistrib {
    uint32_t distrib = 0;
    double gridRays = 0, adaptiveRays = 0, gridSeconds = 0, adaptiveSeconds = 0;
    double fastest = INFINITY, slowest = 0; // adaptive time over the grid's, per setting
    double rmseAdded = -INFINITY;           // adaptive RMSE minus the grid's, the largest
    double apart = 0;                       // RMSE between the two pictures, the largest
    bool identical() const { return apart == 0.0; }
};

std::vector<AdaptiveAtDistrib> adaptiveByDistrib(const SceneResult& r) {
    std::map<uint32_t, AdaptiveAtDistrib> by;
    for (const Measurement& g : r.ours.runs)
        for (const Measurement& a : r.adaptive->runs) {
            if (g.first != a.first || g.second != a.second) continue;
            AdaptiveAtDistrib& x = by[g.second];
            x.distrib = g.second;
            x.gridRays += double(g.shadowRays);
            x.adaptiveRays += double(a.shadowRays);
            x.gridSeconds += g.seconds;
            x.adaptiveSeconds += a.seconds;
            x.fastest = std::min(x.fastest, a.seconds / g.seconds);
            x.slowest = std::max(x.slowest, a.seconds / g.seconds);
            x.rmseAdded = std::max(x.rmseAdded, a.error.rmse - g.error.rmse);
            x.apart = std::max(x.apart, a.fromGrid);
        }
    std::vector<AdaptiveAtDistrib> v;
    for (const auto& [d, x] : by) v.push_back(x);
    return v;
}

std::string signedG3(double v) {
    return (v > 0 ? "+" : "") + g3(v);
}

std::string adaptiveTable(const SceneResult& r, uint32_t maxSamples) {
    std::string n = std::to_string(maxSamples);
    std::string t = "| DISTRIB | shadow rays traced, adaptive / grid | render time, adaptive / "
                    "grid | RMSE added by the adaptive mode, largest over ANTIALIAS 1.." +
                    n +
                    " | adaptive picture against the grid's, largest RMSE |\n"
                    "|---|---|---|---|---|\n";
    for (const AdaptiveAtDistrib& x : adaptiveByDistrib(r))
        t += "| " + std::to_string(x.distrib) + " | " +
             (x.gridRays > 0 ? percent(x.adaptiveRays / x.gridRays) : "—") + " | " +
             percent(x.adaptiveSeconds / x.gridSeconds) + " | " + signedG3(x.rmseAdded) + " | " +
             (x.identical() ? std::string("identical") : g3(x.apart)) + " |\n";
    return t;
}

// The fastest adaptive render within `limit` whose picture is not the grid's: where it is, the
// mode changed nothing and any difference in time is the machine's.
const Measurement* fastestAdaptiveWithin(const Family& adaptive, double limit) {
    const Measurement* best = nullptr;
    for (const Measurement& m : adaptive.runs)
        if (m.fromGrid > 0.0 && m.error.rmse <= limit && (!best || m.seconds < best->seconds))
            best = &m;
    return best;
}

// "40 % to 60 %", or "60 %" when both round alike.
std::string span(double lo, double hi) {
    return percent(lo) == percent(hi) ? percent(lo) : percent(lo) + " to " + percent(hi);
}

std::string distribRange(const std::vector<uint32_t>& d) {
    if (d.size() == 1) return "DISTRIB " + std::to_string(d[0]);
    if (d.back() - d.front() + 1 == d.size())
        return "DISTRIB " + std::to_string(d.front()) + ".." + std::to_string(d.back());
    std::string s = "DISTRIB";
    for (size_t i = 0; i < d.size(); ++i) s += (i ? ", " : " ") + std::to_string(d[i]);
    return s;
}

// When the adaptive mode pays, in the measured figures: where its pictures are the grid's,
// from which DISTRIB every render of it is faster, and which errors it reaches faster.
std::string adaptiveFindings(const SceneResult& r) {
    const Family& grid = r.ours;
    const Family& adaptive = *r.adaptive;
    std::vector<AdaptiveAtDistrib> by = adaptiveByDistrib(r);
    std::string s;
    std::vector<uint32_t> same, cheaper;
    std::string sameTimes;
    for (const AdaptiveAtDistrib& x : by)
        if (x.identical()) {
            same.push_back(x.distrib);
            sameTimes +=
                (sameTimes.empty() ? "" : ", ") + percent(x.adaptiveSeconds / x.gridSeconds);
        }
    if (!same.empty())
        s += "At " + distribRange(same) +
             " the adaptive mode's pictures are the grid's (it traced every cell), and its renders "
             "took " +
             sameTimes + " of the grid's time. ";
    // The run of DISTRIB at the top where every adaptive render beat the grid's.
    double fastest = INFINITY, slowest = 0, added = -INFINITY, raysLo = INFINITY, raysHi = 0;
    for (auto x = by.rbegin(); x != by.rend() && !x->identical() && x->slowest < 1.0; ++x) {
        cheaper.insert(cheaper.begin(), x->distrib);
        fastest = std::min(fastest, x->fastest);
        slowest = std::max(slowest, x->slowest);
        added = std::max(added, x->rmseAdded);
        double rays = x->gridRays > 0 ? x->adaptiveRays / x->gridRays : 1.0;
        raysLo = std::min(raysLo, rays);
        raysHi = std::max(raysHi, rays);
    }
    if (!cheaper.empty())
        s += "At " + distribRange(cheaper) +
             " every adaptive render was faster than the grid's at the same setting (" +
             span(fastest, slowest) + " of its time, with " + span(raysLo, raysHi) +
             " of its shadow rays) and changed the RMSE by at most " + signedG3(added) + ". ";
    else
        s += "At no DISTRIB was every adaptive render faster than the grid's at the same "
             "setting. ";
    // The summary's two error levels and a stricter one.
    std::vector<std::string> pays, even;
    for (double limit : {2.0, 1.0, 0.5}) {
        const Measurement* g = fastestWithin(grid, limit);
        const Measurement* a = fastestAdaptiveWithin(adaptive, limit);
        std::string what = "RMSE ≤ " + g3(limit);
        auto said = [&](const Family& f, const Measurement* m) {
            return describeSetting(f, *m, true, false) + " in " + g3(m->seconds) + " s";
        };
        if (a && (!g || a->seconds < g->seconds))
            pays.push_back(what + " (" + said(adaptive, a) + " against " +
                           (g ? said(grid, g) : std::string("the grid not reaching it")) + ")");
        else if (g) {
            std::string other = a                                ? " against " + said(adaptive, a)
                                : fastestWithin(adaptive, limit) ? "; the adaptive mode only where "
                                                                   "its picture is the grid's"
                                                                 : "; the adaptive mode did not "
                                                                   "reach it";
            even.push_back(what + " (" + said(grid, g) + other + ")");
        }
    }
    if (!pays.empty()) {
        s += "It pays for ";
        for (size_t i = 0; i < pays.size(); ++i) s += (i ? ", " : "") + pays[i];
        s += ". ";
    }
    if (!even.empty()) {
        s += "The grid gets there as fast or faster for ";
        for (size_t i = 0; i < even.size(); ++i) s += (i ? ", " : "") + even[i];
        s += ".";
    }
    return s;
}

std::string summaryCell(const SceneResult& r, const Family* f, double limit) {
    if (!f) return " — |";
    const Measurement* m = fastestWithin(*f, limit);
    if (!m) return " not reached |";
    return " " + describeSetting(*f, *m, r.areaLights, r.depthOfField && f->kind == Kind::Pov) +
           (m->fromGrid == 0.0 ? " (the grid's picture)" : "") + ": " + g3(m->seconds) + " s |";
}

// The stability scene (stability_scene.h) at each offset, shrunk or not: PSNR against the scene
// at the origin, and what float positions alone allow (the origin scene with its positions
// rounded as at that offset).
struct StabilityPoint {
    double offset, scale;
    double psnr, limit; // 99 for identical pictures; 0 where the scene no longer compiles
};

std::optional<Image> renderText(const std::string& script, unsigned threads) {
    SourceManager sources;
    std::ostringstream messages;
    DiagnosticEngine diags(&messages);
    auto program = compileText(sources, "stability.ray", script, diags);
    if (!program) return std::nullopt;
    auto file = sceneio::SceneFile::fromBuffer(serialize(*program), "stability.rsb");
    if (!file) return std::nullopt;
    render::RenderOptions options;
    options.threads = threads;
    return render::renderJob(file->root(), 0, options);
}

std::vector<StabilityPoint> measureStability(const Options& o) {
    std::optional<Image> origin = renderText(placedScene(0, 1), o.threads);
    if (!origin) die("the stability scene does not compile");
    auto psnr = [&](const std::string& script) {
        std::optional<Image> image = renderText(script, o.threads);
        if (!image) return 0.0;
        return std::min(mustCompare(*image, *origin).psnr, 99.0);
    };
    std::vector<StabilityPoint> points;
    for (double scale : {1.0, 0.01})
        for (int e = 0; e <= 7; ++e) {
            double offset = std::pow(10.0, e);
            points.push_back({offset, scale, psnr(placedScene(offset, scale)),
                              psnr(placedScene(0, 1, offset, scale))});
        }
    return points;
}

void writeStabilityChart(const std::vector<StabilityPoint>& points, const std::string& dir,
                         const std::string& pngPath) {
    std::string data;
    for (double scale : {1.0, 0.01}) {
        for (const StabilityPoint& p : points)
            if (p.scale == scale)
                data += g3(p.offset) + " " + g3(p.psnr) + " " + g3(p.limit) + "\n";
        data += "\n\n";
    }
    mustWrite(dir + "/stability.dat", data);
    std::string script =
        "set terminal pngcairo noenhanced size 1000,520 font 'DejaVu Sans,10'\n"
        "set output '" +
        pngPath +
        "'\nset title 'The stability scene moved by an offset: PSNR against it at the "
        "origin'\nset logscale x\nset grid\nset key outside right\nset yrange [0:100]\n"
        "set xlabel 'offset of every position'\nset ylabel 'PSNR (dB, 99 = identical)'\n"
        "plot '" +
        dir +
        "/stability.dat' index 0 using 1:($2>0?$2:1/0) with linespoints lw 2 lc rgb '#7b2cbf' "
        "title 'rsrun, as it is', '' index 0 using 1:($3>0?$3:1/0) with lines dt 2 lw 2 lc rgb "
        "'#7b2cbf' title 'float positions allow', '' index 1 using 1:($2>0?$2:1/0) with "
        "linespoints lw 2 lc rgb '#1d8fd6' title 'rsrun, shrunk x0.01', '' index 1 using "
        "1:($3>0?$3:1/0) with lines dt 2 lw 2 lc rgb '#1d8fd6' title 'float positions allow, "
        "shrunk'\n";
    mustWrite(dir + "/stability.gp", script);
    ChildResult c = run({"gnuplot", dir + "/stability.gp"}, ".", dir + "/stability.gp.log");
    if (!c.ok) die("gnuplot failed on " + dir + "/stability.gp:\n" + c.output);
}

std::string stabilitySection(const std::vector<StabilityPoint>& points,
                             const std::string& chartDir) {
    std::string d =
        "## Stability far from the origin\n\n"
        "![stability](" +
        chartDir +
        "/stability.png)\n\n"
        "The scene of `bench/accuracy/stability_scene.h` (a mirror sphere, a glass sphere, a "
        "floor, one shadowing light, 160×120), rendered with every position moved by the same "
        "offset (and, in the second rows, shrunk by 100 first), against the same scene at the "
        "origin (PSNR over all channels; 99 dB stands for identical). Beside it, what float "
        "positions allow at all: the scene at the origin with its positions moved as rounding "
        "them to float at that offset moves them. No float renderer can do better than that "
        "line, since the scene file stores float positions; where rsrun's line meets it, float "
        "precision has ended it (tests/render/stability_test.cpp checks these figures).\n\n"
        "| offset |";
    for (const StabilityPoint& p : points)
        if (p.scale == 1.0) d += " " + g3(p.offset) + " |";
    d += "\n|---|";
    for (const StabilityPoint& p : points)
        if (p.scale == 1.0) d += "---|";
    for (double scale : {1.0, 0.01})
        for (bool limit : {false, true}) {
            d += std::string("\n| ") + (limit ? "float positions allow" : "rsrun") +
                 (scale == 1.0 ? "" : ", shrunk ×0.01") + " |";
            for (const StabilityPoint& p : points)
                if (p.scale == scale) {
                    double v = limit ? p.limit : p.psnr;
                    d += " " + (v <= 0.0 ? std::string("no scene") : g3(v) + " dB") + " |";
                }
        }
    return d + "\n";
}

void writeDoc(const Options& o, const std::vector<SceneResult>& results, const std::string& docPath,
              const std::string& chartDir, double runSeconds,
              const std::vector<StabilityPoint>& stability) {
    unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
    char date[32];
    std::time_t t = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&t));
    std::string d = "# Accuracy against render time\n\n";
    d += "Written by `tools/accuracy` on " + std::string(date) +
         (o.revision.empty() ? std::string() : " from " + o.revision) + ", on " +
         machineDescription() + ", with " + std::to_string(threads) + " threads; the run took " +
         g3(runSeconds / 60.0) +
         " minutes. Every figure on this page is a measurement of that run; run the command "
         "again to measure your machine (docs/tools.md describes its options).\n\n";
    std::string n = std::to_string(o.maxSamples);
    d += "## Method\n\n"
         "- Each scene's first job is rendered once as a converged reference, then at every "
         "ANTIALIAS 1.." +
         n +
         " and, where the scene has area lights (a light with SIZE and SHADOW), every DISTRIB "
         "SOFTSHADOW 1.." +
         n +
         " (scenes without one render the same picture at every DISTRIB, so only DISTRIB 1 is "
         "run).\n";
    if (o.adaptive)
        d += "- Where the scene has area lights, every one of those settings is rendered again in "
             "the adaptive area-light mode (`DISTRIB SOFTSHADOW m ADAPTIVE`, `rsrun "
             "--softshadow-mode adaptive`; [sampling.md](sampling.md#adaptive-area-lights-distrib"
             "--adaptive)), right after the same setting on the fixed grid; the grid's renders "
             "are made with the mode off whatever the script says.\n";
    d += "- The error is the RMSE over all channels on the 0..255 scale against the reference "
         "(`rsrun --compare` prints the same measure); the time is the render alone (no "
         "start-up, no scene loading), the fastest of " +
         std::to_string(o.repeat) +
         " rounds over every setting of every scene, so that a stretch of load from other "
         "processes does not fall on a few settings only (short renders run more often in each "
         "round, until their runs add up to " +
         g3(kMinTimedSeconds) + " s, at most " + std::to_string(kMaxRepeats) +
         " times). The machine's load average (one minute) was " + g3(o.loadAtStart) +
         " at the start and " + g3(loadAverage()) +
         " at the end.\n"
         "- POV-Ray 3.7 renders the same scene translated by rsaccuracy (geometry, camera, lights "
         "and surface attributes; what the translation leaves out is listed per scene). Its "
         "settings: adaptive antialiasing `+AM2 +A0.1 +R0.." +
         std::to_string(o.povMaxDepth) +
         "` (0 = off), area lights of n×n with `adaptive 1 jitter circular orient`, and for a "
         "camera with an aperture `focal_blur` with n² `blur_samples` instead of antialiasing. "
         "Its time is its own Trace Time (no parsing), with as many threads; its error is "
         "against its own converged reference, since its shading differs from RayStorm's.\n"
         "- The translation is calibrated to trace what RayStorm traces: the camera moves half "
         "a pixel left and down (RayStorm samples a pixel at its integer coordinate, POV-Ray at "
         "its centre); an n×n jittered area light gets axes of 2·SIZE·(n−1)/n (POV-Ray spreads "
         "its n points from end to end of an axis and jitters each by half a cell, so they "
         "reach n/(n−1) of half the axis); focal blur gets an aperture of 4·√(4/3)·APERTURE "
         "(POV-Ray's lens is a disk of radius aperture/4, and a disk of radius √(4/3)·APERTURE "
         "spreads its points as far along each axis as RayStorm's square lens of half-side "
         "APERTURE).\n"
         "- Both renderers' references are listed with how far apart they are: that number is "
         "how close the translation is, not an error of either renderer.\n\n";
    d += "## Summary\n\nThe fastest setting that brings the RMSE to 1 or below (one grey level), "
         "and to 2 or below (— : the scene has no area light, so there is no adaptive mode to "
         "measure):\n\n"
         "| scene | rsrun, RMSE ≤ 1 | rsrun adaptive, RMSE ≤ 1 | POV-Ray, RMSE ≤ 1 | rsrun, "
         "RMSE ≤ 2 | rsrun adaptive, RMSE ≤ 2 | POV-Ray, RMSE ≤ 2 |\n"
         "|---|---|---|---|---|---|---|\n";
    for (const SceneResult& r : results) {
        d += "| " + r.name + " |";
        for (double limit : {1.0, 2.0}) {
            d += summaryCell(r, &r.ours, limit);
            d += summaryCell(r, r.adaptive ? &*r.adaptive : nullptr, limit);
            d += o.povray && r.pov ? summaryCell(r, &*r.pov, limit) : " not run |";
        }
        d += "\n";
    }
    for (const SceneResult& r : results) {
        d += "\n## " + r.name + "\n\n";
        d += "`scenes/" + r.name + ".ray`, " + std::to_string(r.width) + "×" +
             std::to_string(r.height) + "; the script itself asks for ANTIALIAS " +
             std::to_string(r.jobAntialias) + ", DISTRIB SOFTSHADOW " +
             std::to_string(r.jobSoftShadow) + (r.jobAdaptive ? " ADAPTIVE" : "") +
             (r.depthOfField ? "; depth of field (active from ANTIALIAS 2)" : "") + ".\n\n";
        d += "![" + r.name + "](" + chartDir + "/" + r.name + ".png)\n\n";
        if (r.areaLights)
            d += "Each point is one setting; the lines join each family's settings that no "
                 "other setting of the family beats on both time and error, labelled with "
                 "them.\n\n";
        d += "Reference: " + r.ours.referenceDescription + ", " + g3(r.ours.referenceSeconds) +
             " s.\n";
        if (r.pov) {
            d += "POV-Ray reference: " + r.pov->referenceDescription + ", " +
                 g3(r.pov->referenceSeconds) + " s.\n";
            if (r.referencesApart)
                d += "The two references differ by RMSE " + g3(r.referencesApart->rmse) +
                     " (PSNR " + g3(r.referencesApart->psnr) + " dB).\n";
            if (!r.povApproximations.empty()) {
                d += "Translation: ";
                for (size_t i = 0; i < r.povApproximations.size(); ++i)
                    d += (i ? "; " : "") + r.povApproximations[i];
                d += ".\n";
            }
        } else if (!r.povSkipped.empty()) {
            d += "POV-Ray: not run (" + r.povSkipped + ").\n";
        }
        if (r.adaptive) d += "\n" + adaptiveFindings(r) + "\n";
        d += "\nrsrun" + std::string(r.adaptive ? " on the fixed grid" : "") +
             ", RMSE / render time:\n\n" + table(r.ours, "ANTIALIAS", "DISTRIB");
        if (r.adaptive) {
            d += "\nrsrun with DISTRIB ... ADAPTIVE, RMSE / render time:\n\n" +
                 table(*r.adaptive, "ANTIALIAS", "DISTRIB");
            d += "\nThe adaptive mode against the grid, DISTRIB by DISTRIB (rays and times "
                 "summed over ANTIALIAS 1.." +
                 n + "):\n\n" + adaptiveTable(r, o.maxSamples);
        }
        if (r.pov)
            d += "\nPOV-Ray, RMSE / trace time:\n\n" +
                 table(*r.pov, r.depthOfField ? "blur n (n² samples)" : "+R (0 = -A)", "area");
    }
    if (!stability.empty()) d += "\n" + stabilitySection(stability, chartDir);
    mustWrite(docPath, d);
}

} // namespace

int runAccuracy(int argc, char** argv) {
    Options o;
    CLI::App app{
        "rsaccuracy: chart error against render time for rsrun's and POV-Ray's sampling settings"};
    app.add_option("scenes", o.scenes, "Scene scripts (.ray) to measure")
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("--out", o.out,
                   "Directory for references, renders, POV-Ray scenes, data and CSV (default: "
                   "accuracy-results)");
    app.add_option(
        "--doc", o.doc,
        "Write the Markdown page here; its charts go to the folder 'accuracy' beside it");
    app.add_option("--reference", o.referenceSide, "rsrun reference samples per axis (default 32)")
        ->check(CLI::Range(2, 64));
    app.add_option("--max", o.maxSamples,
                   "Largest ANTIALIAS, DISTRIB, POV-Ray area grid and blur n (default 8)")
        ->check(CLI::Range(1, 8));
    app.add_option("--repeat", o.repeat,
                   "Time every render this often and keep the fastest (default 3)")
        ->check(CLI::Range(1, 20));
    app.add_option("--threads", o.threads, "Threads for both renderers (default: every core)")
        ->check(CLI::PositiveNumber);
    app.add_option("--povray", o.povray, "Measure POV-Ray too (1, the default) or not (0)");
    app.add_option("--pov-reference-depth", o.povReferenceDepth,
                   "POV-Ray reference +AM1 +R depth (default 9)")
        ->check(CLI::Range(2, 9));
    app.add_option("--pov-reference-area", o.povReferenceArea,
                   "POV-Ray reference area light grid per axis (default 12)")
        ->check(CLI::Range(2, 64));
    app.add_option("--pov-max-depth", o.povMaxDepth,
                   "Largest POV-Ray +AM2 depth measured (default 4)")
        ->check(CLI::Range(1, 9));
    app.add_option("--adaptive", o.adaptive,
                   "Measure DISTRIB ... ADAPTIVE beside the grid where a scene has area lights "
                   "(1, the default) or not (0)");
    app.add_option("--stability", o.stability,
                   "Chart the stability scene moved away from the origin (1, the default) or not "
                   "(0)");
    app.add_option("--revision", o.revision,
                   "The code measured, as the page names it (tools/accuracy passes the commit)");
    app.add_flag("-q,--quiet", o.quiet, "No progress line");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return e.get_exit_code() == 0 ? code : 2;
    }
    fs::create_directories(o.out);
    const double started = now();
    o.loadAtStart = loadAverage();

    std::vector<Scene> scenes;
    for (const std::string& path : o.scenes) scenes.push_back(compile(path));
    Runner runner(o);
    size_t total = 0;
    for (const Scene& s : scenes) total += runner.renders(s);
    Progress progress(total, !o.quiet);
    std::vector<SceneResult> results;
    for (const Scene& s : scenes) results.push_back(runner.measure(s, progress));
    for (uint32_t round = 1; round < o.repeat; ++round)
        for (size_t i = 0; i < scenes.size(); ++i) runner.retime(scenes[i], results[i], progress);
    for (const SceneResult& r : results) {
        const Measurement* best = fastestWithin(r.ours, 1.0);
        std::cout << r.name << ": " << r.ours.runs.size() << " rsrun renders"
                  << (r.adaptive ? ", " + std::to_string(r.adaptive->runs.size()) + " adaptive"
                                 : std::string())
                  << (r.pov ? ", " + std::to_string(r.pov->runs.size()) + " POV-Ray renders"
                            : std::string())
                  << "; RMSE <= 1 "
                  << (best ? "from " + describeSetting(r.ours, *best, r.areaLights, false)
                           : "not reached")
                  << std::endl;
    }
    progress.finish();
    writeCsv(o.out + "/accuracy.csv", results);

    std::string chartDir = o.doc.empty() ? fs::absolute(o.out).string()
                                         : (fs::path(o.doc).parent_path() / "accuracy").string();
    fs::create_directories(chartDir);
    for (const SceneResult& r : results)
        (r.areaLights ? writeParetoChart : writeCurveChart)(
            r, fs::absolute(o.out + "/" + r.name + "/chart.dat").string(),
            fs::absolute(o.out + "/" + r.name + "/chart.gp").string(),
            fs::absolute(chartDir + "/" + r.name + ".png").string());
    std::vector<StabilityPoint> stability;
    if (o.stability) {
        stability = measureStability(o);
        writeStabilityChart(stability, fs::absolute(o.out).string(),
                            fs::absolute(chartDir + "/stability.png").string());
    }
    std::string doc = o.doc.empty() ? o.out + "/accuracy.md" : o.doc;
    writeDoc(o, results, doc, o.doc.empty() ? fs::absolute(o.out).string() : "accuracy",
             now() - started, stability);
    std::cout << "wrote " << doc << ", " << o.out << "/accuracy.csv and the charts in " << chartDir
              << '\n';
    return 0;
}

} // namespace rs::bench

int main(int argc, char** argv) {
    return rs::bench::runAccuracy(argc, argv);
}
