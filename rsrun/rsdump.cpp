// rsdump: prints everything a compiled scene file holds.
#include "sceneio/dump.h"
#include "sceneio/octree_stats.h"
#include "sceneio/scene_file.h"

#include <CLI/CLI.hpp>
#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"rsdump: print every field of a RayStorm scene file (.rsb) in a stable text form"};
    app.set_version_flag("--version", std::string("rsdump ") + RS_VERSION_STRING);
    std::string input;
    bool json = false, octree = false;
    app.add_option("scene", input, "The scene file to print")->required();
    app.add_flag("--json", json, "Print JSON instead of the text form");
    app.add_flag("--octree", octree,
                 "Print only each group's octree statistics: depth, cells, leaves, references per "
                 "object, bytes per triangle");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return e.get_exit_code() == 0 ? code : 2;
    }
    auto file = rs::sceneio::SceneFile::open(input);
    if (!file) {
        std::cerr << "rsdump: error: " << file.error().message << '\n';
        return 1;
    }
    if (octree) {
        rs::sceneio::printOctreeStats(file->root(), std::cout);
        return 0;
    }
    rs::sceneio::dump(file->bytes(),
                      json ? rs::sceneio::DumpFormat::Json : rs::sceneio::DumpFormat::Text,
                      std::cout);
    return 0;
}
