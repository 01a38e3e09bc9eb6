#pragma once
// A fast reader for the PNGs write_png makes (8-bit grey, RGB or RGBA, not interlaced; any row
// filter), by libdeflate; and the frame time stored in a PNG's text chunk (kPngTimeKey). For
// `gimbal diff`, which reads two PNGs per frame pair. Other PNGs go to read_png (stb).
#include <filesystem>
#include <optional>

#include "render/image.h"

namespace gimbal::render {

// Reads `file` into `out` (with out.time from its text chunk) and returns true; false, with `out`
// untouched, when the file is not a PNG this reader handles. RenderError naming the file when it
// cannot be read or its data is corrupt.
bool read_png_fast(const std::filesystem::path& file, Image& out);

// read_png_fast, else read_png with the time chunk looked up separately.
Image read_png_with_time(const std::filesystem::path& file);

}  // namespace gimbal::render
