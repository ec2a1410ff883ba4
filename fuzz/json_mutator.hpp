// Structure-aware mutation for the libFuzzer targets (docs/robustness.md): an input that parses as
// JSON is mutated as a tree — a number nudged, scaled or set to an edge value, a polygon vertex moved,
// added or removed, an array element dropped, duplicated or swapped, a key dropped or copied from
// another object, a string replaced by another of the file or of the format's words, a subtree
// replaced by another — so that most mutants stay valid scenarios and reach what lies past the
// parser. Byte mutation breaks the syntax at once; it stays for inputs that do not parse and, at a
// given rate, for those that do (the parser's own errors).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace pedroute::fuzz {

using nlohmann::json;
using Rng = std::mt19937_64;

inline double pick_double(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
inline std::size_t pick_index(Rng& rng, std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); }

// A node and its label: the key it stands under, with "[]" per array level below that key
// ("polygon[]" is a vertex, "areas[]" an area). Nodes of the same label can stand for each other.
struct Node {
  json* value;
  std::string label;
};

// Every node of the tree, parents before children (the root first).
inline void collect_nodes(json& node, const std::string& label, std::vector<Node>& out) {
  out.push_back({&node, label});
  if (node.is_object())
    for (auto it = node.begin(); it != node.end(); ++it) collect_nodes(it.value(), it.key(), out);
  else if (node.is_array())
    for (json& child : node) collect_nodes(child, label + "[]", out);
}

inline std::vector<Node> nodes_of(json& root) {
  std::vector<Node> out;
  collect_nodes(root, "", out);
  return out;
}

// A node of `nodes` with the label `label` and the type of `like` (none: nullptr).
inline const json* same_kind(const std::vector<Node>& nodes, const std::string& label, const json& like, Rng& rng) {
  std::vector<const json*> found;
  for (const Node& n : nodes)
    if (n.label == label && n.value->type() == like.type() && n.value != &like) found.push_back(n.value);
  return found.empty() ? nullptr : found[std::uniform_int_distribution<std::size_t>(0, found.size() - 1)(rng)];
}

inline bool is_point(const json& j) { return j.is_array() && j.size() == 2 && j[0].is_number() && j[1].is_number(); }
inline bool is_point_list(const json& j) {
  return j.is_array() && !j.empty() && std::all_of(j.begin(), j.end(), [](const json& p) { return is_point(p); });
}

// Integers stay integers (counts, seeds) unless the edge value drawn is fractional.
inline json mutate_number(const json& j, Rng& rng) {
  const double x = j.get<double>();
  static constexpr std::array kEdges{0.0, 1.0, -1.0, 0.5, 2.0, 1e-9, 1e-3, 0.01, 0.1, 10.0, 100.0, 1e4, 1e7, 1e300, -1e7};
  double y = x;
  switch (pick_index(rng, 5)) {
    case 0: y = x * std::array{0.5, 0.9, 0.99, 1.01, 1.1, 2.0, -1.0}[pick_index(rng, 7)]; break;
    case 1: y = x + pick_double(rng, -1.0, 1.0) * std::pow(10.0, static_cast<double>(pick_index(rng, 5)) - 3.0); break;
    case 2: y = kEdges[pick_index(rng, kEdges.size())]; break;
    case 3: y = std::nextafter(x, pick_index(rng, 2) ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity()); break;
    default: y = x + static_cast<double>(pick_index(rng, 7)) - 3.0; break;
  }
  if (j.is_number_integer() && std::abs(y) < 9e15) return static_cast<std::int64_t>(std::llround(y));
  return y;
}

// Words of the scenario format a string may become (area kinds, built-in types, distributions,
// presets, the dynamic potential's choices).
inline constexpr std::array<const char*, 17> kWords{
    "origin",      "destination",  "intermediate", "measurement", "M30-50",       "F30-50",
    "uniform",     "normal",       "viswalk",      "johansson-circular",          "johansson-elliptical-2",
    "density",     "body-centre",  "body-overlap", "delay-ahead", "travel-time",  "all"};

// Another string of the same label (an area kind, a type name), an area's name (what origins and
// destinations refer to), a word of the format, or one character fewer.
inline json mutate_string(const json& j, const std::string& label, const std::vector<Node>& nodes, Rng& rng) {
  const std::size_t way = pick_index(rng, 8);
  if (way < 4) {
    if (const json* other = same_kind(nodes, way < 2 ? label : std::string("name"), j, rng)) return *other;
  }
  if (way == 4) {
    std::string s = j.get<std::string>();
    if (!s.empty()) s.erase(pick_index(rng, s.size()), 1);
    return s;
  }
  return kWords[pick_index(rng, kWords.size())];
}

// A polygon or point list: move, duplicate, remove a vertex or insert an edge's midpoint.
inline void mutate_points(json& list, Rng& rng) {
  const std::size_t k = pick_index(rng, list.size());
  const double step = std::pow(10.0, static_cast<double>(pick_index(rng, 4)) - 3.0);  // 1 mm to 1 m
  switch (pick_index(rng, 4)) {
    case 0: {
      const std::size_t c = pick_index(rng, 2);
      list[k][c] = list[k][c].get<double>() + pick_double(rng, -step, step);
      break;
    }
    case 1: list.insert(list.begin() + static_cast<std::ptrdiff_t>(k), list[k]); break;
    case 2: if (list.size() > 1) list.erase(list.begin() + static_cast<std::ptrdiff_t>(k)); break;
    default: {
      const json& a = list[k];
      const json& b = list[(k + 1) % list.size()];
      const json mid = json::array({0.5 * (a[0].get<double>() + b[0].get<double>()) + pick_double(rng, -step, step),
                                    0.5 * (a[1].get<double>() + b[1].get<double>()) + pick_double(rng, -step, step)});
      list.insert(list.begin() + static_cast<std::ptrdiff_t>(k) + 1, mid);
    }
  }
}

inline void mutate_array(json& a, Rng& rng) {
  if (a.empty()) return;
  const std::size_t k = pick_index(rng, a.size());
  switch (pick_index(rng, 3)) {
    case 0: a.erase(a.begin() + static_cast<std::ptrdiff_t>(k)); break;
    case 1: a.insert(a.begin() + static_cast<std::ptrdiff_t>(k), a[k]); break;
    default: std::swap(a[k], a[pick_index(rng, a.size())]); break;
  }
}

// Drops a key, or copies one member of another object of the same label (another area, another
// demand group) into this one.
inline void mutate_object(json& o, const std::string& label, const std::vector<Node>& nodes, Rng& rng) {
  if (!o.empty() && pick_index(rng, 3) == 0) {
    auto it = o.begin();
    std::advance(it, static_cast<std::ptrdiff_t>(pick_index(rng, o.size())));
    o.erase(it);
    return;
  }
  const json* donor = same_kind(nodes, label, o, rng);
  if (!donor || donor->empty()) return;
  const json& d = *donor;
  auto it = d.begin();
  std::advance(it, static_cast<std::ptrdiff_t>(pick_index(rng, d.size())));
  std::string key = it.key();  // copies: the donor may lie inside the member it replaces
  json value = it.value();
  o[key] = std::move(value);
}

// One mutation of the tree at a node drawn uniformly, or a subtree replaced by a copy of another of
// the same label; rarely by any other node (a type the format does not expect there).
inline void mutate_tree(json& root, Rng& rng) {
  const std::vector<Node> nodes = nodes_of(root);
  const Node& at = nodes[pick_index(rng, nodes.size())];
  json& n = *at.value;
  const std::size_t way = pick_index(rng, 64);
  if (way < 4) {
    if (const json* other = same_kind(nodes, at.label, n, rng)) {
      const json copy = *other;  // it may lie inside n: copy first
      n = copy;
    }
  } else if (way == 4) {
    const json copy = *nodes[pick_index(rng, nodes.size())].value;
    n = copy;
  } else if (n.is_number()) {
    n = mutate_number(n, rng);
  } else if (is_point(n)) {
    const std::size_t c = pick_index(rng, 2);
    n[c] = mutate_number(n[c], rng);
  } else if (is_point_list(n)) {
    mutate_points(n, rng);
  } else if (n.is_array()) {
    mutate_array(n, rng);
  } else if (n.is_object()) {
    mutate_object(n, at.label, nodes, rng);
  } else if (n.is_string()) {
    n = mutate_string(n, at.label, nodes, rng);
  } else if (n.is_boolean()) {
    n = !n.get<bool>();
  }
}

inline constexpr int kAttempts = 4;

inline std::size_t write_out(const json& j, std::uint8_t* data, std::size_t max_size) {
  const std::string text = j.dump();
  if (text.size() > max_size) return 0;
  std::memcpy(data, text.data(), text.size());
  return text.size();
}

// The custom mutator: tree mutation (1 to 3 steps) for JSON input, except one time in
// `byte_rate_inverse` (0: never); byte mutation otherwise or when the result would not fit. With
// `accept`, a mutant it refuses is drawn again from the same input, up to kAttempts times (libFuzzer keeps
// any input that reaches new code, the parser's error paths too, and mutants of a broken file mostly
// stay broken: the run's target would drift away from valid scenarios).
inline std::size_t mutate(std::uint8_t* data, std::size_t size, std::size_t max_size, unsigned seed,
                          unsigned byte_rate_inverse, bool (*accept)(const std::string&) = nullptr) {
  Rng rng(seed);
  const json root = json::parse(data, data + size, nullptr, false);
  if (root.is_discarded() || (byte_rate_inverse > 0 && pick_index(rng, byte_rate_inverse) == 0))
    return LLVMFuzzerMutate(data, size, max_size);
  std::string text;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    json mutant = root;
    const std::size_t steps = 1 + pick_index(rng, 3);
    for (std::size_t s = 0; s < steps; ++s) mutate_tree(mutant, rng);
    text = mutant.dump();
    if (!accept || accept(text)) break;
  }
  if (text.size() > max_size) return LLVMFuzzerMutate(data, size, max_size);
  std::memcpy(data, text.data(), text.size());
  return text.size();
}

// The custom crossover: a node of the first tree replaced by a node of the same label and type from
// the second (an area by another file's area, a model section by another's); 0 when either does not
// parse or nothing matches.
inline std::size_t cross_over(const std::uint8_t* a, std::size_t a_size, const std::uint8_t* b, std::size_t b_size,
                              std::uint8_t* out, std::size_t max_out, unsigned seed,
                              bool (*accept)(const std::string&) = nullptr) {
  Rng rng(seed);
  const json ja = json::parse(a, a + a_size, nullptr, false);
  json jb = json::parse(b, b + b_size, nullptr, false);
  if (ja.is_discarded() || jb.is_discarded()) return 0;
  const std::vector<Node> nb = nodes_of(jb);
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    json child = ja;
    const std::vector<Node> na = nodes_of(child);
    const Node& target = na[pick_index(rng, na.size())];
    const json* donor = same_kind(nb, target.label, *target.value, rng);
    if (!donor) continue;
    *target.value = *donor;
    if (!accept || accept(child.dump())) return write_out(child, out, max_out);
  }
  return 0;
}

}  // namespace pedroute::fuzz
