// rsscenes: RayStorm's own benchmark scenes against POV-Ray 3.7, whole process against whole
// process (tools/bench --scenes runs it). Every NAME.ray in the scene directory has a NAME.pov
// beside it, written by hand to show the same picture. Each script is compiled once by rsc,
// timed on its own; then rsrun renders the compiled scene and povray the .pov in child
// processes at every thread count asked for, the two tools taking turns round after round. The
// figures are each child's CPU time (user + system, from wait4) and wall time: the best of the
// rounds, the spread, and POV-Ray's over ours. Both pictures stay in the results directory with
// a side-by-side picture, and their PSNR is reported so that a changed scene or renderer shows.
#include "child.h"
#include "image/compare.h"
#include "image/image.h"
#include "sceneio/scene_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rs::bench {

namespace {

namespace fs = std::filesystem;

struct Options {
    std::string out = "scenes-results";
    std::string scenes = RS_BENCH_SCENES_DIR;
    std::string rsc = RS_RSC_PATH, rsrun = RS_RSRUN_PATH;
    std::vector<uint32_t> threads = {1, 2};
    // Each tool renders this many times per thread count, in turn with the other, and the
    // best counts: a machine shared with other work slows some runs and not others.
    uint32_t rounds = 3;
    std::string only;
};

// The runs of one tool at one thread count.
struct Runs {
    std::vector<double> cpu, wall; // one per round, in order
    ChildResult last;

    void add(const ChildResult& r) {
        cpu.push_back(r.cpu);
        wall.push_back(r.wall);
        last = r;
    }
};

double best(const std::vector<double>& v) {
    return v.empty() ? NAN : *std::min_element(v.begin(), v.end());
}

// How far the worst round is above the best, as "+N%"; "-" for a single round.
std::string spread(const std::vector<double>& v) {
    if (v.size() < 2) return "-";
    double lo = best(v), hi = *std::max_element(v.begin(), v.end());
    return "+" + fmt(100.0 * (hi - lo) / lo, 0) + "%";
}

// Each round's ratio of POV-Ray's figure over ours (the two ran one after the other), as
// "lo-hi": how far the machine's drift moves the ratio that the best runs give.
std::string roundRatios(const std::vector<double>& pov, const std::vector<double>& ours) {
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < pov.size() && i < ours.size(); ++i) {
        double ratio = pov[i] / ours[i];
        if (!std::isfinite(ratio)) continue;
        lo = std::min(lo, ratio);
        hi = std::max(hi, ratio);
    }
    return lo > hi ? "-" : fmt(lo) + "-" + fmt(hi);
}

struct Row {
    std::string scene, tool, threads = "-";
    size_t rounds = 0;
    double cpuBest = NAN, cpuWorst = NAN, wallBest = NAN, wallWorst = NAN;
    std::string cpuSpread = "-", wallSpread = "-";
    double cpuRatio = NAN, wallRatio = NAN, psnr = NAN;
    std::string note;
};

Row rowOf(const std::string& scene, const std::string& tool, const std::string& threads,
          const Runs& runs) {
    Row r;
    r.scene = scene;
    r.tool = tool;
    r.threads = threads;
    r.rounds = runs.cpu.size();
    r.cpuBest = best(runs.cpu);
    r.wallBest = best(runs.wall);
    r.cpuWorst = runs.cpu.empty() ? NAN : *std::max_element(runs.cpu.begin(), runs.cpu.end());
    r.wallWorst = runs.wall.empty() ? NAN : *std::max_element(runs.wall.begin(), runs.wall.end());
    r.cpuSpread = spread(runs.cpu);
    r.wallSpread = spread(runs.wall);
    return r;
}

// "POV-Ray 3.7.0.10 ..." from `povray --version`, which prints it on stderr.
std::string povrayVersion(const std::string& dir) {
    ChildResult r = runDirect({"povray", "--version"}, dir, dir + "/povray-version.log");
    std::istringstream lines(r.output);
    std::string line;
    while (std::getline(lines, line))
        if (line.rfind("POV-Ray ", 0) == 0) return line;
    return "unknown POV-Ray version";
}

// The width and height of the compiled scene's only job.
Expected<std::pair<uint32_t, uint32_t>> pictureSize(const std::string& rsb) {
    auto file = sceneio::SceneFile::open(rsb);
    if (!file) return file.error();
    if (!file->root().jobs() || file->root().jobs()->size() != 1)
        return makeError("a benchmark scene must have exactly one STARTRENDER");
    const fb::Job& job = *file->root().jobs()->Get(0);
    return std::pair{job.width(), job.height()};
}

// Both pictures next to each other, rsrun's on the left.
Image sideBySide(const Image& ours, const Image& pov) {
    Image out = Image::blank(ours.width + pov.width, std::max(ours.height, pov.height));
    for (uint32_t y = 0; y < out.height; ++y)
        for (uint32_t x = 0; x < out.width; ++x) {
            const Image& from = x < ours.width ? ours : pov;
            uint32_t fx = x < ours.width ? x : x - ours.width;
            if (y >= from.height) continue;
            const uint8_t* p = from.pixel(fx, y);
            std::copy(p, p + 3, out.pixel(x, y));
        }
    return out;
}

class SceneBench {
  public:
    explicit SceneBench(Options o) : o_(std::move(o)) {}

    int runAll(const std::vector<std::string>& names) {
        machine_ = machineDescription();
        povVersion_ = povrayVersion(o_.out);
        std::cerr << "rsscenes: " << machine_ << "; " << povVersion_ << "\n";
        for (const std::string& name : names) benchScene(name);
        printTable();
        writeFiles();
        return failures_ == 0 ? 0 : 1;
    }

  private:
    std::string path(const std::string& file) const { return o_.out + "/" + file; }

    bool check(const ChildResult& r, const std::string& what, const std::string& log) {
        if (r.ok) return true;
        std::cerr << "rsscenes: " << what << " failed (see " << log << "):\n" << r.output << "\n";
        ++failures_;
        return false;
    }

    void benchScene(const std::string& name) {
        std::cerr << "rsscenes: " << name << "\n";
        const std::string ray = o_.scenes + "/" + name + ".ray",
                          pov = o_.scenes + "/" + name + ".pov";
        const std::string rsb = path(name + ".rsb"), ourPicture = path(name + ".rsrun.png"),
                          povPicture = path(name + ".povray.png");

        // Compiled once, as a user compiles a scene once and renders it as often as it takes.
        Runs compile;
        const std::string rscLog = path(name + ".rsc.log");
        ChildResult c = runDirect({o_.rsc, ray, "-o", rsb}, o_.out, rscLog);
        if (!check(c, "rsc on " + ray, rscLog)) return;
        compile.add(c);
        Row rscRow = rowOf(name, "rsc", "-", compile);
        rscRow.note = "compiled once";
        rows_.push_back(rscRow);

        // POV-Ray is told the picture size the compiled scene has, so both render the same.
        auto size = pictureSize(rsb);
        if (!size) {
            std::cerr << "rsscenes: " << ray << ": " << size.error().message << "\n";
            ++failures_;
            return;
        }
        const std::string width = std::to_string(size->first),
                          height = std::to_string(size->second);

        for (uint32_t threads : o_.threads) {
            const std::string th = std::to_string(threads);
            const std::vector<std::string> ours = {o_.rsrun, rsb,  "--threads", th,
                                                   "-q",     "-o", ourPicture};
            // rsrun writes linear values, so POV-Ray writes its file without gamma. No
            // antialiasing: each .pov says its own sampling (area light, focal blur).
            const std::vector<std::string> theirs = {
                "povray", "+I" + pov, "+O" + povPicture, "+W" + width,    "+H" + height, "-D", "-V",
                "-A",     "+FN",      "+WT" + th,        "File_Gamma=1.0"};
            const std::string ourLog = path(name + ".rsrun.log"),
                              povLog = path(name + ".povray.log");
            Runs rsrun, povray;
            for (uint32_t round = 0; round < o_.rounds; ++round) {
                // The tools take turns going first, so that neither always follows the other.
                for (int turn = 0; turn < 2; ++turn) {
                    bool oursNow = (turn == 0) == (round % 2 == 0);
                    ChildResult r = oursNow ? runDirect(ours, o_.out, ourLog)
                                            : runDirect(theirs, o_.out, povLog);
                    if (!check(r, oursNow ? "rsrun on " + rsb : "povray on " + pov,
                               oursNow ? ourLog : povLog))
                        return;
                    (oursNow ? rsrun : povray).add(r);
                }
            }
            rows_.push_back(rowOf(name, "rsrun", th, rsrun));
            Row p = rowOf(name, "povray", th, povray);
            p.cpuRatio = p.cpuBest / rows_.back().cpuBest;
            p.wallRatio = p.wallBest / rows_.back().wallBest;
            p.note = "POV-Ray's parse " + fmt(povTime(povray.last.output, "Parse Time"), 3) +
                     " s, trace " + fmt(povTime(povray.last.output, "Trace Time"), 2) +
                     " s; ratio per round: CPU " + roundRatios(povray.cpu, rsrun.cpu) + ", wall " +
                     roundRatios(povray.wall, rsrun.wall);
            rows_.push_back(p);
        }
        comparePictures(name, ourPicture, povPicture);
    }

    // The PSNR of POV-Ray's picture against ours goes on the scene's POV-Ray rows.
    void comparePictures(const std::string& name, const std::string& ourPicture,
                         const std::string& povPicture) {
        auto ours = readImage(ourPicture);
        auto pov = readImage(povPicture);
        if (!ours || !pov) {
            std::cerr << "rsscenes: " << (!ours ? ours.error() : pov.error()).message << "\n";
            ++failures_;
            return;
        }
        auto difference = compareImages(*ours, *pov);
        if (!difference) {
            std::cerr << "rsscenes: " << name << ": " << difference.error().message << "\n";
            ++failures_;
            return;
        }
        for (Row& r : rows_)
            if (r.scene == name && r.tool == "povray") r.psnr = difference->psnr;
        pictures_.push_back(name + ": " + describe(*difference) + "; " + name + ".side.png");
        auto written =
            writeImage(path(name + ".side.png"), sideBySide(*ours, *pov), ImageFormat::Png);
        if (!written) {
            std::cerr << "rsscenes: " << written.error().message << "\n";
            ++failures_;
        }
    }

    void printTable() const {
        std::printf("\nmachine: %s\nrsc: %s\nrsrun: %s\n%s\n", machine_.c_str(), o_.rsc.c_str(),
                    o_.rsrun.c_str(), povVersion_.c_str());
        std::printf("\n%-8s %-7s %2s %9s %6s %9s %6s %6s %6s %6s  %s\n", "scene", "tool", "th",
                    "CPU s", "spread", "wall s", "spread", "CPU x", "wall x", "PSNR", "notes");
        for (const Row& r : rows_)
            std::printf("%-8s %-7s %2s %9s %6s %9s %6s %6s %6s %6s  %s\n", r.scene.c_str(),
                        r.tool.c_str(), r.threads.c_str(), fmt(r.cpuBest, 3).c_str(),
                        r.cpuSpread.c_str(), fmt(r.wallBest, 3).c_str(), r.wallSpread.c_str(),
                        fmt(r.cpuRatio).c_str(), fmt(r.wallRatio).c_str(), fmt(r.psnr).c_str(),
                        r.note.c_str());
        std::printf(
            "\nCPU s: user + system of the whole process; wall s: start to exit. Best of %u "
            "rounds; spread: the worst round over the best. CPU x, wall x: POV-Ray's best "
            "over rsrun's (above 1: rsrun is faster). PSNR: POV-Ray's picture against "
            "rsrun's, in dB.\n",
            o_.rounds);
        for (const std::string& p : pictures_) std::printf("%s\n", p.c_str());
    }

    void writeFiles() const {
        std::ofstream f(path("scenes.csv"));
        f << "scene,tool,threads,rounds,cpu_best_s,cpu_worst_s,wall_best_s,wall_worst_s,cpu_ratio,"
             "wall_ratio,psnr_db,notes\n";
        for (const Row& r : rows_)
            f << r.scene << ',' << r.tool << ',' << r.threads << ',' << r.rounds << ','
              << fmt(r.cpuBest, 4) << ',' << fmt(r.cpuWorst, 4) << ',' << fmt(r.wallBest, 4) << ','
              << fmt(r.wallWorst, 4) << ',' << fmt(r.cpuRatio, 3) << ',' << fmt(r.wallRatio, 3)
              << ',' << fmt(r.psnr, 2) << ",\"" << r.note << "\"\n";
        std::ofstream(path("machine.txt"))
            << machine_ << "\nrsc: " << o_.rsc << "\nrsrun: " << o_.rsrun << "\n"
            << povVersion_ << "\n";
        std::cerr << "rsscenes: wrote " << path("scenes.csv") << ", " << path("machine.txt")
                  << " and the pictures\n";
    }

    Options o_;
    std::string machine_, povVersion_;
    std::vector<Row> rows_;
    std::vector<std::string> pictures_; // one line per scene: the pictures' difference
    int failures_ = 0;
};

constexpr const char* kUsage =
    "usage: rsscenes [--out DIR] [--scenes DIR] [--only NAME] [--rounds N] [--threads N,N,...]\n"
    "                [--rsc FILE] [--rsrun FILE]\n"
    "Every option takes a value; docs/performance.md says what each one does.\n";

// The scenes to measure: every NAME.ray in the directory whose name contains `only`, each with
// its NAME.pov; nothing after saying what is missing.
std::optional<std::vector<std::string>> sceneNames(const Options& o) {
    std::error_code error;
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(o.scenes, error))
        if (e.path().extension() == ".ray") names.push_back(e.path().stem().string());
    if (error) {
        std::cerr << "rsscenes: cannot read --scenes " << o.scenes << ": " << error.message()
                  << "\n";
        return std::nullopt;
    }
    std::sort(names.begin(), names.end());
    std::vector<std::string> chosen;
    for (const std::string& n : names) {
        if (n.find(o.only) == std::string::npos) continue;
        if (!fs::exists(o.scenes + "/" + n + ".pov")) {
            std::cerr << "rsscenes: " << o.scenes << "/" << n << ".ray has no " << n
                      << ".pov beside it\n";
            return std::nullopt;
        }
        chosen.push_back(n);
    }
    if (chosen.empty()) {
        std::cerr << "rsscenes: no scene " << (o.only.empty() ? "" : "matching '" + o.only + "' ")
                  << "in " << o.scenes << "\n";
        return std::nullopt;
    }
    return chosen;
}

} // namespace

} // namespace rs::bench

int main(int argc, char** argv) {
    using rs::bench::kUsage;
    for (int i = 1; i < argc; ++i)
        if (std::string_view(argv[i]) == "--help" || std::string_view(argv[i]) == "-h") {
            std::cout << kUsage;
            return 0;
        }
    if (argc % 2 == 0) {
        std::cerr << "rsscenes: every option takes a value\n" << kUsage;
        return 2;
    }
    static const std::set<std::string> known = {"out",     "scenes", "only", "rounds",
                                                "threads", "rsc",    "rsrun"};
    std::map<std::string, std::string> a;
    for (int i = 1; i + 1 < argc; i += 2) {
        std::string k = argv[i];
        if (k.rfind("--", 0) != 0 || !known.count(k.substr(2))) {
            std::cerr << "rsscenes: unknown option " << k << "\n" << kUsage;
            return 2;
        }
        if (a.count(k.substr(2))) {
            std::cerr << "rsscenes: " << k << " is given twice\n";
            return 2;
        }
        a[k.substr(2)] = argv[i + 1];
    }
    rs::bench::Options o;
    for (auto [key, field] : {std::pair{"out", &o.out}, std::pair{"scenes", &o.scenes},
                              std::pair{"rsc", &o.rsc}, std::pair{"rsrun", &o.rsrun}})
        if (a.count(key)) {
            if (a[key].empty()) {
                std::cerr << "rsscenes: --" << key << " takes a path, not ''\n";
                return 2;
            }
            *field = a[key];
        }
    if (a.count("only")) o.only = a["only"];
    if (a.count("rounds")) {
        std::optional<uint32_t> v = rs::bench::wholeNumber("rsscenes", "rounds", a["rounds"], 1000);
        if (!v) return 2;
        o.rounds = *v;
    }
    if (a.count("threads")) {
        o.threads.clear();
        std::stringstream s(a["threads"]);
        std::string item;
        while (std::getline(s, item, ',')) {
            std::optional<uint32_t> v = rs::bench::wholeNumber("rsscenes", "threads", item, 1024);
            if (!v) return 2;
            if (std::find(o.threads.begin(), o.threads.end(), *v) != o.threads.end()) {
                std::cerr << "rsscenes: --threads names " << *v << " twice\n";
                return 2;
            }
            o.threads.push_back(*v);
        }
        if (o.threads.empty()) {
            std::cerr << "rsscenes: --threads takes whole numbers separated by commas, not '"
                      << a["threads"] << "'\n";
            return 2;
        }
    }
    for (const std::string* tool : {&o.rsc, &o.rsrun})
        if (!std::filesystem::is_regular_file(*tool)) {
            std::cerr << "rsscenes: no program " << *tool << "\n";
            return 2;
        }
    std::optional<std::vector<std::string>> names = rs::bench::sceneNames(o);
    if (!names) return 2;
    std::error_code error;
    std::filesystem::create_directories(o.out, error);
    if (error) {
        std::cerr << "rsscenes: cannot create --out " << o.out << ": " << error.message() << "\n";
        return 2;
    }
    // Children run in the results directory, so every path they get is absolute.
    auto absolute = [](std::string& p) {
        p = std::filesystem::absolute(p).lexically_normal().string();
    };
    for (std::string* p : {&o.out, &o.scenes, &o.rsc, &o.rsrun}) absolute(*p);
    return rs::bench::SceneBench(o).runAll(*names);
}
