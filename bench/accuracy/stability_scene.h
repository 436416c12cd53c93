// bench: the scene of the stability test and chart (tests/render/stability_test.cpp,
// docs/accuracy.md): a mirror sphere, a glass sphere, a floor and one shadowing light, with every
// position moved and every length scaled, written as a plain script.
#pragma once

#include <cstdio>
#include <string>

namespace rs::bench {

// The scene with every position p at offset + scale·p and every length scaled. With
// `quantizeAt`, the scene stays at the origin but its positions move as rounding them to float
// at that offset and scale would move them.
inline std::string placedScene(double offset, double scale, double quantizeAt = 0,
                               double qscale = 1) {
    auto q = [&](double v) {
        if (quantizeAt == 0) return offset + scale * v;
        float f = static_cast<float>(quantizeAt + qscale * v);
        return (double(f) - quantizeAt) / qscale;
    };
    auto point = [&](double x, double y, double z) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "<%.17g,%.17g,%.17g>", q(x), q(y), q(z));
        return std::string(buf);
    };
    auto length = [&](double v) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", scale * v);
        return std::string(buf);
    };
    return "SETSCREEN 160 120\nSETCAMERA " + point(-6, 2.5, -7) + " " + point(0, 0.8, 0) +
           " <0,1,0> 50 38.5\nSETWORLD [40,60,140] [30,30,30]\nPOINTLIGHT " + point(-30, 50, -20) +
           " [255,255,255] SHADOW\n"
           "NEWSURFACE floor\nDIFFUSE [180,40,30]\nSPECULAR [0,0,0]\n"
           "NEWSURFACE mirror\nDIFFUSE [20,20,20]\nREFLECT [230,230,230]\nSPECULAR "
           "[255,255,255]\nREFEXP 80\n"
           "NEWSURFACE glass\nDIFFUSE [0,0,0]\nTRANSPAR [230,240,230]\nREFRINDEX 1.5\n"
           "SPECULAR [255,255,255]\nREFEXP 60\n"
           "PLANE floor " +
           point(0, 0, 0) + " <0,1,0>\nSPHERE mirror " + point(0, 1.2, 0) + " " + length(1.2) +
           "\nSPHERE glass " + point(-2.2, 0.7, -1.6) + " " + length(0.7) + "\nSTARTRENDER\n";
}

} // namespace rs::bench
