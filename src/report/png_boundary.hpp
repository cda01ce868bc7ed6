// The boundary between heptaplan::report and heptaplan_png, the module that draws a figure as a
// PNG through cairo (png.cpp).
//
// cairo brings fontconfig, freetype, pixman, libpng and the X libraries: some 16 shared objects
// that every process would map and relocate (4 of the 9 ms of `heptaplan --help` on the
// development VM, docs/benchmarks.md), although only `report --png` draws a PNG. So cairo lives
// in a module the report library loads with dlopen on the first PNG (png_module.cpp). The module
// links cairo alone; the figure crosses as the C++ type it is, which is sound because both sides
// are compiled from figure.hpp by the same build: the loader takes a module whose entry has the
// core's build id, this interface's version and the same type sizes only.
#pragma once

#include "report/figure.hpp"

#include <array>
#include <cstddef>
#include <string>

namespace heptaplan::png_boundary {

// Draws `figure` at `scale` device pixels per figure pixel into `png`; false with the reason in
// `error` when cairo fails.
using Draw = bool (*)(const Figure& figure, double scale, std::string& png, std::string& error);

// Bumped whenever anything in this header or in figure.hpp's types changes meaning.
inline constexpr int kVersion = 1;

// The layout both sides must agree on: the sizes of the types that cross.
using Layout = std::array<std::size_t, 6>;
inline constexpr Layout layout() {
  return {sizeof(Figure), sizeof(Group), sizeof(Mark), sizeof(PathMark), sizeof(TextMark), sizeof(std::string)};
}

struct Entry {
  int version;        // kVersion
  const char* build;  // HEPTAPLAN_BUILD_ID of the module's build
  Layout layout;
  Draw draw;
};

}  // namespace heptaplan::png_boundary

// The module's one exported symbol.
extern "C" const heptaplan::png_boundary::Entry* heptaplan_png_entry();
