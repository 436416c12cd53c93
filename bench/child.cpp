#include "child.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>

extern char** environ;

namespace rs::bench {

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
    // posix_spawn has no working-directory action in glibc 2.36; the child changes directory
    // through `sh -c 'cd dir && exec ...'`. Linux hands a child the peak RSS of the process it
    // was spawned from, so the peak comes from GNU time, whose own child starts afresh.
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
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    r.output = text.str();
    std::istringstream lines(r.output);
    std::string key;
    double value;
    std::string line;
    while (std::getline(lines, line)) {
        std::istringstream ls(line);
        if (ls >> key >> value) r.values[key] = value;
    }
    return r;
}

double povTime(const std::string& output, const std::string& what) {
    size_t at = output.find(what);
    if (at == std::string::npos) return NAN;
    size_t open = output.find('(', at), close = output.find(" seconds)", at);
    if (open == std::string::npos || close == std::string::npos) return NAN;
    return std::atof(output.substr(open + 1, close - open - 1).c_str());
}

std::string fmt(double v, int digits) {
    if (std::isnan(v)) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

} // namespace rs::bench
