// rsaccuracy: speed against accuracy (tools/accuracy runs it). For each scene it renders a
// converged reference, then every ANTIALIAS 1..n × DISTRIB SOFTSHADOW 1..n setting, timing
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

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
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
    bool quiet = false;
};

// One render: the two sampling settings, its time and its error against the reference.
struct Measurement {
    uint32_t first = 1;  // ours: ANTIALIAS; POV-Ray: antialias depth (0 = off) or blur n
    uint32_t second = 1; // ours: DISTRIB SOFTSHADOW; POV-Ray: area light grid per axis
    double seconds = 0.0;
    ImageDifference error;
};

struct Family {
    std::string renderer; // "rsrun" or "povray"
    std::vector<Measurement> runs;
    double referenceSeconds = 0.0;
    std::string referenceDescription;
};

struct SceneResult {
    std::string name;
    uint32_t width = 0, height = 0;
    uint32_t jobAntialias = 1, jobSoftShadow = 1;
    bool areaLights = false, depthOfField = false;
    Family ours;
    std::optional<Family> pov;
    std::string povSkipped; // why there is no POV-Ray family
    std::vector<std::string> povApproximations;
    std::optional<ImageDifference> referencesApart; // our reference against POV-Ray's
};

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
        r.ours.renderer = "rsrun";
        r.ours.referenceSeconds = stats.seconds;
        r.ours.referenceDescription = "rsrun --reference " + std::to_string(o_.referenceSide) +
                                      " (" + std::to_string(o_.referenceSide * o_.referenceSide) +
                                      " jittered samples in every pixel, each with its own point "
                                      "on the lens and on every light)";

        uint32_t distribMax = r.areaLights ? o_.maxSamples : 1;
        for (uint32_t a = 1; a <= o_.maxSamples; ++a)
            for (uint32_t d = 1; d <= distribMax; ++d) {
                render::RenderOptions o;
                o.threads = o_.threads;
                o.antialias = a;
                o.softShadow = d;
                Measurement m{a, d, INFINITY, {}};
                Image picture;
                double spent = 0.0;
                for (uint32_t k = 0; k < o_.repeat || (spent < kMinTimedSeconds && k < kMaxRepeats);
                     ++k) {
                    render::RenderStats s;
                    picture = render::renderJob(scene.file.root(), 0, o, &s);
                    m.seconds = std::min(m.seconds, s.seconds);
                    spent += s.seconds;
                }
                m.error = mustCompare(picture, reference);
                if (a == o_.maxSamples && d == distribMax) writeOrDie(dir + "/best.png", picture);
                r.ours.runs.push_back(m);
                progress.step();
            }

        if (o_.povray) measurePov(scene, r, reference, dir, progress);
        return r;
    }

    // How many renders measure() does for this scene, for the progress line.
    size_t renders(const Scene& scene) const {
        size_t distrib = hasAreaLights(scene) ? o_.maxSamples : 1;
        size_t n = 1 + o_.maxSamples * distrib;
        if (o_.povray)
            n += 1 + povFirstValues(scene).size() * (hasAreaLights(scene) ? o_.maxSamples : 1);
        return n;
    }

  private:
    const Options& o_;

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
                  bool timed) {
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
        PovRun best{{}, INFINITY};
        double spent = 0.0;
        // A reference runs once; a measured run as often as the renders of ours.
        for (uint32_t k = 0;
             k < (timed ? o_.repeat : 1) || (timed && spent < kMinTimedSeconds && k < kMaxRepeats);
             ++k) {
            ChildResult c = run(args, dir, dir + "/" + stem + ".log");
            if (!c.ok) die("povray failed on " + dir + "/" + stem + ".pov (see " + stem + ".log)");
            double trace = povTime(c.output, "Trace Time");
            if (std::isnan(trace)) die("no Trace Time in " + dir + "/" + stem + ".log");
            best.seconds = std::min(best.seconds, trace);
            spent += trace;
        }
        best.picture = mustRead(dir + "/" + stem + ".png");
        return best;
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
        f.renderer = "povray";

        PovSampling refSampling{o_.povReferenceArea, false, o_.povReferenceBlur};
        std::vector<std::string> refAa{"+AM1", "+A0.0", "+R" + std::to_string(o_.povReferenceDepth),
                                       "+J1.0"};
        if (blur) refAa = {"-A"};
        PovRun ref = runPov(scene, dir, "pov-reference", refSampling, refAa, false);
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
                PovSampling sampling{area, true, blur ? first * first : 0};
                std::vector<std::string> aa{"-A"};
                if (!blur && first > 0) aa = {"+AM2", "+A0.1", "+R" + std::to_string(first)};
                PovRun p = runPov(scene, dir, "pov", sampling, aa, true);
                f.runs.push_back({first, area, p.seconds, mustCompare(p.picture, ref.picture)});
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

void writeCsv(const std::string& path, const std::vector<SceneResult>& results) {
    std::string csv = "scene,renderer,first,second,seconds,rmse,psnr,max_error\n";
    for (const SceneResult& r : results)
        for (const Family* f : {&r.ours, r.pov ? &*r.pov : nullptr}) {
            if (!f) continue;
            for (const Measurement& m : f->runs)
                csv += r.name + "," + f->renderer + "," + std::to_string(m.first) + "," +
                       std::to_string(m.second) + "," + g3(m.seconds) + "," + g3(m.error.rmse) +
                       "," + g3(m.error.psnr) + "," + std::to_string(m.error.maxError) + "\n";
        }
    mustWrite(path, csv);
}

// The chart: render time against RMSE, log-log; for us one curve per ANTIALIAS through
// DISTRIB 1..n (or one curve through ANTIALIAS 1..n when the scene has no area light), for
// POV-Ray one curve per antialiasing depth (or blur) through its area grids.
void writeChart(const SceneResult& r, const std::string& dataPath, const std::string& scriptPath,
                const std::string& pngPath) {
    std::string data, plot;
    int index = 0, oursCurves = 0;
    auto curves = [&](const Family& f, bool ours) {
        std::map<uint32_t, std::vector<const Measurement*>> byFirst;
        bool single = std::all_of(f.runs.begin(), f.runs.end(),
                                  [](const Measurement& m) { return m.second == 1; });
        for (const Measurement& m : f.runs) byFirst[single ? 0 : m.first].push_back(&m);
        for (const auto& [first, runs] : byFirst) {
            for (const Measurement* m : runs)
                data += g3(std::max(m->seconds, 1e-4)) + " " + g3(std::max(m->error.rmse, 1e-3)) +
                        " " + std::to_string(single ? m->first : m->second) + "\n";
            data += "\n\n";
            std::string title;
            if (ours)
                title = single ? "rsrun ANTIALIAS 1.." + std::to_string(runs.size())
                               : "rsrun ANTIALIAS " + std::to_string(first) + ", DISTRIB 1..n";
            else if (r.depthOfField)
                title = "POV-Ray blur_samples n²";
            else
                title = single ? "POV-Ray +AM2 +R0.." + std::to_string(runs.size() - 1)
                               : "POV-Ray +R" + std::to_string(first) + ", area n×n";
            // Ours in blues and greens, POV-Ray's in oranges and reds.
            static const char* oursColours[] = {"#08519c", "#4292c6", "#08306b", "#6baed6",
                                                "#006d2c", "#41ab5d", "#00441b", "#74c476"};
            static const char* povColours[] = {"#d94801", "#fd8d3c", "#a63603", "#f16913",
                                               "#cb181d", "#7f2704", "#fb6a4a", "#67000d"};
            size_t k = std::min<size_t>(ours ? index : index - oursCurves, 7);
            std::string colour = ours ? oursColours[k] : povColours[k];
            plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + "'" + dataPath +
                    "' index " + std::to_string(index) + " using 1:2 with linespoints " +
                    (ours ? "dt 1 pt 7" : "dt 2 pt 4") + " lc rgb '" + colour +
                    "' lw 1.5 title \"" + title + "\", '" + dataPath + "' index " +
                    std::to_string(index) + " using 1:2:3 with labels offset 0.8,0.5 tc rgb '" +
                    colour + "' font ',7' notitle";
            ++index;
        }
    };
    curves(r.ours, true);
    oursCurves = index;
    if (r.pov) curves(*r.pov, false);
    mustWrite(dataPath, data);
    std::string script = "set terminal pngcairo noenhanced size 900,600 font 'DejaVu Sans,10'\n"
                         "set output '" +
                         pngPath +
                         "'\n"
                         "set title \"" +
                         r.name +
                         ": error against render time (each against its own reference)\"\n"
                         "set logscale xy\nset grid\nset key outside right top\n"
                         "set xlabel 'render time (s)'\nset ylabel 'RMSE (0..255)'\n" +
                         plot + "\n";
    mustWrite(scriptPath, script);
    ChildResult c = run({"gnuplot", scriptPath}, ".", scriptPath + ".log");
    if (!c.ok) die("gnuplot failed on " + scriptPath + ":\n" + c.output);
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
    if (f.renderer == "rsrun")
        return "ANTIALIAS " + std::to_string(m.first) +
               (area ? ", DISTRIB " + std::to_string(m.second) : "");
    std::string s = blur ? "blur_samples " + std::to_string(m.first * m.first)
                         : (m.first == 0 ? "-A" : "+AM2 +R" + std::to_string(m.first));
    if (area) s += ", area " + std::to_string(m.second) + "×" + std::to_string(m.second);
    return s;
}

std::string machine() {
    std::ifstream cpu("/proc/cpuinfo");
    std::string line;
    while (std::getline(cpu, line))
        if (line.rfind("model name", 0) == 0) {
            size_t colon = line.find(':');
            return line.substr(colon + 2);
        }
    return "unknown CPU";
}

void writeDoc(const Options& o, const std::vector<SceneResult>& results, const std::string& docPath,
              const std::string& chartDir) {
    unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
    char date[32];
    std::time_t t = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&t));
    std::string d = "# Accuracy against render time\n\n";
    d += "Written by `tools/accuracy` on " + std::string(date) + " (" + machine() + ", " +
         std::to_string(threads) +
         " threads). Every figure on this page is a measurement of that run; run the command again "
         "to "
         "measure your machine (docs/tools.md describes its options).\n\n";
    d +=
        "## Method\n\n"
        "- Each scene's first job is rendered once as a converged reference, then at every "
        "ANTIALIAS 1.." +
        std::to_string(o.maxSamples) +
        " and, where the scene has area lights (a light with "
        "SIZE and SHADOW), every DISTRIB SOFTSHADOW 1.." +
        std::to_string(o.maxSamples) +
        " (scenes without one "
        "render the same picture at every DISTRIB, so only DISTRIB 1 is run).\n"
        "- The error is the RMSE over all channels on the 0..255 scale against the reference "
        "(`rsrun --compare` prints the same measure); the time is the render alone (no start-up, "
        "no scene loading), the fastest of " +
        std::to_string(o.repeat) +
        " runs.\n"
        "- POV-Ray 3.7 renders the same scene translated by rsaccuracy (geometry, camera, lights "
        "and surface attributes; what the translation leaves out is listed per scene). Its "
        "settings: adaptive antialiasing `+AM2 +A0.1 +R0..." +
        std::to_string(o.povMaxDepth) +
        "` (0 = off), "
        "area lights of n×n with `adaptive 1 jitter circular orient`, and for a camera with an "
        "aperture `focal_blur` with n² `blur_samples` instead of antialiasing. Its time is its own "
        "Trace Time (no parsing), with as many threads; its error is against its own converged "
        "reference, since its shading differs from RayStorm's.\n"
        "- Both renderers' references are listed with how far apart they are: that number is "
        "how close the translation is, not an error of either renderer.\n\n";
    d += "## Summary\n\nThe fastest setting that brings the RMSE to 1 or below (one grey level), "
         "and to "
         "2 or below:\n\n| scene | rsrun, RMSE ≤ 1 | POV-Ray, RMSE ≤ 1 | rsrun, RMSE ≤ 2 | "
         "POV-Ray, RMSE ≤ 2 |\n"
         "|---|---|---|---|---|\n";
    for (const SceneResult& r : results) {
        d += "| " + r.name + " |";
        for (double limit : {1.0, 2.0})
            for (const Family* f : {&r.ours, r.pov ? &*r.pov : nullptr}) {
                const Measurement* m = f ? fastestWithin(*f, limit) : nullptr;
                if (!f)
                    d += " not run |";
                else if (!m)
                    d += " not reached |";
                else
                    d += " " +
                         describeSetting(*f, *m, r.areaLights,
                                         r.depthOfField && f->renderer == "povray") +
                         ": " + g3(m->seconds) + " s |";
            }
        d += "\n";
    }
    for (const SceneResult& r : results) {
        d += "\n## " + r.name + "\n\n";
        d += "`scenes/" + r.name + ".ray`, " + std::to_string(r.width) + "×" +
             std::to_string(r.height) + "; the script itself asks for ANTIALIAS " +
             std::to_string(r.jobAntialias) + ", DISTRIB SOFTSHADOW " +
             std::to_string(r.jobSoftShadow) +
             (r.depthOfField ? "; depth of field (active from ANTIALIAS 2)" : "") + ".\n\n";
        d += "![" + r.name + "](" + chartDir + "/" + r.name + ".png)\n\n";
        d += "Reference: " + r.ours.referenceDescription + ", " + g3(r.ours.referenceSeconds) +
             " s.\n";
        if (r.pov) {
            d += "POV-Ray reference: " + r.pov->referenceDescription + ", " +
                 g3(r.pov->referenceSeconds) + " s.\n";
            if (r.referencesApart)
                d += "The two references differ by RMSE " + g3(r.referencesApart->rmse) + ".\n";
            if (!r.povApproximations.empty()) {
                d += "Translation: ";
                for (size_t i = 0; i < r.povApproximations.size(); ++i)
                    d += (i ? "; " : "") + r.povApproximations[i];
                d += ".\n";
            }
        } else if (!r.povSkipped.empty()) {
            d += "POV-Ray: not run (" + r.povSkipped + ").\n";
        }
        d += "\nrsrun, RMSE / render time:\n\n" + table(r.ours, "ANTIALIAS", "DISTRIB");
        if (r.pov)
            d += "\nPOV-Ray, RMSE / trace time:\n\n" +
                 table(*r.pov, r.depthOfField ? "blur n (n² samples)" : "+R (0 = -A)", "area");
    }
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
    app.add_flag("-q,--quiet", o.quiet, "No progress line");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return e.get_exit_code() == 0 ? code : 2;
    }
    fs::create_directories(o.out);

    std::vector<Scene> scenes;
    for (const std::string& path : o.scenes) scenes.push_back(compile(path));
    Runner runner(o);
    size_t total = 0;
    for (const Scene& s : scenes) total += runner.renders(s);
    Progress progress(total, !o.quiet);
    std::vector<SceneResult> results;
    for (const Scene& s : scenes) {
        results.push_back(runner.measure(s, progress));
        const SceneResult& r = results.back();
        const Measurement* best = fastestWithin(r.ours, 1.0);
        std::cout << r.name << ": " << r.ours.runs.size() << " rsrun renders"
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
        writeChart(r, fs::absolute(o.out + "/" + r.name + "/chart.dat").string(),
                   fs::absolute(o.out + "/" + r.name + "/chart.gp").string(),
                   fs::absolute(chartDir + "/" + r.name + ".png").string());
    std::string doc = o.doc.empty() ? o.out + "/accuracy.md" : o.doc;
    writeDoc(o, results, doc, o.doc.empty() ? fs::absolute(o.out).string() : "accuracy");
    std::cout << "wrote " << doc << ", " << o.out << "/accuracy.csv and the charts in " << chartDir
              << '\n';
    return 0;
}

} // namespace rs::bench

int main(int argc, char** argv) {
    return rs::bench::runAccuracy(argc, argv);
}
