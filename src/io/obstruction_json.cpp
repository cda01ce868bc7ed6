#include "io/obstruction_json.hpp"

#include "heptaplan/io/result.hpp"

#include <cmath>

namespace heptaplan {
namespace {

using nlohmann::json;

// One row per joint, as path.coefficients; a piecewise path as path.pieces (formats.md).
json path_json(const JointPath& path) {
  auto rows = [](const std::vector<Coefficients>& joints) {
    json out = json::array();
    for (const Coefficients& c : joints) out.push_back(c);
    return out;
  };
  if (!path.piecewise()) return {{"coefficients", rows(path.joints())}};
  json pieces = json::array();
  for (const PathPiece& p : path.pieces) pieces.push_back({{"r", {p.begin, p.end}}, {"coefficients", rows(p.joints)}});
  return {{"pieces", pieces}};
}

// The reader's checks, each naming "obstruction.KEY".
struct Reader {
  const std::string& source;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ResultError(source + ": obstruction." + key + ": " + what);
  }
  const json& member(const json& j, const char* name, const std::string& key) const {
    if (!j.is_object() || !j.contains(name)) fail(key, "missing");
    return j[name];
  }
  const json& list(const json& j, const char* name) const {
    const json& v = member(j, name, name);
    if (!v.is_array()) fail(name, "expected a list");
    return v;
  }
  double number(const json& j, const std::string& key) const {
    if (!j.is_number() || !std::isfinite(j.get<double>())) fail(key, "expected a finite number");
    return j.get<double>();
  }
  double fraction(const json& j, const std::string& key) const {
    const double r = number(j, key);
    if (r < 0 || r > 1) fail(key, "expected r in [0, 1]");
    return r;
  }
  int index(const json& j, const std::string& key, long long lo, long long hi) const {
    if (!j.is_number_integer() || j.get<long long>() < lo || j.get<long long>() > hi)
      fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return j.get<int>();
  }
  std::string text(const json& j, const std::string& key) const {
    if (!j.is_string()) fail(key, "expected a string");
    return j.get<std::string>();
  }
  std::string choice(const json& j, const std::string& key, const char* a, const char* b) const {
    const std::string s = text(j, key);
    if (s != a && s != b) fail(key, std::string("expected '") + a + "' or '" + b + "'");
    return s;
  }
  std::vector<Coefficients> rows(const json& j, const std::string& key, std::size_t joints) const {
    if (!j.is_array() || j.size() != joints) fail(key, "expected " + std::to_string(joints) + " rows");
    std::vector<Coefficients> out(joints);
    for (std::size_t k = 0; k < joints; ++k) {
      const std::string row = key + "[" + std::to_string(k) + "]";
      if (!j[k].is_array() || j[k].size() != 8) fail(row, "expected 8 coefficients");
      for (std::size_t i = 0; i < 8; ++i) out[k][i] = number(j[k][i], row);
    }
    return out;
  }
  JointPath path(const json& j, std::size_t joints) const {
    if (j.is_object() && j.contains("coefficients"))
      return JointPath::single(rows(j["coefficients"], "closest.coefficients", joints));
    const json& pieces = member(j, "pieces", "closest.pieces");
    if (!pieces.is_array() || pieces.empty()) fail("closest.pieces", "expected a list of pieces");
    JointPath out;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const std::string key = "closest.pieces[" + std::to_string(i) + "]";
      const json& r = member(pieces[i], "r", key + ".r");
      if (!r.is_array() || r.size() != 2) fail(key + ".r", "expected [begin, end]");
      out.pieces.push_back(
          {number(r[0], key + ".r"), number(r[1], key + ".r"),
           rows(member(pieces[i], "coefficients", key + ".coefficients"), key + ".coefficients", joints)});
    }
    if (const std::string defect = path_defect(out, static_cast<int>(joints)); !defect.empty())
      fail("closest.pieces", defect);
    return out;
  }
};

std::vector<Contact> read_contacts(const Reader& in, const json& list, const Problem& problem) {
  const long long obstacles = static_cast<long long>(problem.world.polygons.size() + problem.world.circles.size());
  std::vector<Contact> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = "contacts[" + std::to_string(i) + "]";
    const json& c = list[i];
    out.push_back({in.index(in.member(c, "link", key + ".link"), key + ".link", 1, problem.robot.dof()),
                   in.index(in.member(c, "obstacle", key + ".obstacle"), key + ".obstacle", 0, obstacles - 1),
                   in.choice(in.member(c, "kind", key + ".kind"), key + ".kind", "circle", "polygon") == "circle",
                   in.number(in.member(c, "depth", key + ".depth"), key + ".depth"),
                   in.fraction(in.member(c, "r", key + ".r"), key + ".r")});
  }
  return out;
}

std::vector<JointExcursion> read_excursions(const Reader& in, const json& list, const Problem& problem) {
  std::vector<JointExcursion> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = "joint_excursions[" + std::to_string(i) + "]";
    const json& e = list[i];
    out.push_back({in.index(in.member(e, "joint", key + ".joint"), key + ".joint", 1, problem.robot.dof()),
                   in.number(in.member(e, "excess", key + ".excess"), key + ".excess"),
                   in.choice(in.member(e, "side", key + ".side"), key + ".side", "above", "below") == "above",
                   in.fraction(in.member(e, "r", key + ".r"), key + ".r")});
  }
  return out;
}

}  // namespace

json obstruction_json(const Obstruction& o) {
  json contacts = json::array(), excursions = json::array();
  for (const Contact& c : o.contacts)
    contacts.push_back({{"link", c.link},
                        {"obstacle", c.obstacle},
                        {"kind", c.circle ? "circle" : "polygon"},
                        {"depth", c.depth},
                        {"r", c.r}});
  for (const JointExcursion& e : o.excursions)
    excursions.push_back({{"joint", e.joint}, {"excess", e.excess}, {"side", e.above ? "above" : "below"}, {"r", e.r}});
  return {{"closest", o.closest ? path_json(*o.closest) : json(nullptr)},
          {"contacts", contacts},
          {"joint_excursions", excursions},
          {"advice", o.advice}};
}

std::optional<Obstruction> read_obstruction(const json& j, const Problem& problem, const std::string& source) {
  if (!j.is_object() || !j.contains("obstruction") || j["obstruction"].is_null()) return std::nullopt;
  const Reader in{source};
  const json& o = j["obstruction"];
  if (!o.is_object()) throw ResultError(source + ": obstruction: expected an object");
  Obstruction out;
  if (o.contains("closest") && !o["closest"].is_null()) out.closest = in.path(o["closest"], problem.robot.links.size());
  out.contacts = read_contacts(in, in.list(o, "contacts"), problem);
  out.excursions = read_excursions(in, in.list(o, "joint_excursions"), problem);
  const json& advice = in.list(o, "advice");
  for (std::size_t i = 0; i < advice.size(); ++i)
    out.advice.push_back(in.text(advice[i], "advice[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace heptaplan
