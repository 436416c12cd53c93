// bench: child processes for the benchmark drivers, timed with wait4, and the little they
// share besides (the processor's description, whole-number options, number formatting).
#include "child.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <spawn.h>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>

extern char** environ;

namespace rs::bench {

namespace {

double cpuSeconds(const struct rusage& u) {
    return double(u.ru_utime.tv_sec) + u.ru_utime.tv_usec * 1e-6 + double(u.ru_stime.tv_sec) +
           u.ru_stime.tv_usec * 1e-6;
}

// The child's output from its log, and its "key value" lines as values.
void readOutput(const std::string& log, ChildResult& r) {
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    r.output += text.str();
    std::istringstream lines(r.output);
    std::string key;
    double value;
    std::string line;
    while (std::getline(lines, line)) {
        std::istringstream ls(line);
        if (ls >> key >> value) r.values[key] = value;
    }
}

} // namespace

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

ChildResult run(const std::vector<std::string>& args, const std::string& dir,
                const std::string& log) {
    ChildResult r;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid;
    // Linux hands a child the peak RSS of the process it was spawned from, so the peak comes
    // from GNU time, whose own child starts afresh; the shell changes directory for it.
    std::string command =
        "cd '" + dir + "' && exec /usr/bin/time -f 'maxrss_kb %M' -o '" + log + ".rss'";
    for (const std::string& s : args) command += " '" + s + "'";
    const char* shell[] = {"/bin/sh", "-c", command.c_str(), nullptr};
    double start = now();
    int rc = posix_spawn(&pid, "/bin/sh", &actions, nullptr, const_cast<char**>(shell), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) return r;
    int status = 0;
    struct rusage usage {};
    wait4(pid, &status, 0, &usage);
    r.wall = now() - start;
    {
        std::ifstream rss(log + ".rss");
        std::string word;
        double kb = 0;
        while (rss >> word)
            if (word == "maxrss_kb") rss >> kb;
        r.peakMB = kb / 1024.0;
    }
    r.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    r.cpu = cpuSeconds(usage);
    readOutput(log, r);
    return r;
}

ChildResult runDirect(const std::vector<std::string>& args, const std::string& dir,
                      const std::string& log) {
    ChildResult r;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid;
    double start = now();
    int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        r.output = args[0] + ": cannot start it: " + std::strerror(rc) + "\n";
        return r;
    }
    int status = 0;
    struct rusage usage {};
    wait4(pid, &status, 0, &usage);
    r.wall = now() - start;
    r.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    r.cpu = cpuSeconds(usage);
    r.peakMB = NAN;
    readOutput(log, r);
    return r;
}

double povTime(const std::string& output, const std::string& what) {
    size_t at = output.find(what);
    if (at == std::string::npos) return NAN;
    size_t open = output.find('(', at), close = output.find(" seconds)", at);
    if (open == std::string::npos || close == std::string::npos) return NAN;
    return std::atof(output.substr(open + 1, close - open - 1).c_str());
}

std::string machineDescription() {
    std::ifstream f("/proc/cpuinfo");
    std::string line, name = "unknown processor", family = "?", model = "?", flags;
    unsigned cores = 0;
    auto value = [](const std::string& l) {
        size_t colon = l.find(':');
        return colon == std::string::npos ? std::string()
                                          : l.substr(l.find_first_not_of(" \t", colon + 1));
    };
    while (std::getline(f, line)) {
        if (line.rfind("processor", 0) == 0) ++cores;
        if (cores != 1) continue;
        if (line.rfind("model name", 0) == 0)
            name = value(line);
        else if (line.rfind("cpu family", 0) == 0)
            family = value(line);
        else if (line.rfind("model\t", 0) == 0)
            model = value(line);
        else if (line.rfind("flags", 0) == 0)
            flags = " " + value(line) + " ";
    }
    auto has = [&](const char* flag) {
        return flags.find(" " + std::string(flag) + " ") != std::string::npos;
    };
    return name + " (family " + family + ", model " + model + "), " + std::to_string(cores) +
           " cores, " +
           (has("avx512f") ? "AVX-512"
            : has("avx2")  ? "AVX2 without AVX-512"
                           : "no AVX2");
}

std::optional<uint32_t> wholeNumber(std::string_view tool, std::string_view key,
                                    std::string_view text, uint32_t most) {
    uint32_t value = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value == 0 || value > most) {
        std::cerr << tool << ": --" << key << " takes a whole number from 1 to " << most
                  << ", not '" << text << "'\n";
        return std::nullopt;
    }
    return value;
}

std::string fmt(double v, int digits) {
    if (std::isnan(v)) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

} // namespace rs::bench
