// base: RayStorm's error numbers (renderer 1..41, script front end 100..127) and their texts,
// as GETERRORSTR returns them and as rsc prints them in `error[NNN]`.
#pragma once

#include <optional>
#include <string_view>

namespace rs {

namespace err {
// Renderer numbers.
inline constexpr int kNoMemory = 1;
inline constexpr int kTriangle = 4;
inline constexpr int kViewUp = 5;
inline constexpr int kTextureOpen = 8;
inline constexpr int kBrushOpen = 9;
inline constexpr int kTextureInit = 10;
inline constexpr int kPictureOpen = 11;
inline constexpr int kPictureRead = 12;
inline constexpr int kPictureFormat = 15;
inline constexpr int kObjectOpen = 17;
inline constexpr int kObjectRead = 18;
inline constexpr int kObjectFormat = 21;
inline constexpr int kActorUndefined = 23;
inline constexpr int kSurfaceUndefined = 24;
inline constexpr int kOctreeDepth = 25;
inline constexpr int kAntialias = 26;
inline constexpr int kTimeInterval = 27;
inline constexpr int kNoPicture = 28;
inline constexpr int kDistrib = 29;
inline constexpr int kErrorNumber = 30;
inline constexpr int kSorPoints = 33;
inline constexpr int kSorPoint = 34;
// Script front end numbers.
inline constexpr int kScreenResolution = 100;
inline constexpr int kBrushType = 103;
inline constexpr int kBrushWrap = 104;
inline constexpr int kInterpolation = 106;
inline constexpr int kVector = 113;
inline constexpr int kColor = 114;
inline constexpr int kRegion = 115;
inline constexpr int kNoLight = 116;
inline constexpr int kFlareType = 117;
inline constexpr int kFlareFunction = 118;
inline constexpr int kCsgOperands = 119;
inline constexpr int kCsgOperator = 120;
inline constexpr int kHyperTexture = 121;
inline constexpr int kVector2 = 122;
// The PC script language's numbers; we use them for every script.
inline constexpr int kIncludeNesting = 124;
inline constexpr int kSyntax = 125;
inline constexpr int kFileOpen = 126;
inline constexpr int kUnknownCommand = 127;
} // namespace err

// The message for a RayStorm error number, or nothing for a number RayStorm never had.
std::optional<std::string_view> errorText(int code);

} // namespace rs
