// heptaplan_scenes: writes benchmark scenes (bench/scene_generator.hpp) as scene files, one per
// scene, DIR/<name>.yaml. Nothing it writes was chosen by whether a planner solves it.
#include "scene_generator.hpp"
#include "scene_yaml.hpp"

#include "heptaplan/io/scene.hpp"
#include "io/atomic_file.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;
using namespace heptaplan;
using namespace heptaplan::bench;

namespace {

// "3-10" or "5".
IntRange parse_range(const std::string& text, const char* what) {
  const std::size_t dash = text.find('-');
  try {
    if (dash == std::string::npos) return {std::stoi(text), std::stoi(text)};
    return {std::stoi(text.substr(0, dash)), std::stoi(text.substr(dash + 1))};
  } catch (const std::exception&) {
    throw CLI::ValidationError(what, "expected N or MIN-MAX, got " + text);
  }
}

// "circle,nonconvex": the kinds of obstacle to draw from.
void set_kinds(const std::string& text, RandomSceneOptions& o) {
  o.circles = o.convex = o.nonconvex = false;
  std::stringstream list(text);
  for (std::string kind; std::getline(list, kind, ',');) {
    if (kind == "circle")
      o.circles = true;
    else if (kind == "convex")
      o.convex = true;
    else if (kind == "nonconvex")
      o.nonconvex = true;
    else
      throw CLI::ValidationError("--kinds", "unknown kind " + kind + " (circle, convex, nonconvex)");
  }
}

// Writes the scene, then reads it back: a file the loader refuses is a bug here, not a scene.
void write(const fs::path& dir, const GeneratedScene& s, std::uint64_t seed) {
  const fs::path file = dir / (s.problem.name + ".yaml");
  write_atomically(file, scene_yaml(s.problem, s.comment, seed));
  load_scene(file);
  std::cout << file.string() << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"heptaplan_scenes: benchmark scenes with no solvability filter"};
  app.require_subcommand(1);
  std::string out = "scenes";
  app.add_option("-o,--out", out, "output folder (created)");

  RandomSceneOptions random;
  int count = 10, first = 0;
  std::string links_text = "3-10", obstacles_text = "3-8", kinds = "circle,convex,nonconvex";
  CLI::App* r = app.add_subcommand("random", "random arms among random obstacles");
  r->add_option("--seed", random.seed, "stream of scenes")->capture_default_str();
  r->add_option("--count", count, "scenes to write")->check(CLI::PositiveNumber)->capture_default_str();
  r->add_option("--first", first, "index of the first scene of the stream")->check(CLI::NonNegativeNumber);
  r->add_option("--links", links_text, "links per scene, N or MIN-MAX")->capture_default_str();
  r->add_option("--obstacles", obstacles_text, "obstacles per scene, N or MIN-MAX")->capture_default_str();
  r->add_option("--kinds", kinds, "obstacle kinds drawn from: circle, convex, nonconvex")->capture_default_str();
  r->add_option("--gravity-share", random.gravity_share, "share of scenes in a vertical plane")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  r->add_flag("--straight-collides", random.straight_collides,
              "draw again every scene whose straight quintic is not proven colliding (issue 11's choice)");

  std::vector<int> arms = {10};
  std::uint64_t seed = 1;
  CLI::App* corridor = app.add_subcommand("corridor", "OMPL's PlanarManipulator 'corridor' problem");
  CLI::App* constricted = app.add_subcommand("constricted", "OMPL's PlanarManipulator 'constricted' problem");
  for (CLI::App* c : {corridor, constricted}) {
    c->add_option("--links", arms, "links of the arm (one scene per value)")->capture_default_str();
    c->add_option("--seed", seed, "seed of the goal's inverse kinematics")->capture_default_str();
  }
  std::vector<int> free_links = {1, 2, 5, 10, 20, 50, 100};
  CLI::App* free = app.add_subcommand("free", "free space, every joint from 0.5 to 1.0 rad");
  free->add_option("--links", free_links, "links of the arm (one scene per value)")->capture_default_str();
  std::vector<int> circles = {10, 100, 1000, 10000};
  bool in_reach = false;
  CLI::App* many = app.add_subcommand("circles", "paper case 1's robot among many circles");
  many->add_option("--count", circles, "circles (one scene per value)")->capture_default_str();
  many->add_flag("--in-reach", in_reach, "below the base in reach (default: 4.5-5.5 m away)");
  many->add_option("--seed", seed, "seed of the circles")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    fs::create_directories(out);
    if (r->parsed()) {
      random.links = parse_range(links_text, "--links");
      random.obstacles = parse_range(obstacles_text, "--obstacles");
      set_kinds(kinds, random);
      for (int i = first; i < first + count; ++i) write(out, random_scene(random, i), 1);
    }
    for (int n : arms) {
      if (corridor->parsed()) write(out, corridor_scene(n, seed), 1);
      if (constricted->parsed()) write(out, constricted_scene(n, seed), 1);
    }
    if (free->parsed())
      for (int n : free_links) write(out, free_space_scene(n), 1);
    if (many->parsed())
      for (int n : circles) write(out, many_circles_scene(n, in_reach, seed), 1);
  } catch (const std::exception& e) {
    std::cerr << "heptaplan_scenes: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
