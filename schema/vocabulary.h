// schema: the scene's vocabulary, each attribute described once: its member name (the same as
// its field in scene.fbs), its script keyword where a command sets it, its default and its
// limit. Every stage expands these lists instead of naming the attributes itself: the scene
// model and the importers hold SurfaceAttributes, the builder makes the attribute commands from
// them, the writer writes and the file's checks check them field by field, the renderer unpacks
// them. Adding an attribute is a field in scene.fbs, a line here, and the code that uses it.
// tests/sceneio/vocabulary_test.cpp checks scene.fbs's defaults against these.
#pragma once

#include <glm/vec3.hpp>

// Colour attributes of a surface, internal floats (1.0 = byte 255), set by `KEYWORD [r,g,b]`:
// X(member, KEYWORD, default of each channel).
#define RS_SURFACE_COLOURS(X)                                                                      \
    X(ambient, AMBIENT, 1.0f)                                                                      \
    X(diffuse, DIFFUSE, 1.0f)                                                                      \
    X(specular, SPECULAR, 1.0f)                                                                    \
    X(difftrans, DIFFTRANS, 0.0f)                                                                  \
    X(spectrans, SPECTRANS, 1.0f)                                                                  \
    X(reflect, REFLECT, 0.0f)                                                                      \
    X(transpar, TRANSPAR, 0.0f)

// Number attributes of a surface, set by `KEYWORD value`: X(member, KEYWORD, default, lowest,
// whether the lowest itself is allowed). A value below the limit is an error in the script and
// makes a scene file invalid.
#define RS_SURFACE_NUMBERS(X)                                                                      \
    X(refexp, REFEXP, 12.0f, 0.0f, true)                                                           \
    X(transexp, TRANSEXP, 12.0f, 0.0f, true)                                                       \
    X(transluc, TRANSLUC, 0.0f, 0.0f, true)                                                        \
    X(refrindex, REFRINDEX, 1.0f, 0.0f, false)                                                     \
    X(foglen, FOGLEN, 0.0f, 0.0f, true)

// Switches of a surface, set by NEWSURFACE's keywords: X(member, KEYWORD, default).
#define RS_SURFACE_SWITCHES(X) X(bright, BRIGHT, false)

namespace rs::vocabulary {

// What a surface is made of, as the script and object files give it and the renderer shades
// with (textures and brushes then change it per hit).
struct SurfaceAttributes {
#define RS_VOCABULARY_COLOUR(member, keyword, value) glm::vec3 member{value};
    RS_SURFACE_COLOURS(RS_VOCABULARY_COLOUR)
#undef RS_VOCABULARY_COLOUR
#define RS_VOCABULARY_NUMBER(member, keyword, value, lowest, inclusive) float member = value;
    RS_SURFACE_NUMBERS(RS_VOCABULARY_NUMBER)
#undef RS_VOCABULARY_NUMBER
#define RS_VOCABULARY_SWITCH(member, keyword, value) bool member = value;
    RS_SURFACE_SWITCHES(RS_VOCABULARY_SWITCH)
#undef RS_VOCABULARY_SWITCH

    bool operator==(const SurfaceAttributes&) const = default;
};

// Whether a number attribute's value is within its limit (NaN never is).
inline bool withinLimit(float value, float lowest, bool inclusive) {
    return inclusive ? value >= lowest : value > lowest;
}

} // namespace rs::vocabulary
