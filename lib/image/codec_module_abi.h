// image: the C interface between rs_image and the OpenImageIO codec module (rs_codec_oiio.so,
// built from oiio_module.cpp), the shared library that holds every use of OpenImageIO so that
// only a process that reads or writes such a format loads it. Plain C types only: no exception,
// allocator or standard-library layout crosses it, and the host owns every byte a call returns.
#pragma once

#include <stddef.h>
#include <stdint.h>

// Raised whenever a structure or a function's meaning below changes; the host refuses a module
// built for another number.
#define RS_CODEC_MODULE_ABI 1u
// The one symbol a module exports: a function returning its RsCodecModule.
#define RS_CODEC_MODULE_ENTRY "rs_codec_module"

extern "C" {

// Where a module puts what a call produces.
struct RsCodecSink {
    void* host;
    // Storage for a decoded picture of width x height pixels of 3 (RGB) or 4 (RGBA, straight
    // alpha) bytes, rows top first; null when the host refuses the size.
    uint8_t* (*picture)(void* host, uint32_t width, uint32_t height, uint32_t channels);
    // Storage for an encoded file of `size` bytes; null when the host cannot hold it.
    uint8_t* (*file)(void* host, size_t size);
    // A failure: one line naming the picture, and RayStorm's error number (0 for none).
    void (*fail)(void* host, const char* message, int code);
};

struct RsCodecModule {
    uint32_t abi; // RS_CODEC_MODULE_ABI of the module's build
    // `formatHint` is an OpenImageIO format name ("jpeg", ...) or empty to choose by the
    // extension of `name`, then by probing the bytes. `name` labels messages and is never
    // opened. Returns 1 after sink->picture was filled, 0 after sink->fail.
    int (*decode)(const uint8_t* bytes, size_t size, const char* name, const char* formatHint,
                  const RsCodecSink* sink);
    // Encodes RGB(A) pixels (rows top first) as `format` ("jpeg": quality 75, alpha dropped).
    // Returns 1 after sink->file was filled, 0 after sink->fail.
    int (*encode)(const uint8_t* pixels, uint32_t width, uint32_t height, uint32_t channels,
                  const char* format, const char* name, const RsCodecSink* sink);
    // 1 when OpenImageIO has a reader for the extension of `name`.
    int (*knowsExtension)(const char* name);
};

typedef const RsCodecModule* (*RsCodecModuleEntry)(void);

} // extern "C"
