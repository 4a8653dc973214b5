// SPDX-License-Identifier: MIT
// A checked reader over yaml-cpp for user input files. Every error is an InputError naming
// file:line:column, the full key path ("contact.normal.stiffness", "forces[2].k") and what was
// expected; keys that are never read are errors (MapReader::finish); duplicate keys are errors.
//
//   YamlDoc doc = YamlDoc::from_file("scene.yaml");
//   MapReader root = doc.root();
//   double dt = root.positive("dt");
//   MapReader contact = root.map("contact");
//   std::string law = contact.choice("law", {"linear", "hertz"}, "linear");
//   std::vector<double> g = root.list<double>("gravity", 3);
//   root.finish();   // checks this map and every sub-map obtained from it
//
// Readers are cheap handles: copies share the same bookkeeping, and map(key) returns the same
// bookkeeping each time it is called with the same key. All numbers must be finite; quoted
// scalars ("3") are strings and are not accepted where a number or boolean is expected.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/util/input_error.hpp"

namespace demcheck {

/// A position in an input file: 1-based line and column, 0 when unknown.
struct Mark {
  int line = 0;
  int column = 0;
};

namespace detail {
template <class T>
struct identity {
  using type = T;
};
/// Keeps a template argument from being deduced from a fallback (no silent int for 1 vs 1.0).
template <class T>
using identity_t = typename identity<T>::type;

struct MapState;

/// Where a value sits: the file, its mark and its full key path.
struct Site {
  std::string file;
  Mark mark;
  std::string path;
};

/// How a supported value type is named in messages.
struct TypeName {
  const char* expected;  // "a number", "true or false"
  const char* noun;      // "number"
  const char* plural;    // "numbers"
};
inline TypeName type_name(const double*) { return {"a number", "number", "numbers"}; }
inline TypeName type_name(const int*) { return {"an integer", "integer", "integers"}; }
inline TypeName type_name(const std::int64_t*) { return {"an integer", "integer", "integers"}; }
inline TypeName type_name(const bool*) { return {"true or false", "boolean", "booleans"}; }
inline TypeName type_name(const std::string*) { return {"a string", "string", "strings"}; }

template <class T>
inline constexpr bool is_supported_v =
    std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, std::int64_t> ||
    std::is_same_v<T, bool> || std::is_same_v<T, std::string>;

// One decode overload per supported type.
void decode(const YAML::Node& value, const Site& at, double& out);
void decode(const YAML::Node& value, const Site& at, int& out);
void decode(const YAML::Node& value, const Site& at, std::int64_t& out);
void decode(const YAML::Node& value, const Site& at, bool& out);
void decode(const YAML::Node& value, const Site& at, std::string& out);

std::string show(double v);
std::string show(int v);
std::string show(std::int64_t v);
}  // namespace detail

/// A YAML map together with its key path. Obtained from YamlDoc::root() or from another reader.
class MapReader {
 public:
  // ---- scalars (T: double, int, std::int64_t, bool, std::string) ----
  template <class T>
  T required(const std::string& key) const {
    static_assert(detail::is_supported_v<T>, "T: double, int, std::int64_t, bool or std::string");
    T out{};
    detail::decode(need(key), site(key), out);
    return out;
  }
  /// The value, or `fallback` when the key is absent. T is never deduced: optional<double>(k, 1).
  template <class T>
  T optional(const std::string& key, detail::identity_t<T> fallback) const {
    return has(key) ? required<T>(key) : fallback;
  }
  /// Whether the key is present. Does not consume it, but lists it among the allowed keys.
  bool has(const std::string& key) const;
  /// Whether the key is present and holds a map (a key that takes either a word or a map).
  bool has_map(const std::string& key) const;

  // ---- numbers with checks (T: double, int, std::int64_t; default double) ----
  template <class T = double>
  T positive(const std::string& key) const {
    T v = number<T>(key);
    if (!(v > T(0))) reject(key, std::string("a positive ") + noun<T>());
    return v;
  }
  template <class T = double>
  T nonnegative(const std::string& key) const {
    T v = number<T>(key);
    if (!(v >= T(0))) reject(key, std::string("a non-negative ") + noun<T>());
    return v;
  }
  /// Closed interval [lo, hi].
  template <class T = double>
  T in_range(const std::string& key, detail::identity_t<T> lo, detail::identity_t<T> hi) const {
    T v = number<T>(key);
    if (!(v >= lo && v <= hi))
      reject(key, std::string(article_noun<T>()) + " in [" + detail::show(lo) + ", " +
                      detail::show(hi) + "]");
    return v;
  }
  template <class T = double>
  T positive_or(const std::string& key, detail::identity_t<T> fallback) const {
    return has(key) ? positive<T>(key) : fallback;
  }
  template <class T = double>
  T nonnegative_or(const std::string& key, detail::identity_t<T> fallback) const {
    return has(key) ? nonnegative<T>(key) : fallback;
  }
  template <class T = double>
  T in_range_or(const std::string& key, detail::identity_t<T> lo, detail::identity_t<T> hi,
                detail::identity_t<T> fallback) const {
    return has(key) ? in_range<T>(key, lo, hi) : fallback;
  }

  // ---- enumerations ----
  /// Required; the error lists the allowed values.
  std::string choice(const std::string& key, const std::vector<std::string>& allowed) const;
  /// Optional; `fallback` must be one of `allowed` (std::logic_error otherwise).
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback) const;

  // ---- lists (elements' paths are "key[i]", 0-based) ----
  template <class T>
  std::vector<T> list(const std::string& key) const {
    return list_impl<T>(key, nullptr);
  }
  /// A list of exactly `n` elements.
  template <class T>
  std::vector<T> list(const std::string& key, std::size_t n) const {
    return list_impl<T>(key, &n);
  }
  template <class T, std::size_t N>
  std::array<T, N> array(const std::string& key) const {
    std::vector<T> v = list<T>(key, N);
    std::array<T, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = v[i];
    return out;
  }

  // ---- sub-maps ----
  MapReader map(const std::string& key) const;
  std::optional<MapReader> optional_map(const std::string& key) const;
  /// Each element must be a map; its path is "key[i]".
  std::vector<MapReader> list_of_maps(const std::string& key) const;
  /// The keys present in this map, in document order (consumes nothing): for maps whose keys are
  /// names chosen by the user.
  std::vector<std::string> keys() const;

  // ---- errors and bookkeeping ----
  /// An error located at the key's value (at this map when the key is absent), for checks that
  /// the caller makes, e.g. error("lubrication", "lubrication needs a fluid viscosity").
  InputError error(const std::string& key, const std::string& message) const;
  /// An error located at this map itself, with this map's path.
  InputError error_here(const std::string& message) const;
  /// Where the key's value is (this map's own mark when the key is absent).
  Mark mark(const std::string& key) const;
  /// This map's own mark.
  Mark mark() const;
  /// This map's key path ("" for the document root).
  const std::string& path() const;
  const std::string& file() const;
  /// Declares a key as known without reading it: finish() accepts it if present.
  void allow(const std::string& key) const;
  /// Throws InputError for the first key (in document order) that was never read nor allowed,
  /// in this map and in every sub-map obtained from it through map/optional_map/list_of_maps.
  void finish() const;

 private:
  friend class YamlDoc;
  explicit MapReader(std::shared_ptr<detail::MapState> state) : s_(std::move(state)) {}

  const YAML::Node& need(const std::string& key) const;  // consumes; throws when missing
  detail::Site site(const std::string& key) const;
  detail::Site element_site(const std::string& key, std::size_t i, const YAML::Node& e) const;
  /// The key's value, checked to be a list (of exactly *n elements when n is not null).
  const YAML::Node& need_list(const std::string& key, const detail::TypeName& element,
                              const std::size_t* n) const;
  [[noreturn]] void reject(const std::string& key, const std::string& expected) const;

  template <class T>
  static const char* noun() {
    return detail::type_name(static_cast<const T*>(nullptr)).noun;
  }
  template <class T>
  static const char* article_noun() {
    return detail::type_name(static_cast<const T*>(nullptr)).expected;
  }
  template <class T>
  T number(const std::string& key) const {
    static_assert(std::is_same_v<T, double> || std::is_same_v<T, int> ||
                      std::is_same_v<T, std::int64_t>,
                  "numeric checks take double, int or std::int64_t");
    return required<T>(key);
  }
  template <class T>
  std::vector<T> list_impl(const std::string& key, const std::size_t* n) const {
    static_assert(detail::is_supported_v<T>, "T: double, int, std::int64_t, bool or std::string");
    const YAML::Node& seq = need_list(key, detail::type_name(static_cast<const T*>(nullptr)), n);
    std::vector<T> out;
    out.reserve(seq.size());
    std::size_t i = 0;
    for (auto it = seq.begin(); it != seq.end(); ++it, ++i) {
      T v{};
      detail::decode(*it, element_site(key, i, *it), v);
      out.push_back(v);
    }
    return out;
  }

  std::shared_ptr<detail::MapState> s_;
};

/// One parsed YAML document with a display name for messages (the path, or e.g. "embedded:drop").
class YamlDoc {
 public:
  /// A missing/unreadable file, a syntax error, an empty document or several documents throw
  /// InputError.
  static YamlDoc from_file(const std::string& path);
  static YamlDoc from_string(const std::string& text, const std::string& name);

  const std::string& name() const { return name_; }
  const YAML::Node& node() const { return node_; }
  /// The top-level map (InputError if the document is not a map). Every call returns a reader
  /// sharing the same bookkeeping.
  MapReader root() const;

 private:
  YamlDoc(std::string name, YAML::Node node);
  std::string name_;
  YAML::Node node_;
  std::shared_ptr<detail::MapState> root_;
};

}  // namespace demcheck
