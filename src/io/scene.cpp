// Scene files (YAML, or JSON, which is YAML): parsing, defaults and validation. Every problem is
// reported as "FILE:LINE: KEY: problem" so that a user can go straight to the offending line.
#include "heptaplan/io/scene.hpp"

#include "heptaplan/geometry.hpp"
#include "heptaplan/kinematics.hpp"
#include "heptaplan/world.hpp"
#include "io/number_text.hpp"
#include "io/option_keys.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>

namespace heptaplan {
namespace {

using Keys = std::initializer_list<std::string_view>;

using option_keys::kMaxLinks;
using option_keys::kMaxVertices;

std::string show(double v) { return shortest_text(v); }

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string unknown_key(std::string_view name, const std::vector<std::string_view>& known) {
  std::string_view nearest;
  std::size_t best = std::numeric_limits<std::size_t>::max();
  std::string all;
  for (std::string_view k : known) {
    const std::size_t d = edit_distance(name, k);
    if (d < best) best = d, nearest = k;
    all += (all.empty() ? "" : ", ") + std::string(k);
  }
  if (best <= std::max<std::size_t>(2, name.size() / 3))
    return "unknown key (did you mean '" + std::string(nearest) + "'?)";
  return "unknown key (expected one of: " + all + ")";
}

bool is_boolean_word(const std::string& s) {
  static const std::array<std::string_view, 12> words = {"true", "false", "True", "False", "TRUE", "FALSE",
                                                         "yes",  "no",    "on",   "off",   "Yes",  "No"};
  return std::find(words.begin(), words.end(), s) != words.end();
}

// A node with its place in the file: its dotted key path and the line of its key (or list
// item; a value's own mark may lie on a later line), so every accessor can fail precisely.
class Reader {
 public:
  Reader(YAML::Node node, std::string path, YAML::Mark mark, const std::string& source)
      : node_(std::move(node)), path_(std::move(path)), mark_(mark), source_(&source) {}

  [[noreturn]] void fail(const std::string& problem) const {
    std::string where = *source_;
    if (mark_.line >= 0) where += ":" + std::to_string(mark_.line + 1);
    throw SceneError(where + ": " + (path_.empty() ? "scene" : path_) + ": " + problem);
  }

  // --- maps

  // Requires a map whose keys are all known and each given once. yaml-cpp keeps duplicate
  // keys (lookups see the first), so they are caught here rather than silently ignored.
  void keys(Keys known) const { keys(std::vector<std::string_view>(known)); }
  void keys(const std::vector<std::string_view>& known) const {
    if (!node_.IsMap()) fail("expected a map, got " + describe());
    std::vector<std::pair<std::string, int>> seen;
    for (const auto& kv : node_) {
      if (!kv.first.IsScalar()) at(kv.first, path_).fail("a key must be a plain name");
      const std::string& name = kv.first.Scalar();
      const Reader entry = at(kv.first, child(name));
      if (std::find(known.begin(), known.end(), name) == known.end()) entry.fail(unknown_key(name, known));
      for (const auto& [other, line] : seen)
        if (other == name) entry.fail("duplicate key (first given on line " + std::to_string(line) + ")");
      seen.emplace_back(name, kv.first.Mark().line + 1);
    }
  }

  std::optional<Reader> find(std::string_view key) const {
    if (!node_.IsMap()) fail("expected a map, got " + describe());
    for (const auto& kv : node_)
      if (kv.first.IsScalar() && kv.first.Scalar() == key)
        return Reader(kv.second, child(key), kv.first.Mark(), *source_);
    return std::nullopt;
  }

  Reader get(std::string_view key) const {
    if (auto found = find(key)) return *found;
    Reader(node_, child(key), mark_, *source_).fail("missing (required)");
  }

  // --- lists

  std::vector<Reader> items(const std::string& expected = "a list") const {
    if (!node_.IsSequence()) fail("expected " + expected + ", got " + describe());
    std::vector<Reader> out;
    for (std::size_t i = 0; i < node_.size(); ++i) {
      const YAML::Node item = node_[i];
      const YAML::Mark mark = item.Mark().line >= 0 ? item.Mark() : mark_;
      out.emplace_back(item, path_ + "[" + std::to_string(i) + "]", mark, *source_);
    }
    return out;
  }

  Vec2 point() const {
    const auto xy = items("a point [x, y]");
    if (xy.size() != 2) fail("expected a point [x, y], got " + std::to_string(xy.size()) + " values");
    return {xy[0].number(), xy[1].number()};
  }

  // [lo, hi] with lo < hi.
  std::pair<double, double> range() const {
    const auto ends = items("a range [lo, hi]");
    if (ends.size() != 2) fail("expected a range [lo, hi], got " + std::to_string(ends.size()) + " values");
    const double lo = ends[0].number(), hi = ends[1].number();
    if (!(lo < hi)) fail("the lower end must be below the upper end, got [" + show(lo) + ", " + show(hi) + "]");
    return {lo, hi};
  }

  // --- scalars

  // The scalar's own text, parsed by us so that "1.0abc", "true" or "" are refused rather than
  // half-read, and quoted text ("3") counts as a string, as it would in JSON.
  double number() const {
    const std::string& text = scalar("a number");
    if (node_.Tag() == "!") fail("expected a number, got " + describe());
    std::string_view s = text;
    if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);  // from_chars takes no '+'
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    const bool whole = !s.empty() && end == s.data() + s.size();
    if (whole && ec == std::errc::result_out_of_range) fail("number out of range: " + text);
    const bool yaml_special = s == ".nan" || s == ".NaN" || s == ".NAN" || s == ".inf" || s == ".Inf" || s == ".INF" ||
                              s == "-.inf" || s == "-.Inf" || s == "-.INF";
    if ((whole && ec == std::errc() && !std::isfinite(v)) || yaml_special) fail("must be a finite number, got " + text);
    if (!whole || ec != std::errc()) fail("expected a number, got " + describe());
    return v;
  }

  double positive() const {
    return checked(
        number(), [](double v) { return v > 0; }, "must be positive");
  }
  double non_negative() const {
    return checked(
        number(), [](double v) { return v >= 0; }, "must be >= 0");
  }
  double fraction() const {
    return checked(
        number(), [](double v) { return v >= 0 && v <= 1; }, "must be in [0, 1]");
  }

  // A whole number in [lo, hi] (written in any notation, so 1e2 is 100 but 2.5 is refused).
  int integer(int lo, int hi = std::numeric_limits<int>::max()) const {
    const double v = number();
    if (v != std::floor(v)) fail("expected an integer, got " + node_.Scalar());
    if (v < lo) fail("must be an integer >= " + std::to_string(lo) + ", got " + node_.Scalar());
    if (v > hi) fail("too large: " + node_.Scalar() + " (at most " + std::to_string(hi) + ")");
    return static_cast<int>(v);
  }

  std::uint64_t seed() const {
    const double v = number();
    const std::string& text = node_.Scalar();
    std::uint64_t exact = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), exact);
    if (ec == std::errc() && end == text.data() + text.size()) return exact;  // beyond 2^53 too
    if (v < 0 || v != std::floor(v) || v >= 0x1p64) fail("must be a non-negative integer, got " + text);
    return static_cast<std::uint64_t>(v);
  }

  std::string text() const { return scalar("text"); }

  std::string choice(Keys allowed) const { return choice(std::vector<std::string_view>(allowed)); }
  std::string choice(const std::vector<std::string_view>& allowed) const {
    const std::string& s = scalar("one of " + list(allowed));
    if (std::find(allowed.begin(), allowed.end(), s) == allowed.end())
      fail("must be one of " + list(allowed) + ", got '" + s + "'");
    return s;
  }

 private:
  Reader at(const YAML::Node& key, std::string path) const {
    return Reader(key, std::move(path), key.Mark(), *source_);
  }
  std::string child(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  static std::string list(const std::vector<std::string_view>& words) {
    std::string out;
    for (std::string_view w : words) out += (out.empty() ? "" : " | ") + std::string(w);
    return out;
  }

  const std::string& scalar(const std::string& expected) const {
    if (!node_.IsScalar()) fail("expected " + expected + ", got " + describe());
    return node_.Scalar();
  }

  template <class Ok>
  double checked(double v, Ok ok, const char* rule) const {
    if (!ok(v)) fail(std::string(rule) + ", got " + node_.Scalar());
    return v;
  }

  std::string describe() const {
    if (node_.IsMap()) return "a map";
    if (node_.IsSequence()) return "a list";
    if (!node_.IsScalar()) return "nothing";
    const std::string& s = node_.Scalar();
    if (node_.Tag() == "!") return "the string \"" + s + "\"";
    if (is_boolean_word(s)) return "the boolean " + s;
    return "'" + s + "'";
  }

  YAML::Node node_;
  std::string path_;  // "" for the document itself
  YAML::Mark mark_;
  const std::string* source_;
};

Link read_link(const Reader& r) {
  r.keys({"length", "mass", "max_velocity", "max_acceleration", "max_jerk", "max_torque", "com", "inertia",
          "joint_limits", "radius"});
  Link link;
  link.length = r.get("length").positive();
  link.mass = r.get("mass").positive();
  link.max_velocity = r.get("max_velocity").positive();
  link.max_acceleration = r.get("max_acceleration").positive();
  link.max_jerk = r.get("max_jerk").positive();
  link.max_torque = r.get("max_torque").positive();
  if (auto v = r.find("com")) link.com = v->fraction();
  link.inertia = link.mass * link.length * link.length / 12.0;  // a uniform rod
  if (auto v = r.find("inertia")) link.inertia = v->non_negative();
  if (auto v = r.find("joint_limits")) std::tie(link.joint_min, link.joint_max) = v->range();
  if (auto v = r.find("radius")) link.radius = v->non_negative();
  return link;
}

Robot read_robot(const Reader& r) {
  r.keys({"base", "gravity", "links"});
  Robot robot;
  if (auto v = r.find("base")) robot.base = v->point();
  if (auto v = r.find("gravity")) robot.gravity = v->point();
  const Reader links = r.get("links");
  for (const Reader& link : links.items("a list of links")) robot.links.push_back(read_link(link));
  if (robot.links.empty()) links.fail("needs at least one link");
  if (robot.links.size() > kMaxLinks) links.fail("more than " + std::to_string(kMaxLinks) + " links");
  return robot;
}

Polygon read_polygon(const Reader& r) {
  Polygon polygon;
  const auto vertices = r.items("a list of points [x, y]");
  if (vertices.size() > kMaxVertices) r.fail("more than " + std::to_string(kMaxVertices) + " vertices");
  for (const Reader& vertex : vertices) polygon.vertices.push_back(vertex.point());
  if (auto defect = polygon_defect(polygon)) r.fail("not a simple polygon: " + *defect);
  return polygon;
}

Circle read_circle(const Reader& r) {
  r.keys({"center", "radius"});
  return Circle{r.get("center").point(), r.get("radius").positive()};
}

World read_world(const Reader& r) {
  World world;
  std::vector<int> circles;  // the circles' places in the list
  int place = 0;
  for (const Reader& obstacle : r.items("a list of obstacles")) {
    obstacle.keys({"polygon", "circle"});
    const auto polygon = obstacle.find("polygon");
    const auto circle = obstacle.find("circle");
    if (polygon && circle) circle->fail("an obstacle is a polygon or a circle, not both");
    if (polygon)
      world.polygons.push_back(read_polygon(*polygon)), world.order.push_back(place);
    else if (circle)
      world.circles.push_back(read_circle(*circle)), circles.push_back(place);
    else
      obstacle.fail("expected a polygon or a circle");
    ++place;
  }
  world.order.insert(world.order.end(), circles.begin(), circles.end());
  return world;
}

std::vector<double> read_joints(const Reader& r, const Robot& robot) {
  const auto items = r.items("a list of joint angles");
  if (static_cast<int>(items.size()) != robot.dof())
    r.fail("expected " + std::to_string(robot.dof()) + " joint angles (one per link), got " +
           std::to_string(items.size()));
  std::vector<double> theta;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const double v = items[k].number();
    const Link& link = robot.links[k];
    if (v < link.joint_min || v > link.joint_max)
      items[k].fail(show(v) + " is outside the joint limits [" + show(link.joint_min) + ", " + show(link.joint_max) +
                    "]");
    theta.push_back(v);
  }
  return theta;
}

std::vector<double> read_pose(const Reader& r, const Robot& robot) {
  const Reader position = r.get("position");
  if (robot.dof() != 3)
    position.fail("a pose needs exactly 3 links, this robot has " + std::to_string(robot.dof()) +
                  "; give joints instead");
  Pose pose;
  pose.position = position.point();
  pose.orientation = r.get("orientation").number();
  pose.elbow = r.get("elbow").choice({"up", "down"}) == "up" ? Elbow::up : Elbow::down;
  if (auto theta = inverse_kinematics(robot, pose)) return {theta->begin(), theta->end()};
  // Tell "too far" from "reachable, but not within these joint limits": any interval of
  // width 2 pi admits every angle, so this retry fails only for an unreachable pose.
  Robot unlimited = robot;
  for (Link& link : unlimited.links) link.joint_min = -std::numbers::pi, link.joint_max = std::numbers::pi;
  if (!inverse_kinematics(unlimited, pose)) r.fail("pose is out of reach");
  r.fail("pose is reachable only with joint angles outside the joint limits");
}

std::vector<double> read_configuration(const Reader& r, const Robot& robot, const World& world) {
  r.keys({"joints", "position", "orientation", "elbow"});
  const auto joints = r.find("joints");
  bool pose = false;
  for (std::string_view key : {"position", "orientation", "elbow"}) {
    const auto pose_key = r.find(key);
    if (pose_key && joints) pose_key->fail("give joints or a pose, not both");
    pose = pose || pose_key;
  }
  if (!joints && !pose) r.fail("expected joints: [...], or a pose: position, orientation, elbow");
  std::vector<double> theta = joints ? read_joints(*joints, robot) : read_pose(r, robot);
  if (!world.empty() && arm_collides(robot, world, theta))
    r.fail("the arm collides with an obstacle in this configuration");
  return theta;
}

// One planner key into its field, checked against its rule (option_keys.hpp).
struct PlannerKeyReader {
  const Reader& section;
  Options& options;

  template <class Field, class Rule>
  void operator()(std::string_view name, Field& field, Rule rule) const {
    if (auto v = section.find(name)) read(*v, field, rule);
  }

 private:
  void read(const Reader& v, std::uint64_t& x, option_keys::Seed) const { x = v.seed(); }
  void read(const Reader& v, int& x, option_keys::Whole w) const { x = v.integer(w.min, w.max); }
  void read(const Reader& v, long& x, option_keys::Whole w) const { x = v.integer(w.min, w.max); }
  void read(const Reader& v, double& x, option_keys::Fraction) const { x = v.fraction(); }
  void read(const Reader& v, double& x, option_keys::Positive) const { x = v.positive(); }
  void read(const Reader& v, double& x, option_keys::NonNegative) const { x = v.non_negative(); }
  void read(const Reader& v, Range& x, option_keys::AnyRange) const { std::tie(x.min, x.max) = v.range(); }
  void read(const Reader& v, Range& x, option_keys::RangeFromZero) const {
    std::tie(x.min, x.max) = v.range();
    if (x.min < 0) v.fail("the lower end must be >= 0, got " + show(x.min));
  }
  void read(const Reader& v, double& x, option_keys::SelectionRate) const {
    x = v.fraction();
    // Checked on the exact product, so that it holds whichever way the GA rounds it.
    const int population = options.ga.population;
    const double kept = x * population;
    if (kept < 1 || kept > population - 1)
      v.fail("keeps " + show(kept) + " of " + std::to_string(population) +
             " individuals; must keep at least 1 and at most population - 1");
  }
  template <class Enum>
  void read(const Reader& v, Enum& x, option_keys::Choice) const {
    std::vector<std::string_view> names;
    for (Enum e : option_keys::values_of(x)) names.emplace_back(to_string(e));
    const std::string name = v.choice(names);
    for (Enum e : option_keys::values_of(x))
      if (name == to_string(e)) x = e;
  }
};

Options read_planner(const Reader& r) {
  std::vector<std::string_view> known;
  Options o;
  option_keys::for_each(o, [&](std::string_view name, auto&, auto) { known.push_back(name); });
  r.keys(known);
  option_keys::for_each(o, PlannerKeyReader{r, o});
  // The least feasible T is the exact solver's to find; the paper's GA over T maximises Eq. 11.
  if (o.objective == Objective::time && o.duration.search != DurationSearch::exact)
    r.get("objective").fail("'time' needs duration_search: exact (the GA over T maximises Eq. 11 instead)");
  return o;
}

// Via points are passed through by a path of pieces: one polynomial per joint cannot.
void check_via_family(const Reader& top, const Options& o) {
  const auto planner = top.find("planner");
  const auto family = planner ? planner->find("path") : std::nullopt;
  if (o.path.family == PathFamily::single)
    family->fail("'single' cannot pass through the scene's via points (use pieces or auto)");
  if (o.path.optimizer == Optimizer::paper_ga && o.path.family == PathFamily::automatic)
    planner->get("optimizer")
        .fail(
            "paper-ga plans one polynomial per joint, which cannot pass through via points (or ask for path: pieces)");
}

std::string read_name(const std::optional<Reader>& r, const std::string& source) {
  if (!r) {
    const std::string stem = std::filesystem::path(source).stem().string();
    return stem.empty() ? "scene" : stem;
  }
  std::string name = r->text();
  if (name.empty()) r->fail("must not be empty");
  return name;
}

// yaml-cpp parses recursively: very deep nesting exhausts the stack (or, past its own limit, is
// refused as "bad file"), and a huge file takes long. No scene needs more than a few levels
// or megabytes, so both are refused, naming the line, before yaml-cpp sees the text.
constexpr std::size_t kMaxSceneBytes = 4u << 20;
constexpr std::size_t kMaxNesting = 64;

// Nesting of flow collections ([ {) and block levels (indentation, "- " and "? " entries),
// outside quoted scalars and comments. Approximate (an apostrophe inside a plain scalar reads as
// the start of a quoted one); yaml-cpp's own, higher depth limit stands behind it.
void check_nesting(std::string_view text, const std::string& source) {
  auto refuse = [&](int line, const std::string& problem) {
    YAML::Mark mark;
    mark.line = line - 1;
    Reader({}, "", mark, source).fail(problem);
  };
  auto too_deep = [&](std::size_t levels, int line) {
    if (levels > kMaxNesting) refuse(line, "nested more than " + std::to_string(kMaxNesting) + " levels deep");
  };
  if (text.size() > kMaxSceneBytes)
    refuse(1, "the file is larger than " + std::to_string(kMaxSceneBytes >> 20) + " MiB");
  std::vector<std::size_t> block;  // indentation columns of the open block levels
  std::size_t flow = 0;
  char quote = 0;
  int line = 1;
  const std::size_t n = text.size();
  auto space_at = [&](std::size_t i) { return i >= n || text[i] == ' ' || text[i] == '\n' || text[i] == '\r'; };
  for (std::size_t i = 0; i < n;) {
    if (flow == 0 && quote == 0) {  // a new line in block context
      const std::size_t start = i;
      while (i < n && text[i] == ' ') ++i;
      if (i < n && text[i] != '\n' && text[i] != '\r' && text[i] != '#') {
        const std::size_t column = i - start;
        while (!block.empty() && block.back() >= column) block.pop_back();
        block.push_back(column);
        while (i < n && (text[i] == '-' || text[i] == '?') && space_at(i + 1)) {  // compact "- - x"
          ++i;
          while (i < n && text[i] == ' ') ++i;
          block.push_back(i - start);
        }
      }
    }
    for (; i < n && text[i] != '\n'; ++i) {
      const char c = text[i];
      if (quote) {
        if (c == '\\' && quote == '"' && i + 1 < n && text[i + 1] != '\n')
          ++i;
        else if (c == quote)
          quote = 0;
        continue;
      }
      const bool token_start = i == 0 || std::string_view(" \t\r\n[{,:").find(text[i - 1]) != std::string_view::npos;
      if (c == '#' && token_start) {
        while (i < n && text[i] != '\n') ++i;
        break;
      }
      if ((c == '\'' || c == '"') && token_start)
        quote = c;
      else if (c == '[' || c == '{')
        too_deep(++flow + block.size(), line);
      else if ((c == ']' || c == '}') && flow > 0)
        --flow;
    }
    too_deep(flow + block.size(), line);
    ++i, ++line;
  }
}

// Where each document of the text starts, with the documents parsed but not built. yaml-cpp's
// own LoadAll never returns on some invalid text (a ',' at the top level outside [ ] or { }):
// its parser yields empty documents at the same place forever, which is caught here.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;  // each document's first node (its "---" when it has none)
  bool stalled = false;            // a document began where the previous one did

  void OnDocumentStart(const YAML::Mark& m) override {
    stalled = !starts.empty() && begin_.pos == m.pos;
    begin_ = m;
    starts.push_back(m);
    first_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { node(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& m) {
    if (first_ && m.line >= 0) starts.back() = m;
    first_ = false;
  }
  YAML::Mark begin_;
  bool first_ = false;
};

[[noreturn]] void not_yaml(const YAML::Mark& mark, std::string why, const std::string& source) {
  // The message may quote raw bytes of a binary file.
  std::replace_if(
      why.begin(), why.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; }, '?');
  Reader({}, "", mark, source).fail("not valid YAML: " + why);
}

// The file's single document.
YAML::Node load_document(std::string_view text, const std::string& source) {
  check_nesting(text, source);
  const std::string copy(text);
  DocumentStarts documents;
  YAML::Node root;
  try {
    std::istringstream in(copy);
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(documents) && !documents.stalled) {
    }
    if (documents.stalled) {
      const YAML::Mark at = documents.starts.back();  // the stalled document's (null) node
      const auto pos = static_cast<std::size_t>(at.pos);
      not_yaml(at, pos < copy.size() ? std::string("unexpected '") + copy[pos] + "'" : "unexpected end", source);
    }
    if (documents.starts.size() == 1) root = YAML::Load(copy);
  } catch (const YAML::Exception& e) {
    not_yaml(e.mark, e.msg, source);
  }
  const YAML::Mark first_line{};  // line 0 -> "1"
  if (documents.starts.size() > 1)
    Reader({}, "", documents.starts[1], source)
        .fail("expected one YAML document, found " + std::to_string(documents.starts.size()));
  if (!root || root.IsNull())
    Reader({}, "", first_line, source).fail("the file is empty (expected a map with robot, start and goal)");
  return root;
}

}  // namespace

Scene parse_scene(std::string_view text, const std::string& source) {
  const Reader top(load_document(text, source), "", YAML::Mark{}, source);
  top.keys({"name", "robot", "obstacles", "start", "via", "goal", "planner"});
  Scene scene;
  Problem& p = scene.problem;
  p.name = read_name(top.find("name"), source);
  p.robot = read_robot(top.get("robot"));
  if (auto v = top.find("obstacles")) p.world = read_world(*v);
  p.start = read_configuration(top.get("start"), p.robot, p.world);
  if (auto v = top.find("via"))
    for (const Reader& item : v->items("a list of configurations"))
      p.via.push_back(read_configuration(item, p.robot, p.world));
  p.goal = read_configuration(top.get("goal"), p.robot, p.world);
  if (auto v = top.find("planner")) scene.options = read_planner(*v);
  if (!p.via.empty()) check_via_family(top, scene.options);
  return scene;
}

Scene load_scene(const std::filesystem::path& file) {
  const std::string source = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw SceneError(source + ": cannot read: it is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(source + ": cannot read: " + std::generic_category().message(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(source + ": cannot read");
  return parse_scene(text.str(), source);
}

}  // namespace heptaplan
