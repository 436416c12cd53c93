#include "base/error_codes.h"

#include <array>
#include <utility>

namespace rs {

namespace {
// Texts are ours; the numbers and their meanings are RayStorm's (docs/errors.md).
constexpr std::array<std::pair<int, std::string_view>, 68> kTexts{{
    {1, "Not enough memory"},
    {2, "Limitations of demo version reached"},
    {3, "Wrong screen resolution"},
    {4, "Error in triangle definition"},
    {5, "View and up directions are identical"},
    {6, "Not enough memory for screen buffer"},
    {7, "Backdrop picture has the wrong size"},
    {8, "Can't open Imagine texture file"},
    {9, "Can't open brush file"},
    {10, "Error initializing Imagine texture"},
    {11, "Can't open picture"},
    {12, "Error reading picture"},
    {13, "Can't open picture type file"},
    {14, "Error reading picture type file"},
    {15, "Unknown picture format"},
    {16, "Error invoking picture handler"},
    {17, "Can't open object"},
    {18, "Error reading object"},
    {19, "Can't open object type file"},
    {20, "Error reading object type file"},
    {21, "Unknown object format"},
    {22, "Error invoking object handler"},
    {23, "Actor not defined"},
    {24, "Surface not defined"},
    {25, "Depth of octree too big (max. 10)"},
    {26, "Antialiasing value too big (max. 8)"},
    {27, "Invalid time interval"},
    {28, "No picture rendered"},
    {29, "Distribution value too big (max. 8)"},
    {30, "Wrong error number"},
    {31, "Unknown parameter"},
    {32, "Unknown statistic type"},
    {33, "Need at least 4 points for SOR"},
    {34, "Incorrect point in SOR"},
    {35, "CSG needs at least 2 objects"},
    {36, "Invalid object type for CSG"},
    {37, "Need a V2 object handler"},
    {38, "Need a V2 picture handler"},
    {39, "Invalid keyfile"},
    {41, "External error"},
    {100, "Wrong screen resolution"},
    {101, "Not enough memory"},
    {102, "Limitations of demo version reached"},
    {103, "Unknown brush mapping type"},
    {104, "Unknown brush wrapping method"},
    {105, "Invalid time interval"},
    {106, "Unknown interpolation method"},
    {107, "No picture rendered"},
    {108, "Can't open screen"},
    {109, "Can't open raystorm.library"},
    {110, "Can't open intuition.library"},
    {111, "Can't open window"},
    {112, "Can't open muimaster.library"},
    {113, "Invalid vector definition"},
    {114, "Invalid color definition"},
    {115, "Invalid region definition"},
    {116, "No light defined"},
    {117, "Unknown flare type"},
    {118, "Unknown flare function"},
    {119, "Only one object for a CSG object"},
    {120, "Unknown CSG operator"},
    {121, "Unknown hyper texture type"},
    {122, "Invalid 2d-vector definition"},
    {123, "Failed to initialize raystorm.library"},
    {124, "Maximum include nesting reached"},
    {125, "Syntax error"},
    {126, "Can't open file"},
    {127, "Unknown command"},
}};
} // namespace

std::optional<std::string_view> errorText(int code) {
    for (const auto& [n, text] : kTexts)
        if (n == code) return text;
    return std::nullopt;
}

} // namespace rs
