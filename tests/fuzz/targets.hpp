// What the fuzz targets do with one input, shared with the corpus replay test
// (tests/test_fuzz_corpus.cpp) so that every crash found is replayed by a normal ctest.
// The only exceptions allowed out of the loaders are their documented error types.
#pragma once

#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/verify.hpp"

#include <string>
#include <string_view>

namespace heptaplan::fuzz {

// The scene loader: a valid scene or a SceneError, nothing else.
inline bool scene_input(std::string_view text) {
  try {
    parse_scene(text, "fuzz.yaml");
    return true;
  } catch (const SceneError&) {
    return false;
  }
}

// The result reader for `problem`, then verify() of a readable result against it: a
// ResultError or a verification (passed or not), nothing else.
inline bool result_input(std::string_view text, const Problem& problem) {
  Result result;
  try {
    result = from_json(text, problem, "fuzz.json");
  } catch (const ResultError&) {
    return false;
  }
  return verify(problem, result).passed();
}

// The fixed problem the results are read for and verified against: paper case 1 (3 links,
// 5 obstacles).
inline const Problem& result_problem() {
  static const Problem problem = load_scene(HEPTAPLAN_SOURCE_DIR "/examples/paper_case_1.yaml").problem;
  return problem;
}

}  // namespace heptaplan::fuzz
