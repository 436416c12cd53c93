// scene: the scene builder, RayStorm's side of the command port. It executes the command
// stream of a script, one command at a time, into the scene model, and validates every
// argument on the way; a STARTRENDER snapshots the scene as it stands into a render job.
#pragma once

#include "base/diagnostics.h"
#include "scene/model.h"
#include "script/command.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rs::scene {

struct BuilderOptions {
    // Files the script names are looked for relative to this directory too (search.h).
    std::string scriptDirectory = ".";
};

class SceneBuilder : public CommandHost {
  public:
    explicit SceneBuilder(DiagnosticEngine& diags, BuilderOptions options = {});

    Reply send(const Command& command) override;

    // The compiled program: every scene snapshot and every job, in script order.
    Program finish();

    // The names of the commands the builder knows, for documentation and tests.
    static std::vector<std::string> commandNames();

  private:
    struct Handler;
    friend struct CommandTable;
    class Context;

    void resetAll();
    uint32_t snapshot();
    void noteDependency(const std::string& path);

    DiagnosticEngine& diags_;
    BuilderOptions options_;
    Program program_;
    std::map<std::string, uint32_t> picturesByPath_; // pictures already read

    Scene scene_;
    bool sceneChanged_ = true;
    std::optional<uint32_t> lastSnapshot_;
    std::map<std::string, uint32_t> surfaceNames_; // case-sensitive, newest definition wins
    std::optional<uint32_t> currentSurface_;
    std::map<std::string, uint32_t> actorNames_; // likewise
    std::optional<uint32_t> currentActor_;

    Job settings_; // camera, world, resolution, antialias, distrib of the next render
    uint32_t octreeDepth_ = 3;
    bool octreeDepthGiven_ = false; // DEPTH was given; it persists like DEPTH itself
    uint32_t minObjects_ = 3;
    float hyperstep_ = 0.1f;
    std::vector<std::string> brushPath_, texturePath_, objectPath_;

    std::optional<size_t> lastJob_; // the picture SAVEPIC saves
    bool quit_ = false;
};

} // namespace rs::scene
